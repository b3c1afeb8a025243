// The nodes' parameter tables (include/emonav_ros/param_table.hpp). Defaults are the structs' own: the
// library's documented defaults (Pepper, the paper, costmap_2d / navfn / DWA), never repeated here.
#include "emonav_ros/param_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "emonav/core/error.hpp"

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
#define EMONAV_PARAM(T, kind, name, unit, expr, what) \
    ParamSpec<T> { name, unit, what, +[](T& p) -> kind& { return expr; } }

ChoiceField<N> footprint_radius() {
    return {[](const N& p) {
                std::ostringstream s;
                s << p.navigator.footprint.circumscribed_radius();
                return s.str();
            },
            [](N& p, double r, const std::string&) { p.navigator.footprint = emonav::core::Footprint::circle(r); },
            true};
}

ChoiceField<N> local_controller() {
    return {[](const N& p) { return std::string(nav::to_string(p.navigator.local_controller)); },
            [](N& p, double, const std::string& t) {
                p.navigator.local_controller = nav::parse_local_controller(t, "~local_controller");
            },
            false};
}

ChoiceField<N> keep_side() {
    return {[](const N& p) { return std::string(nav::to_string(p.navigator.manners.keep_side)); },
            [](N& p, double, const std::string& t) { p.navigator.manners.keep_side = nav::parse_side(t, "~manners/keep_side"); },
            false};
}

}  // namespace

