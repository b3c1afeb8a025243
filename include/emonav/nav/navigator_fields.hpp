#pragma once
/// \file
/// NavigatorParams as a field table (core::FieldSpec): the one list of the navigator's settable
/// parameters, their names, units and descriptions. The simulator's scenario overrides, the ROS node's
/// parameters (names with '/' for '.') and docs/ros.md's table all come from it. Defaults are the
/// struct's own (navigator_params.hpp documents each with its source).

#include <sstream>
#include <string>
#include <vector>

#include "emonav/core/field_table.hpp"
#include "emonav/nav/navigator_params.hpp"

namespace emonav::nav {

/// The identity projection: the table of NavigatorParams itself.
inline NavigatorParams& navigator_itself(NavigatorParams& p) { return p; }

/// The navigator's fields as entries of a table of `Outer`, a struct that holds a NavigatorParams reached
/// by `Project` (for example a node's parameters that add frames and rates). Names are relative to the
/// navigator ("zone_margin", "dwa.max_vel_trans"), with '.' between a nested struct and its field.
template <class Outer, NavigatorParams& (*Project)(Outer&)>
std::vector<core::FieldSpec<Outer>> navigator_fields_of() {
    using Spec = core::FieldSpec<Outer>;
    using Choice = core::ChoiceField<Outer>;
    // The choices' getters read through Project, which takes a mutable Outer; they never write.
#define EMONAV_NAV_FIELD(T, name, unit, expr, what) \
    Spec {                                          \
        name, unit, what, +[](Outer& o) -> T& {     \
            NavigatorParams& p = Project(o);        \
            return expr;                            \
        }                                           \
    }
    // clang-format off
    return {
        Spec{"footprint_radius", "m", "robot radius (a circular footprint; Pepper 0.30)",
             Choice{[](const Outer& o) {
                        std::ostringstream s;
                        s << Project(const_cast<Outer&>(o)).footprint.circumscribed_radius();
                        return s.str();
                    },
                    [](Outer& o, double r, const std::string&) { Project(o).footprint = core::Footprint::circle(r); },
                    true}},
        EMONAV_NAV_FIELD(double, "footprint_padding", "m", p.footprint_padding, "footprint growth for the costmaps and the DWA"),
        EMONAV_NAV_FIELD(double, "goal_tolerance", "m", p.goal_tolerance, "goal reached within this distance"),
        EMONAV_NAV_FIELD(double, "scan_timeout", "s", p.scan_timeout, "a scan older than this stops the robot (sensor_timeout)"),
        EMONAV_NAV_FIELD(double, "zone_margin", "m", p.zone_margin, "added to every planned zone radius"),
        EMONAV_NAV_FIELD(double, "people_memory", "s", p.people_memory, "a standing person whose track ends is kept where they stood this long, until seen gone; 0 off"),
        EMONAV_NAV_FIELD(double, "walker_memory", "s", p.walker_memory, "a walker whose track ends is believed to walk on this long; 0 off"),
        EMONAV_NAV_FIELD(bool, "social_in_global_plan", "", p.social_in_global_plan, "the global plan also sees people"),
        EMONAV_NAV_FIELD(double, "local_size", "m", p.local_size, "side of the rolling local costmap"),
        EMONAV_NAV_FIELD(double, "local_update_period", "s", p.local_update_period, "local costmap update period"),
        EMONAV_NAV_FIELD(double, "inflation_radius", "m", p.inflation_radius, "costmap_2d inflation radius"),
        EMONAV_NAV_FIELD(double, "cost_scaling_factor", "1/m", p.cost_scaling_factor, "costmap_2d inflation decay"),
        EMONAV_NAV_FIELD(double, "obstacle_range", "m", p.obstacle_range, "scan points marked up to this range"),
        EMONAV_NAV_FIELD(double, "raytrace_range", "m", p.raytrace_range, "free space cleared up to this range"),
        EMONAV_NAV_FIELD(bool, "track_unknown_space", "", p.track_unknown_space, "unobserved cells are unknown (else free)"),
        EMONAV_NAV_FIELD(double, "replan_period", "s", p.replan_period, "global replanning period"),
        EMONAV_NAV_FIELD(double, "block_check_distance", "m", p.block_check_distance, "path ahead checked every tick"),
        EMONAV_NAV_FIELD(double, "plan_hysteresis", "1", p.plan_hysteresis, "keep the current path unless the new one is this much cheaper"),
        Spec{"local_controller", "", "dwa | follower",
             Choice{[](const Outer& o) { return std::string(to_string(Project(const_cast<Outer&>(o)).local_controller)); },
                    [](Outer& o, double, const std::string& t) { Project(o).local_controller = parse_local_controller(t); },
                    false}},
        EMONAV_NAV_FIELD(double, "proxemics.happy_radius", "m", p.proxemics.happy_radius, "zone of a happy person (paper)"),
        EMONAV_NAV_FIELD(double, "proxemics.neutral_radius", "m", p.proxemics.neutral_radius, "zone of a neutral or unknown person (paper)"),
        EMONAV_NAV_FIELD(double, "proxemics.angry_radius", "m", p.proxemics.angry_radius, "zone of an angry person (paper)"),
        EMONAV_NAV_FIELD(double, "proxemics.child_extra", "m", p.proxemics.child_extra, "added for a child"),
        EMONAV_NAV_FIELD(double, "proxemics.elderly_extra", "m", p.proxemics.elderly_extra, "added for an elderly person"),
        EMONAV_NAV_FIELD(double, "proxemics.confidence_threshold", "1", p.proxemics.confidence_threshold, "below it the zone blends towards neutral"),
        EMONAV_NAV_FIELD(double, "proxemics.body_radius", "m", p.proxemics.body_radius, "a person's body radius"),
        EMONAV_NAV_FIELD(double, "social.amplitude", "cost", p.social.amplitude, "social layer peak cost"),
        EMONAV_NAV_FIELD(double, "social.covariance", "m^2", p.social.covariance, "social layer Gaussian variance"),
        EMONAV_NAV_FIELD(double, "social.cutoff", "cost", p.social.cutoff, "social layer costs below this are dropped"),
        EMONAV_NAV_FIELD(double, "social.factor", "s", p.social.factor, "social layer stretch along the velocity"),
        EMONAV_NAV_FIELD(bool, "social.use_personal_zone", "", p.social.use_personal_zone, "the zone itself is drawn (else only the Gaussian about the centre)"),
        EMONAV_NAV_FIELD(double, "dijkstra.neutral_cost", "cost", p.dijkstra.neutral_cost, "navfn neutral cost"),
        EMONAV_NAV_FIELD(double, "dijkstra.cost_factor", "1", p.dijkstra.cost_factor, "navfn cost factor"),
        EMONAV_NAV_FIELD(bool, "dijkstra.use_astar", "", p.dijkstra.use_astar, "A* instead of Dijkstra"),
        EMONAV_NAV_FIELD(bool, "dijkstra.allow_unknown", "", p.dijkstra.allow_unknown, "plan through unknown cells"),
        EMONAV_NAV_FIELD(double, "dwa.max_vel_x", "m/s", p.dwa.max_vel_x, "forward speed limit"),
        EMONAV_NAV_FIELD(double, "dwa.min_vel_x", "m/s", p.dwa.min_vel_x, "least forward speed (negative: reverse)"),
        EMONAV_NAV_FIELD(double, "dwa.max_vel_y", "m/s", p.dwa.max_vel_y, "sideways speed limit (left)"),
        EMONAV_NAV_FIELD(double, "dwa.min_vel_y", "m/s", p.dwa.min_vel_y, "sideways speed limit (right)"),
        EMONAV_NAV_FIELD(double, "dwa.max_vel_trans", "m/s", p.dwa.max_vel_trans, "planar speed limit"),
        EMONAV_NAV_FIELD(double, "dwa.min_vel_trans", "m/s", p.dwa.min_vel_trans, "least planar speed of a moving sample"),
        EMONAV_NAV_FIELD(double, "dwa.max_vel_theta", "rad/s", p.dwa.max_vel_theta, "yaw rate limit"),
        EMONAV_NAV_FIELD(double, "dwa.min_vel_theta", "rad/s", p.dwa.min_vel_theta, "least yaw rate of a turn in place"),
        EMONAV_NAV_FIELD(double, "dwa.acc_lim_x", "m/s^2", p.dwa.acc_lim_x, "forward acceleration limit"),
        EMONAV_NAV_FIELD(double, "dwa.acc_lim_y", "m/s^2", p.dwa.acc_lim_y, "sideways acceleration limit"),
        EMONAV_NAV_FIELD(double, "dwa.acc_lim_theta", "rad/s^2", p.dwa.acc_lim_theta, "yaw acceleration limit"),
        EMONAV_NAV_FIELD(int, "dwa.vx_samples", "", p.dwa.vx_samples, "forward velocity samples"),
        EMONAV_NAV_FIELD(int, "dwa.vy_samples", "", p.dwa.vy_samples, "sideways velocity samples"),
        EMONAV_NAV_FIELD(int, "dwa.vth_samples", "", p.dwa.vth_samples, "yaw rate samples"),
        EMONAV_NAV_FIELD(double, "dwa.sim_time", "s", p.dwa.sim_time, "trajectory horizon"),
        EMONAV_NAV_FIELD(double, "dwa.sim_granularity", "m", p.dwa.sim_granularity, "step between trajectory points"),
        EMONAV_NAV_FIELD(double, "dwa.field_radius", "m", p.dwa.field_radius, "reach of the critics' distance fields"),
        EMONAV_NAV_FIELD(double, "dwa.path_distance", "1", p.dwa.weights.path_distance, "critic weight: distance to the path (path_distance_bias)"),
        EMONAV_NAV_FIELD(double, "dwa.goal_distance", "1", p.dwa.weights.goal_distance, "critic weight: distance to the local goal (goal_distance_bias)"),
        EMONAV_NAV_FIELD(double, "dwa.obstacle", "1", p.dwa.weights.obstacle, "critic weight: costmap cost (occdist_scale)"),
        EMONAV_NAV_FIELD(double, "dwa.people", "1", p.dwa.weights.people, "critic weight: closeness to people's zones"),
        EMONAV_NAV_FIELD(double, "follower.lookahead", "m", p.follower.lookahead, "carrot follower: carrot distance along the path"),
        EMONAV_NAV_FIELD(double, "follower.max_speed", "m/s", p.follower.max_speed, "carrot follower: cruise speed"),
        EMONAV_NAV_FIELD(double, "prediction.walker_speed", "m/s", p.prediction.walker_speed, "slower people are standing"),
        EMONAV_NAV_FIELD(double, "prediction.growth", "m/s", p.prediction.growth, "a walker's predicted zone grows this much per second ahead"),
        EMONAV_NAV_FIELD(double, "prediction.front_time", "s", p.prediction.front_time, "a walker's zone stretched ahead"),
        EMONAV_NAV_FIELD(double, "prediction.plan_horizon", "s", p.prediction.plan_horizon, "how far ahead the global plan sees walkers"),
        EMONAV_NAV_FIELD(bool, "manners.slow_down", "", p.manners.slow_down, "slow down near people"),
        EMONAV_NAV_FIELD(double, "manners.near_speed", "m/s", p.manners.near_speed, "speed cap at a zone's edge"),
        EMONAV_NAV_FIELD(double, "manners.slow_distance", "m", p.manners.slow_distance, "clearance from which the full speed is allowed"),
        Spec{"manners.keep_side", "", "right | left | none: side kept for oncoming walkers",
             Choice{[](const Outer& o) { return std::string(to_string(Project(const_cast<Outer&>(o)).manners.keep_side)); },
                    [](Outer& o, double, const std::string& t) { Project(o).manners.keep_side = parse_side(t); },
                    false}},
        EMONAV_NAV_FIELD(double, "manners.side_cost", "cost", p.manners.side_cost, "cost added on the side not kept for oncoming walkers"),
        EMONAV_NAV_FIELD(double, "recovery.wait_time", "s", p.recovery.wait_time, "recovery: stand still"),
        EMONAV_NAV_FIELD(double, "recovery.backoff_time", "s", p.recovery.backoff_time, "recovery: back away"),
        EMONAV_NAV_FIELD(double, "recovery.shrink_step", "m", p.recovery.shrink_step, "recovery: zone shrink per step"),
        EMONAV_NAV_FIELD(double, "recovery.shrink_period", "s", p.recovery.shrink_period, "recovery: time between shrink steps"),
        EMONAV_NAV_FIELD(double, "recovery.stall_time", "s", p.recovery.stall_time, "no progress this long counts as stuck"),
        EMONAV_NAV_FIELD(bool, "safety.enabled", "", p.safety.enabled, "last-line safety check on every command"),
        EMONAV_NAV_FIELD(double, "safety.person_margin", "m", p.safety.person_margin, "beyond robot + body radius"),
        EMONAV_NAV_FIELD(double, "safety.obstacle_margin", "m", p.safety.obstacle_margin, "beyond the footprint, from scan points and lethal cells"),
        EMONAV_NAV_FIELD(double, "safety.unmapped_margin", "m", p.safety.unmapped_margin, "more, from scan points the static map does not explain"),
        EMONAV_NAV_FIELD(double, "tracker.min_leg_probability", "1", p.tracker.min_leg_probability, "leg candidates below are ignored; with the node's leg detector it is replaced by the model's calibrated threshold"),
        EMONAV_NAV_FIELD(double, "tracker.max_missed_time", "s", p.tracker.max_missed_time, "a track unseen this long is dropped"),
    };
    // clang-format on
#undef EMONAV_NAV_FIELD
}

/// The table of NavigatorParams itself (built once, on first use).
inline const std::vector<core::FieldSpec<NavigatorParams>>& navigator_fields() {
    static const std::vector<core::FieldSpec<NavigatorParams>> table =
        navigator_fields_of<NavigatorParams, navigator_itself>();
    return table;
}

}  // namespace emonav::nav
