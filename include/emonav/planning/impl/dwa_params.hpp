// Inline definitions of emonav/planning/dwa_params.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/planning/dwa_params.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/error.hpp"

namespace emonav::planning {
namespace detail {

inline constexpr const char* kParams = "DwaParams";
inline constexpr const char* kWeights = "DwaCriticWeights";

EMONAV_INLINE void require_finite(double value, const char* where, const char* field) {
    require(std::isfinite(value), where, field, value, "must be finite");
}
EMONAV_INLINE void require_positive(double value, const char* field) {
    require(std::isfinite(value) && value > 0.0, kParams, field, value, "must be finite and > 0");
}
EMONAV_INLINE void require_non_negative(double value, const char* where, const char* field) {
    require(std::isfinite(value) && value >= 0.0, where, field, value, "must be finite and >= 0");
}
EMONAV_INLINE void require_samples(int value, const char* field) {
    require(value >= 1 && value <= 200, kParams, field, value, "must be in [1, 200]");
}

}  // namespace detail

EMONAV_INLINE void DwaCriticWeights::validate() const {
    detail::require_non_negative(obstacle, detail::kWeights, "obstacle");
    detail::require_non_negative(path_distance, detail::kWeights, "path_distance");
    detail::require_non_negative(path_alignment, detail::kWeights, "path_alignment");
    detail::require_non_negative(goal_distance, detail::kWeights, "goal_distance");
    detail::require_non_negative(goal_heading, detail::kWeights, "goal_heading");
    detail::require_non_negative(progress, detail::kWeights, "progress");
    detail::require_non_negative(oscillation, detail::kWeights, "oscillation");
    detail::require_non_negative(twirling, detail::kWeights, "twirling");
    detail::require_non_negative(escape, detail::kWeights, "escape");
    detail::require_non_negative(people, detail::kWeights, "people");
    detail::require_non_negative(people_intrusion, detail::kWeights, "people_intrusion");
}

EMONAV_INLINE DwaParams DwaParams::naoqi() {
    DwaParams p;
    p.max_vel_x = 0.35;
    p.max_vel_y = 0.35;
    p.min_vel_y = -0.35;
    p.max_vel_trans = 0.35;
    p.max_vel_theta = 1.0;
    p.acc_lim_x = 0.3;
    p.acc_lim_y = 0.3;
    p.acc_lim_theta = 0.75;
    p.min_vel_trans = 0.025;
    p.min_vel_theta = 0.05;
    return p;
}

EMONAV_INLINE void DwaParams::validate() const {
    detail::require_finite(max_vel_x, detail::kParams, "max_vel_x");
    detail::require_finite(min_vel_x, detail::kParams, "min_vel_x");
    detail::require_finite(max_vel_y, detail::kParams, "max_vel_y");
    detail::require_finite(min_vel_y, detail::kParams, "min_vel_y");
    require(max_vel_x >= 0.0, detail::kParams, "max_vel_x", max_vel_x, "must be >= 0 (zero must be a valid vx)");
    require(min_vel_x <= 0.0, detail::kParams, "min_vel_x", min_vel_x, "must be <= 0 (zero must be a valid vx)");
    require(max_vel_y >= 0.0, detail::kParams, "max_vel_y", max_vel_y, "must be >= 0 (zero must be a valid vy)");
    require(min_vel_y <= 0.0, detail::kParams, "min_vel_y", min_vel_y, "must be <= 0 (zero must be a valid vy)");
    require(max_vel_x > min_vel_x || max_vel_y > min_vel_y, detail::kParams, "max_vel_x", max_vel_x,
            "x and y ranges are both empty: the robot could not translate");
    detail::require_positive(max_vel_trans, "max_vel_trans");
    detail::require_positive(max_vel_theta, "max_vel_theta");
    detail::require_non_negative(min_vel_trans, detail::kParams, "min_vel_trans");
    detail::require_non_negative(min_vel_theta, detail::kParams, "min_vel_theta");
    require(min_vel_trans <= max_vel_trans, detail::kParams, "min_vel_trans", min_vel_trans,
            "must be <= max_vel_trans");
    require(min_vel_theta <= max_vel_theta, detail::kParams, "min_vel_theta", min_vel_theta,
            "must be <= max_vel_theta");
    detail::require_positive(acc_lim_x, "acc_lim_x");
    detail::require_positive(acc_lim_y, "acc_lim_y");
    detail::require_positive(acc_lim_theta, "acc_lim_theta");

    detail::require_samples(vx_samples, "vx_samples");
    detail::require_samples(vy_samples, "vy_samples");
    detail::require_samples(vth_samples, "vth_samples");
    detail::require_positive(sim_time, "sim_time");
    detail::require_positive(sim_granularity, "sim_granularity");
    require(sim_granularity <= sim_time, detail::kParams, "sim_granularity", sim_granularity, "must be <= sim_time");
    require(sim_time / sim_granularity <= 10000.0, detail::kParams, "sim_granularity", sim_granularity,
            "gives more than 10000 steps per trajectory");
    detail::require_positive(control_period, "control_period");

    // From rest the window reaches acc_lim * control_period; something must pass the min-speed filter.
    const double reachable_trans = std::max(std::min(acc_lim_x * control_period, std::max(max_vel_x, -min_vel_x)),
                                            std::min(acc_lim_y * control_period, std::max(max_vel_y, -min_vel_y)));
    const double reachable_theta = std::min(acc_lim_theta * control_period, max_vel_theta);
    require(min_vel_trans <= reachable_trans + 1e-12 || min_vel_theta <= reachable_theta + 1e-12, detail::kParams,
            "min_vel_trans", min_vel_trans,
            "above the speed reachable from rest in one control period, and so is min_vel_theta: "
            "the planner could never start");

    weights.validate();
    detail::require_non_negative(forward_point_distance, detail::kParams, "forward_point_distance");
    detail::require_non_negative(carrot_distance, detail::kParams, "carrot_distance");
    detail::require_positive(field_radius, "field_radius");
    require(field_radius <= 100.0, detail::kParams, "field_radius", field_radius, "must be <= 100 m");
    detail::require_non_negative(oscillation_reset_dist, detail::kParams, "oscillation_reset_dist");
    detail::require_non_negative(oscillation_reset_angle, detail::kParams, "oscillation_reset_angle");
    detail::require_non_negative(oscillation_x_only_threshold, detail::kParams, "oscillation_x_only_threshold");
    detail::require_non_negative(xy_goal_tolerance, detail::kParams, "xy_goal_tolerance");
    detail::require_positive(people_cost_distance, "people_cost_distance");
    detail::require_non_negative(zone_tolerance, detail::kParams, "zone_tolerance");
    detail::require_non_negative(yaw_goal_tolerance, detail::kParams, "yaw_goal_tolerance");
}

}  // namespace emonav::planning