const std::vector<ParamSpec<N>>& navigator_param_table() {
    // clang-format off
    static const std::vector<ParamSpec<N>> table = {
        EMONAV_PARAM(N, std::string, "global_frame", "", p.node.global_frame, "map frame of plans, costmaps and people (REP-105)"),
        EMONAV_PARAM(N, std::string, "base_frame", "", p.node.base_frame, "robot base frame (REP-105)"),
        EMONAV_PARAM(N, double, "controller_frequency", "Hz", p.node.controller_frequency, "control ticks per second (also the DWA's control period)"),
        EMONAV_PARAM(N, std::string, "leg_model", "", p.node.leg_model, "leg detector forest file (\"\" = the shipped model)"),
        EMONAV_PARAM(N, double, "people_timeout", "s", p.node.people_timeout, "people topic older than this: use the leg detector, emotions unknown"),
        EMONAV_PARAM(N, double, "transform_timeout", "s", p.node.transform_timeout, "wait for the laser's transform at the scan's stamp"),
        EMONAV_PARAM(N, double, "costmap_publish_period", "s", p.node.costmap_publish_period, "between costmap publications"),
        ParamSpec<N>{"footprint_radius", "m", "robot radius (a circular footprint; Pepper 0.30)", footprint_radius()},
        EMONAV_PARAM(N, double, "footprint_padding", "m", p.navigator.footprint_padding, "footprint growth for the costmaps and the DWA"),
        EMONAV_PARAM(N, double, "goal_tolerance", "m", p.navigator.goal_tolerance, "goal reached within this distance"),
        EMONAV_PARAM(N, double, "scan_timeout", "s", p.navigator.scan_timeout, "a scan older than this stops the robot (sensor_timeout)"),
        EMONAV_PARAM(N, double, "zone_margin", "m", p.navigator.zone_margin, "added to every planned zone radius"),
        EMONAV_PARAM(N, double, "people_memory", "s", p.navigator.people_memory, "a standing person whose track ends is kept where they stood this long, until seen gone; 0 off"),
        EMONAV_PARAM(N, double, "walker_memory", "s", p.navigator.walker_memory, "a walker whose track ends is believed to walk on this long; 0 off"),
        EMONAV_PARAM(N, bool, "social_in_global_plan", "", p.navigator.social_in_global_plan, "the global plan also sees people"),
        EMONAV_PARAM(N, double, "local_size", "m", p.navigator.local_size, "side of the rolling local costmap"),
        EMONAV_PARAM(N, double, "local_update_period", "s", p.navigator.local_update_period, "local costmap update period"),
        EMONAV_PARAM(N, double, "inflation_radius", "m", p.navigator.inflation_radius, "costmap_2d inflation radius"),
        EMONAV_PARAM(N, double, "cost_scaling_factor", "1/m", p.navigator.cost_scaling_factor, "costmap_2d inflation decay"),
        EMONAV_PARAM(N, double, "obstacle_range", "m", p.navigator.obstacle_range, "scan points marked up to this range"),
        EMONAV_PARAM(N, double, "raytrace_range", "m", p.navigator.raytrace_range, "free space cleared up to this range"),
        EMONAV_PARAM(N, bool, "track_unknown_space", "", p.navigator.track_unknown_space, "unobserved cells are unknown (else free)"),
        EMONAV_PARAM(N, double, "replan_period", "s", p.navigator.replan_period, "global replanning period"),
        EMONAV_PARAM(N, double, "block_check_distance", "m", p.navigator.block_check_distance, "path ahead checked every tick"),
        EMONAV_PARAM(N, double, "plan_hysteresis", "1", p.navigator.plan_hysteresis, "keep the current path unless the new one is this much cheaper"),
        ParamSpec<N>{"local_controller", "", "dwa | follower", local_controller()},
        EMONAV_PARAM(N, double, "proxemics/happy_radius", "m", p.navigator.proxemics.happy_radius, "zone of a happy person (paper)"),
        EMONAV_PARAM(N, double, "proxemics/neutral_radius", "m", p.navigator.proxemics.neutral_radius, "zone of a neutral or unknown person (paper)"),
        EMONAV_PARAM(N, double, "proxemics/angry_radius", "m", p.navigator.proxemics.angry_radius, "zone of an angry person (paper)"),
        EMONAV_PARAM(N, double, "proxemics/child_extra", "m", p.navigator.proxemics.child_extra, "added for a child"),
        EMONAV_PARAM(N, double, "proxemics/elderly_extra", "m", p.navigator.proxemics.elderly_extra, "added for an elderly person"),
        EMONAV_PARAM(N, double, "proxemics/confidence_threshold", "1", p.navigator.proxemics.confidence_threshold, "below it the zone blends towards neutral"),
        EMONAV_PARAM(N, double, "proxemics/body_radius", "m", p.navigator.proxemics.body_radius, "a person's body radius"),
        EMONAV_PARAM(N, double, "social/amplitude", "cost", p.navigator.social.amplitude, "social layer peak cost"),
        EMONAV_PARAM(N, double, "social/covariance", "m^2", p.navigator.social.covariance, "social layer Gaussian variance"),
        EMONAV_PARAM(N, double, "social/cutoff", "cost", p.navigator.social.cutoff, "social layer costs below this are dropped"),
        EMONAV_PARAM(N, double, "social/factor", "s", p.navigator.social.factor, "social layer stretch along the velocity"),
        EMONAV_PARAM(N, double, "dijkstra/neutral_cost", "cost", p.navigator.dijkstra.neutral_cost, "navfn neutral cost"),
        EMONAV_PARAM(N, double, "dijkstra/cost_factor", "1", p.navigator.dijkstra.cost_factor, "navfn cost factor"),
        EMONAV_PARAM(N, bool, "dijkstra/use_astar", "", p.navigator.dijkstra.use_astar, "A* instead of Dijkstra"),
        EMONAV_PARAM(N, bool, "dijkstra/allow_unknown", "", p.navigator.dijkstra.allow_unknown, "plan through unknown cells"),
        EMONAV_PARAM(N, double, "dwa/max_vel_x", "m/s", p.navigator.dwa.max_vel_x, "forward speed limit"),
        EMONAV_PARAM(N, double, "dwa/min_vel_x", "m/s", p.navigator.dwa.min_vel_x, "least forward speed (negative: reverse)"),
        EMONAV_PARAM(N, double, "dwa/max_vel_y", "m/s", p.navigator.dwa.max_vel_y, "sideways speed limit (left)"),
        EMONAV_PARAM(N, double, "dwa/min_vel_y", "m/s", p.navigator.dwa.min_vel_y, "sideways speed limit (right)"),
        EMONAV_PARAM(N, double, "dwa/max_vel_trans", "m/s", p.navigator.dwa.max_vel_trans, "planar speed limit"),
        EMONAV_PARAM(N, double, "dwa/min_vel_trans", "m/s", p.navigator.dwa.min_vel_trans, "least planar speed of a moving sample"),
        EMONAV_PARAM(N, double, "dwa/max_vel_theta", "rad/s", p.navigator.dwa.max_vel_theta, "yaw rate limit"),
        EMONAV_PARAM(N, double, "dwa/min_vel_theta", "rad/s", p.navigator.dwa.min_vel_theta, "least yaw rate of a turn in place"),
        EMONAV_PARAM(N, double, "dwa/acc_lim_x", "m/s^2", p.navigator.dwa.acc_lim_x, "forward acceleration limit"),
        EMONAV_PARAM(N, double, "dwa/acc_lim_y", "m/s^2", p.navigator.dwa.acc_lim_y, "sideways acceleration limit"),
        EMONAV_PARAM(N, double, "dwa/acc_lim_theta", "rad/s^2", p.navigator.dwa.acc_lim_theta, "yaw acceleration limit"),
        EMONAV_PARAM(N, int, "dwa/vx_samples", "", p.navigator.dwa.vx_samples, "forward velocity samples"),
        EMONAV_PARAM(N, int, "dwa/vy_samples", "", p.navigator.dwa.vy_samples, "sideways velocity samples"),
        EMONAV_PARAM(N, int, "dwa/vth_samples", "", p.navigator.dwa.vth_samples, "yaw rate samples"),
        EMONAV_PARAM(N, double, "dwa/sim_time", "s", p.navigator.dwa.sim_time, "trajectory horizon"),
        EMONAV_PARAM(N, double, "dwa/sim_granularity", "m", p.navigator.dwa.sim_granularity, "step between trajectory points"),
        EMONAV_PARAM(N, double, "dwa/path_distance", "1", p.navigator.dwa.weights.path_distance, "critic weight: distance to the path (path_distance_bias)"),
        EMONAV_PARAM(N, double, "dwa/goal_distance", "1", p.navigator.dwa.weights.goal_distance, "critic weight: distance to the local goal (goal_distance_bias)"),
        EMONAV_PARAM(N, double, "dwa/obstacle", "1", p.navigator.dwa.weights.obstacle, "critic weight: costmap cost (occdist_scale)"),
        EMONAV_PARAM(N, double, "dwa/people", "1", p.navigator.dwa.weights.people, "critic weight: closeness to people's zones"),
        EMONAV_PARAM(N, double, "prediction/walker_speed", "m/s", p.navigator.prediction.walker_speed, "slower people are standing"),
        EMONAV_PARAM(N, double, "prediction/front_time", "s", p.navigator.prediction.front_time, "a walker's zone stretched ahead"),
        EMONAV_PARAM(N, double, "prediction/plan_horizon", "s", p.navigator.prediction.plan_horizon, "how far ahead the global plan sees walkers"),
        EMONAV_PARAM(N, bool, "manners/slow_down", "", p.navigator.manners.slow_down, "slow down near people"),
        EMONAV_PARAM(N, double, "manners/near_speed", "m/s", p.navigator.manners.near_speed, "speed cap at a zone's edge"),
        EMONAV_PARAM(N, double, "manners/slow_distance", "m", p.navigator.manners.slow_distance, "clearance from which the full speed is allowed"),
        ParamSpec<N>{"manners/keep_side", "", "right | left | none: side kept for oncoming walkers", keep_side()},
        EMONAV_PARAM(N, double, "recovery/wait_time", "s", p.navigator.recovery.wait_time, "recovery: stand still"),
        EMONAV_PARAM(N, double, "recovery/backoff_time", "s", p.navigator.recovery.backoff_time, "recovery: back away"),
        EMONAV_PARAM(N, double, "recovery/shrink_step", "m", p.navigator.recovery.shrink_step, "recovery: zone shrink per step"),
        EMONAV_PARAM(N, double, "recovery/stall_time", "s", p.navigator.recovery.stall_time, "no progress this long counts as stuck"),
        EMONAV_PARAM(N, bool, "safety/enabled", "", p.navigator.safety.enabled, "last-line safety check on every command"),
        EMONAV_PARAM(N, double, "safety/person_margin", "m", p.navigator.safety.person_margin, "beyond robot + body radius"),
        EMONAV_PARAM(N, double, "safety/obstacle_margin", "m", p.navigator.safety.obstacle_margin, "beyond the footprint, from scan points and lethal cells"),
        EMONAV_PARAM(N, double, "safety/unmapped_margin", "m", p.navigator.safety.unmapped_margin, "more, from scan points the static map does not explain"),
        EMONAV_PARAM(N, double, "tracker/min_leg_probability", "1", p.navigator.tracker.min_leg_probability, "leg candidates below are ignored; with the node's leg detector it is replaced by the model's calibrated threshold"),
        EMONAV_PARAM(N, double, "tracker/max_missed_time", "s", p.navigator.tracker.max_missed_time, "a track unseen this long is dropped"),
    };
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
    Params p = params;  // the accessors return mutable references (they are shared with the reader)
    struct Visitor {
        Params& p;
        std::string operator()(double& (*f)(Params&)) const {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", f(p));
            return buf;
        }
        std::string operator()(int& (*f)(Params&)) const { return std::to_string(f(p)); }
        std::string operator()(bool& (*f)(Params&)) const { return f(p) ? "true" : "false"; }
        std::string operator()(std::string& (*f)(Params&)) const { return "\"" + f(p) + "\""; }
        std::string operator()(const ChoiceField<Params>& c) const { return c.get(p); }
    };
    return std::visit(Visitor{p}, spec.field);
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
