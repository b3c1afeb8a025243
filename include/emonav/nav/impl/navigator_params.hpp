// Inline definitions of emonav/nav/navigator_params.hpp, which includes this file at its end: not for direct use.
// NavigatorParams and its parts: names and validation.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/navigator_params.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/error.hpp"

namespace emonav::nav {
namespace detail {

EMONAV_INLINE void positive(double v, std::string_view self, std::string_view field) {
    require(std::isfinite(v) && v > 0.0, self, field, v, "must be finite and > 0");
}
EMONAV_INLINE void non_negative(double v, std::string_view self, std::string_view field) {
    require(std::isfinite(v) && v >= 0.0, self, field, v, "must be finite and >= 0");
}

}  // namespace detail

EMONAV_INLINE std::string_view to_string(LocalController c) { return c == LocalController::dwa ? "dwa" : "follower"; }

EMONAV_INLINE LocalController parse_local_controller(std::string_view text, std::string_view where) {
    if (text == "dwa") return LocalController::dwa;
    if (text == "follower") return LocalController::follower;
    throw field_error(where, "local_controller", text, "expected dwa or follower");
}

EMONAV_INLINE std::string_view to_string(Side s) {
    switch (s) {
        case Side::right: return "right";
        case Side::left: return "left";
        case Side::none: return "none";
    }
    return "none";
}

EMONAV_INLINE Side parse_side(std::string_view text, std::string_view where) {
    for (Side s : {Side::right, Side::left, Side::none})
        if (text == to_string(s)) return s;
    throw field_error(where, "keep_side", text, "expected right, left or none");
}

EMONAV_INLINE void PredictionParams::validate() const {
    constexpr std::string_view self = "PredictionParams";
    detail::non_negative(walker_speed, self, "walker_speed");
    detail::non_negative(growth, self, "growth");
    detail::non_negative(walker_margin, self, "walker_margin");
    require(std::isfinite(speed_error) && speed_error >= 0.0 && speed_error < 1.0, self, "speed_error", speed_error,
            "must lie in [0, 1)");
    detail::non_negative(front_time, self, "front_time");
    require(front_time <= 10.0, self, "front_time", front_time, "must be <= 10 s");
    detail::non_negative(plan_horizon, self, "plan_horizon");
    require(plan_horizon <= 60.0, self, "plan_horizon", plan_horizon, "must be <= 60 s");
    detail::non_negative(arrival_slack, self, "arrival_slack");
}

EMONAV_INLINE void MannersParams::validate() const {
    constexpr std::string_view self = "MannersParams";
    detail::positive(near_speed, self, "near_speed");
    detail::positive(slow_distance, self, "slow_distance");
    require(std::isfinite(side_cost) && side_cost >= 0.0 && side_cost <= 252.0, self, "side_cost", side_cost,
            "must lie in [0, 252] (a bias, never an obstacle)");
    detail::non_negative(side_width, self, "side_width");
    require(std::isfinite(oncoming_angle_deg) && oncoming_angle_deg >= 0.0 && oncoming_angle_deg <= 180.0, self,
            "oncoming_angle_deg", oncoming_angle_deg, "must lie in [0, 180]");
}

EMONAV_INLINE void RecoveryParams::validate() const {
    constexpr std::string_view self = "RecoveryParams";
    detail::non_negative(wait_time, self, "wait_time");
    detail::non_negative(backoff_time, self, "backoff_time");
    detail::positive(backoff_speed, self, "backoff_speed");
    detail::positive(shrink_step, self, "shrink_step");
    detail::positive(shrink_period, self, "shrink_period");
    detail::non_negative(safety_margin, self, "safety_margin");
    detail::positive(blocked_retry_period, self, "blocked_retry_period");
    detail::non_negative(clear_time, self, "clear_time");
    detail::positive(stall_time, self, "stall_time");
    detail::positive(stall_progress, self, "stall_progress");
}

EMONAV_INLINE void SafetyParams::validate() const {
    constexpr std::string_view self = "SafetyParams";
    detail::non_negative(obstacle_margin, self, "obstacle_margin");
    detail::non_negative(unmapped_margin, self, "unmapped_margin");
    detail::non_negative(person_margin, self, "person_margin");
    detail::non_negative(look_ahead, self, "look_ahead");
    require(look_ahead <= 10.0, self, "look_ahead", look_ahead, "must be <= 10 s");
}

EMONAV_INLINE void FollowerParams::validate() const {
    constexpr std::string_view self = "FollowerParams";
    detail::positive(lookahead, self, "lookahead");
    detail::positive(max_speed, self, "max_speed");
    detail::positive(max_yaw_rate, self, "max_yaw_rate");
    detail::positive(slow_radius, self, "slow_radius");
}

EMONAV_INLINE void NavigatorParams::validate() const {
    constexpr std::string_view self = "NavigatorParams";
    detail::positive(goal_tolerance, self, "goal_tolerance");
    detail::non_negative(footprint_padding, self, "footprint_padding");
    require(footprint_padding <= 1.0, self, "footprint_padding", footprint_padding, "must be <= 1 m");
    detail::positive(scan_timeout, self, "scan_timeout");
    detail::non_negative(zone_margin, self, "zone_margin");
    detail::non_negative(people_memory, self, "people_memory");
    detail::non_negative(walker_memory, self, "walker_memory");
    detail::positive(local_size, self, "local_size");
    detail::non_negative(local_update_period, self, "local_update_period");
    detail::non_negative(inflation_radius, self, "inflation_radius");
    detail::positive(cost_scaling_factor, self, "cost_scaling_factor");
    detail::positive(obstacle_range, self, "obstacle_range");
    detail::positive(raytrace_range, self, "raytrace_range");
    detail::positive(replan_period, self, "replan_period");
    detail::non_negative(block_check_distance, self, "block_check_distance");
    detail::non_negative(plan_hysteresis, self, "plan_hysteresis");
    detector.validate();
    tracker.validate();
    proxemics.validate();
    social.validate();
    prediction.validate();
    manners.validate();
    dijkstra.validate();
    dwa.validate();
    follower.validate();
    recovery.validate();
    safety.validate();
}

namespace detail {

EMONAV_INLINE costmap::ObservationSource laser_source(const NavigatorParams& params) {
    costmap::ObservationSource s = costmap::laser_source();
    s.obstacle_range = params.obstacle_range;
    s.raytrace_range = params.raytrace_range;
    return s;
}

EMONAV_INLINE costmap::InflationParams inflation(const NavigatorParams& params) {
    costmap::InflationParams p;
    p.inflation_radius =
        std::max(params.inflation_radius, params.footprint.circumscribed_radius() + params.footprint_padding);
    p.cost_scaling_factor = params.cost_scaling_factor;
    return p;
}

}  // namespace detail

EMONAV_INLINE costmap::GlobalCostmapParams global_costmap_params(const NavigatorParams& params) {
    costmap::GlobalCostmapParams p;
    p.footprint = params.footprint.padded(params.footprint_padding);
    p.obstacle_layer.sources = {detail::laser_source(params)};
    p.obstacle_layer.track_unknown_space = params.track_unknown_space;
    p.inflation = detail::inflation(params);
    p.track_unknown_space = params.track_unknown_space;
    return p;
}

EMONAV_INLINE costmap::LocalCostmapParams local_costmap_params(const NavigatorParams& params) {
    costmap::LocalCostmapParams p;
    p.size_m = params.local_size;
    p.footprint = params.footprint.padded(params.footprint_padding);
    p.obstacle_layer.sources = {detail::laser_source(params)};
    p.obstacle_layer.track_unknown_space = params.track_unknown_space;
    p.inflation = detail::inflation(params);
    p.track_unknown_space = params.track_unknown_space;
    return p;
}

}  // namespace emonav::nav
