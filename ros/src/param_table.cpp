// The nodes' parameter tables (include/emonav_ros/param_table.hpp). Defaults are the structs' own: the
// library's documented defaults (Pepper, the paper, costmap_2d / navfn / DWA), never repeated here.
#include "emonav_ros/param_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "emonav/core/error.hpp"
#include "emonav/nav/navigator_fields.hpp"

namespace emonav_ros {

namespace nav = emonav::nav;
using emonav::require;

void NodeParams::validate() const {
    constexpr std::string_view self = "NodeParams";
    require(!global_frame.empty(), self, "global_frame", global_frame, "must not be empty");
    require(!base_frame.empty() && base_frame != global_frame, self, "base_frame", base_frame,
            "must be a frame other than global_frame");
    require(std::isfinite(controller_frequency) && controller_frequency > 0.0 && controller_frequency <= 100.0, self,
            "controller_frequency", controller_frequency, "must lie in (0, 100] Hz");
    require(std::isfinite(people_timeout) && people_timeout > 0.0, self, "people_timeout", people_timeout,
            "must be finite and > 0");
    require(std::isfinite(transform_timeout) && transform_timeout >= 0.0, self, "transform_timeout", transform_timeout,
            "must be finite and >= 0");
    require(std::isfinite(costmap_publish_period) && costmap_publish_period > 0.0, self, "costmap_publish_period",
            costmap_publish_period, "must be finite and > 0");
}

void NavigatorNodeParams::validate() const {
    node.validate();
    navigator.validate();
}

void SimNodeParams::validate() const {
    constexpr std::string_view self = "SimNodeParams";
    require(!scenario.empty(), self, "scenario", scenario, "is required (a scenario file)");
    for (const std::string* f : {&map_frame, &odom_frame, &base_frame, &laser_frame})
        require(!f->empty(), self, "frames", *f, "must not be empty");
    require(std::isfinite(rate) && rate >= 0.0, self, "rate", rate, "must be finite and >= 0");
    require(rate > 0.0 || lockstep, self, "rate", rate, "0 (as fast as possible) needs lockstep");
    require(std::isfinite(lockstep_timeout) && lockstep_timeout > 0.0, self, "lockstep_timeout", lockstep_timeout,
            "must be finite and > 0");
    require(std::isfinite(exit_after), self, "exit_after", exit_after, "must be finite");
}

namespace {

using N = NavigatorNodeParams;
using S = SimNodeParams;

// One entry: the parameter name, unit, description and the field (an lvalue expression of `p`).
#define EMONAV_PARAM(T, kind, name, unit, expr, what)         \
    ParamSpec<T> {                                            \
        name, unit, what, +[](T& p) -> kind& { return expr; } \
    }

emonav::nav::NavigatorParams& navigator_of(N& p) { return p.navigator; }

}  // namespace

const std::vector<ParamSpec<N>>& navigator_param_table() {
    // clang-format off
    static const std::vector<ParamSpec<N>> table = [] {
        std::vector<ParamSpec<N>> t = {
        EMONAV_PARAM(N, std::string, "global_frame", "", p.node.global_frame, "map frame of plans, costmaps and people (REP-105)"),
        EMONAV_PARAM(N, std::string, "base_frame", "", p.node.base_frame, "robot base frame (REP-105)"),
        EMONAV_PARAM(N, double, "controller_frequency", "Hz", p.node.controller_frequency, "control ticks per second (also the DWA's control period)"),
        EMONAV_PARAM(N, std::string, "leg_model", "", p.node.leg_model, "leg detector forest file (\"\" = the shipped model)"),
        EMONAV_PARAM(N, double, "people_timeout", "s", p.node.people_timeout, "people topic older than this: use the leg detector, emotions unknown"),
        EMONAV_PARAM(N, double, "transform_timeout", "s", p.node.transform_timeout, "wait for the laser's transform at the scan's stamp"),
        EMONAV_PARAM(N, double, "costmap_publish_period", "s", p.node.costmap_publish_period, "between costmap publications"),
        };
        for (auto spec : emonav::nav::navigator_fields_of<N, navigator_of>()) {
            for (char& c : spec.name)
                if (c == '.') c = '/';
            t.push_back(std::move(spec));
        }
        return t;
    }();
    // clang-format on
    return table;
}

const std::vector<ParamSpec<S>>& sim_param_table() {
    // clang-format off
    static const std::vector<ParamSpec<S>> table = {
        EMONAV_PARAM(S, std::string, "scenario", "", p.scenario, "scenario file (required)"),
        EMONAV_PARAM(S, std::string, "map_frame", "", p.map_frame, "REP-105 map frame"),
        EMONAV_PARAM(S, std::string, "odom_frame", "", p.odom_frame, "REP-105 odometry frame"),
        EMONAV_PARAM(S, std::string, "base_frame", "", p.base_frame, "robot base frame"),
        EMONAV_PARAM(S, std::string, "laser_frame", "", p.laser_frame, "laser frame (the scenario's laser mount)"),
        EMONAV_PARAM(S, double, "rate", "1", p.rate, "simulated seconds per wall second (0: as fast as the navigator answers)"),
        EMONAV_PARAM(S, bool, "lockstep", "", p.lockstep, "wait for a cmd_vel after every step"),
        EMONAV_PARAM(S, double, "lockstep_timeout", "s", p.lockstep_timeout, "longest wait for a cmd_vel (wall time)"),
        EMONAV_PARAM(S, bool, "publish_people", "", p.publish_people, "publish the people topic (ground truth)"),
        EMONAV_PARAM(S, bool, "publish_scan", "", p.publish_scan, "publish the scan"),
        EMONAV_PARAM(S, double, "exit_after", "s", p.exit_after, "exit this long after the episode ends (< 0: keep running)"),
    };
    // clang-format on
    return table;
}

#undef EMONAV_PARAM

template <class Params>
std::string value_text(const ParamSpec<Params>& spec, const Params& params) {
    return emonav::core::field_value_text(spec, params);
}

template <class Params>
std::string markdown_table(const std::vector<ParamSpec<Params>>& table) {
    const Params defaults{};
    std::ostringstream out;
    out << "| parameter | default | unit | what it does |\n|---|---|---|---|\n";
    for (const auto& spec : table)
        out << "| `~" << spec.name << "` | `" << value_text(spec, defaults) << "` | " << spec.unit << " | "
            << spec.description << " |\n";
    return out.str();
}

template std::string value_text(const ParamSpec<N>&, const N&);
template std::string value_text(const ParamSpec<S>&, const S&);
template std::string markdown_table(const std::vector<ParamSpec<N>>&);
template std::string markdown_table(const std::vector<ParamSpec<S>>&);

}  // namespace emonav_ros
