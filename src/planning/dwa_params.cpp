#include "emonav/planning/dwa_params.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/error.hpp"

namespace emonav::planning {
namespace {

constexpr const char* kParams = "DwaParams";
constexpr const char* kWeights = "DwaCriticWeights";

void require_finite(double value, const char* where, const char* field) {
    require(std::isfinite(value), where, field, value, "must be finite");
}
void require_positive(double value, const char* field) {
    require(std::isfinite(value) && value > 0.0, kParams, field, value, "must be finite and > 0");
}
void require_non_negative(double value, const char* where, const char* field) {
    require(std::isfinite(value) && value >= 0.0, where, field, value, "must be finite and >= 0");
}
void require_samples(int value, const char* field) {
    require(value >= 1 && value <= 200, kParams, field, value, "must be in [1, 200]");
}

}  // namespace

void DwaCriticWeights::validate() const {
    require_non_negative(obstacle, kWeights, "obstacle");
    require_non_negative(path_distance, kWeights, "path_distance");
    require_non_negative(path_alignment, kWeights, "path_alignment");
    require_non_negative(goal_distance, kWeights, "goal_distance");
    require_non_negative(goal_heading, kWeights, "goal_heading");
    require_non_negative(progress, kWeights, "progress");
    require_non_negative(oscillation, kWeights, "oscillation");
    require_non_negative(twirling, kWeights, "twirling");
    require_non_negative(escape, kWeights, "escape");
    require_non_negative(people, kWeights, "people");
    require_non_negative(people_intrusion, kWeights, "people_intrusion");
}

DwaParams DwaParams::naoqi() {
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

void DwaParams::validate() const {
    require_finite(max_vel_x, kParams, "max_vel_x");
    require_finite(min_vel_x, kParams, "min_vel_x");
    require_finite(max_vel_y, kParams, "max_vel_y");
    require_finite(min_vel_y, kParams, "min_vel_y");
    require(max_vel_x >= 0.0, kParams, "max_vel_x", max_vel_x, "must be >= 0 (zero must be a valid vx)");
    require(min_vel_x <= 0.0, kParams, "min_vel_x", min_vel_x, "must be <= 0 (zero must be a valid vx)");
    require(max_vel_y >= 0.0, kParams, "max_vel_y", max_vel_y, "must be >= 0 (zero must be a valid vy)");
    require(min_vel_y <= 0.0, kParams, "min_vel_y", min_vel_y, "must be <= 0 (zero must be a valid vy)");
    require(max_vel_x > min_vel_x || max_vel_y > min_vel_y, kParams, "max_vel_x", max_vel_x,
            "x and y ranges are both empty: the robot could not translate");
    require_positive(max_vel_trans, "max_vel_trans");
    require_positive(max_vel_theta, "max_vel_theta");
    require_non_negative(min_vel_trans, kParams, "min_vel_trans");
    require_non_negative(min_vel_theta, kParams, "min_vel_theta");
    require(min_vel_trans <= max_vel_trans, kParams, "min_vel_trans", min_vel_trans, "must be <= max_vel_trans");
    require(min_vel_theta <= max_vel_theta, kParams, "min_vel_theta", min_vel_theta, "must be <= max_vel_theta");
    require_positive(acc_lim_x, "acc_lim_x");
    require_positive(acc_lim_y, "acc_lim_y");
    require_positive(acc_lim_theta, "acc_lim_theta");

    require_samples(vx_samples, "vx_samples");
    require_samples(vy_samples, "vy_samples");
    require_samples(vth_samples, "vth_samples");
    require_positive(sim_time, "sim_time");
    require_positive(sim_granularity, "sim_granularity");
    require(sim_granularity <= sim_time, kParams, "sim_granularity", sim_granularity, "must be <= sim_time");
    require(sim_time / sim_granularity <= 10000.0, kParams, "sim_granularity", sim_granularity,
            "gives more than 10000 steps per trajectory");
    require_positive(control_period, "control_period");

    // From rest the window reaches acc_lim * control_period; something must pass the min-speed filter.
    const double reachable_trans = std::max(std::min(acc_lim_x * control_period, std::max(max_vel_x, -min_vel_x)),
                                            std::min(acc_lim_y * control_period, std::max(max_vel_y, -min_vel_y)));
    const double reachable_theta = std::min(acc_lim_theta * control_period, max_vel_theta);
    require(min_vel_trans <= reachable_trans + 1e-12 || min_vel_theta <= reachable_theta + 1e-12, kParams,
            "min_vel_trans", min_vel_trans,
            "above the speed reachable from rest in one control period, and so is min_vel_theta: "
            "the planner could never start");

    weights.validate();
    require_non_negative(forward_point_distance, kParams, "forward_point_distance");
    require_non_negative(carrot_distance, kParams, "carrot_distance");
    require_positive(field_radius, "field_radius");
    require(field_radius <= 100.0, kParams, "field_radius", field_radius, "must be <= 100 m");
    require_non_negative(oscillation_reset_dist, kParams, "oscillation_reset_dist");
    require_non_negative(oscillation_reset_angle, kParams, "oscillation_reset_angle");
    require_non_negative(oscillation_x_only_threshold, kParams, "oscillation_x_only_threshold");
    require_non_negative(xy_goal_tolerance, kParams, "xy_goal_tolerance");
    require_positive(people_cost_distance, "people_cost_distance");
    require_non_negative(zone_tolerance, kParams, "zone_tolerance");
    require_non_negative(yaw_goal_tolerance, kParams, "yaw_goal_tolerance");
}

}  // namespace emonav::planning
