// Inline definitions of emonav/planning/dwa_planner.hpp, which includes this file at its end: not for direct use.
// DwaPlanner: parameters, buffers, and compute() as a sequence of stages; the stages themselves are in
// impl/dwa_sampling.hpp (the velocity window and the samples' scores), impl/dwa_fields.hpp (the critics'
// fields) and impl/dwa_rollout.hpp (the forward simulation of one sample and its checks).
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/planning/dwa_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/planning/detail/dwa_common.hpp"

namespace emonav::planning {
namespace detail {

EMONAV_INLINE double move_toward(double value, double target, double step) {
    if (std::abs(target - value) <= step) return target;
    return value + (target > value ? step : -step);
}

}  // namespace detail

EMONAV_INLINE std::string_view to_string(DwaStatus status) {
    switch (status) {
        case DwaStatus::ok: return "ok";
        case DwaStatus::escaping: return "escaping";
        case DwaStatus::yielding: return "yielding";
        case DwaStatus::rotating_to_goal: return "rotating_to_goal";
        case DwaStatus::goal_reached: return "goal_reached";
        case DwaStatus::no_valid_trajectory: return "no_valid_trajectory";
        case DwaStatus::path_blocked: return "path_blocked";
        case DwaStatus::off_map: return "off_map";
        case DwaStatus::empty_path: return "empty_path";
    }
    return "unknown";
}

EMONAV_INLINE std::string_view to_string(DwaRejection rejection) {
    switch (rejection) {
        case DwaRejection::none: return "none";
        case DwaRejection::off_map: return "off_map";
        case DwaRejection::collision: return "collision";
        case DwaRejection::inscribed: return "inscribed";
        case DwaRejection::unreachable: return "unreachable";
        case DwaRejection::escape_failed: return "escape_failed";
        case DwaRejection::person: return "person";
    }
    return "unknown";
}

EMONAV_INLINE std::size_t dwa_velocity_samples(double lo, double hi, int n, double* out) {
    if (lo >= hi) {
        out[0] = lo;
        return 1;
    }
    const int count = std::max(2, n);
    const double step = (hi - lo) / static_cast<double>(count - 1);
    std::size_t k = 0;
    bool zero_done = !(lo < 0.0 && hi > 0.0);
    for (int i = 0; i < count; ++i) {
        const double v = i == count - 1 ? hi : lo + step * static_cast<double>(i);
        if (!zero_done && v >= 0.0) {
            if (v > 0.0) out[k++] = 0.0;
            zero_done = true;
        }
        out[k++] = std::abs(v) < 1e-12 ? 0.0 : v;
    }
    return k;
}

EMONAV_INLINE DwaPlanner::DwaPlanner() : DwaPlanner(DwaParams{}) {}

EMONAV_INLINE DwaPlanner::DwaPlanner(const DwaParams& params) : params_(params) {
    params_.validate();
    prepare_buffers();
}

EMONAV_INLINE void DwaPlanner::set_params(const DwaParams& params) {
    params.validate();
    params_ = params;
    prepare_buffers();
    reserved_resolution_ = 0.0;  // re-reserve the grids for the new parameters
    reset();
}

EMONAV_INLINE void DwaPlanner::reset() {
    for (int a = 0; a < 3; ++a) last_sign_[a] = lock_[a] = 0;
    xy_latched_ = false;
}

EMONAV_INLINE void DwaPlanner::prepare_buffers() {
    vx_values_.assign(static_cast<std::size_t>(params_.vx_samples) + 2, 0.0);
    vy_values_.assign(static_cast<std::size_t>(params_.vy_samples) + 2, 0.0);
    wz_values_.assign(static_cast<std::size_t>(params_.vth_samples) + 2, 0.0);
    const std::size_t max_samples = vx_values_.size() * vy_values_.size() * wz_values_.size();
    samples_.clear();
    samples_.reserve(max_samples);
    heap_.clear();
    heap_.reserve(max_samples);
    steps_ = std::max(1, static_cast<int>(std::ceil(params_.sim_time / params_.sim_granularity - 1e-9)));
    dt_ = params_.sim_time / steps_;
    own_result_.trajectory.poses.reserve(static_cast<std::size_t>(steps_) + 1);
    zones_.reserve(32);
    traj_x_.assign(static_cast<std::size_t>(steps_) + 1, 0.0);
    traj_y_.assign(static_cast<std::size_t>(steps_) + 1, 0.0);
    traj_yaw_.assign(static_cast<std::size_t>(steps_) + 1, 0.0);
}

EMONAV_INLINE void DwaPlanner::reserve_for(const costmap::Costmap2D& local) {
    // Upper bounds of the windows for this resolution, so that the grids never grow mid-run.
    const double res = local.resolution();
    const double top_speed = std::max(
        params_.max_vel_trans,
        std::hypot(std::max(params_.max_vel_x, -params_.min_vel_x), std::max(params_.max_vel_y, -params_.min_vel_y)));
    const double reach = top_speed * params_.sim_time;
    const std::size_t half = static_cast<std::size_t>(
        std::max(std::ceil(params_.field_radius / res), std::ceil((reach + params_.forward_point_distance) / res) + 2));
    const std::size_t side = std::min<std::size_t>(5 * half + 1, std::max(local.size_x(), local.size_y()));
    const std::size_t cells = std::min(side * side, local.cell_count());
    path_field_.reserve(cells);
    goal_field_.reserve(cells);
    front_field_.reserve(cells);
    escape_field_.reserve(cells);
    const std::size_t clearance_side = std::min<std::size_t>(
        2 * static_cast<std::size_t>(std::ceil((reach + params_.footprint.circumscribed_radius()) / res) + 2) + 1,
        std::max(local.size_x(), local.size_y()));
    clearance_.reserve(std::min(clearance_side * clearance_side, local.cell_count()), clearance_side);
    reserved_resolution_ = res;
    reserved_cells_ = local.cell_count();
}

EMONAV_INLINE void DwaPlanner::prepare_grids(const costmap::Costmap2D& local) {
    const double res = local.resolution();
    const core::Footprint& fp = params_.footprint;
    if (res != reserved_resolution_ || local.cell_count() != reserved_cells_) reserve_for(local);
    inscribed_d2_ = static_cast<float>(std::pow(fp.inscribed_radius() / res + 1e-9, 2));
    circumscribed_d2_ = static_cast<float>(std::pow(fp.circumscribed_radius() / res + 1e-9, 2));
}

EMONAV_INLINE const DwaResult& DwaPlanner::compute(const DwaState& state, const Path& global_path,
                                                   const costmap::Costmap2D& local) {
    compute(state, global_path, local, own_result_);
    return own_result_;
}

EMONAV_INLINE void DwaPlanner::brake(const DwaState& state, DwaStatus status, DwaResult& out) const {
    const double T = params_.control_period;
    const core::Twist2& v = state.velocity;
    out.status = status;
    out.cmd.vx =
        std::clamp(detail::move_toward(v.vx, 0.0, params_.acc_lim_x * T), params_.min_vel_x, params_.max_vel_x);
    out.cmd.vy =
        std::clamp(detail::move_toward(v.vy, 0.0, params_.acc_lim_y * T), params_.min_vel_y, params_.max_vel_y);
    out.cmd.wz = std::clamp(detail::move_toward(v.wz, 0.0, params_.acc_lim_theta * T), -params_.max_vel_theta,
                            params_.max_vel_theta);
    // Keep the planar speed cap (the braked vector only shrinks, so this is a no-op unless the robot
    // was already above the cap).
    const double speed = out.cmd.speed();
    if (speed > params_.max_vel_trans) {
        out.cmd.vx *= params_.max_vel_trans / speed;
        out.cmd.vy *= params_.max_vel_trans / speed;
    }
}

EMONAV_INLINE void DwaPlanner::update_oscillation(const core::Pose2& pose, const core::Twist2& cmd) {
    if (lock_[0] != 0 || lock_[1] != 0 || lock_[2] != 0) {
        if ((pose.position - lock_pose_.position).norm() > params_.oscillation_reset_dist ||
            std::abs(core::angle_diff(pose.yaw, lock_pose_.yaw)) > params_.oscillation_reset_angle) {
            lock_[0] = lock_[1] = lock_[2] = 0;
        }
    }
    const double values[3] = {cmd.vx, cmd.vy, cmd.wz};
    const bool slow_x = std::abs(cmd.vx) <= params_.oscillation_x_only_threshold;
    for (int a = 0; a < 3; ++a) {
        const int s = dwa::sign_of(values[a]);
        if (s == 0) continue;
        if (last_sign_[a] != 0 && s != last_sign_[a] && (a == 0 || slow_x)) {
            lock_[a] = s;
            lock_pose_ = pose;
        }
        last_sign_[a] = s;
    }
}

EMONAV_INLINE bool DwaPlanner::goal_mode(const DwaState& state, const core::Pose2& goal,
                                         const costmap::Cell& robot_cell, const costmap::Costmap2D& local,
                                         DwaResult& out) {
    out.local_goal = out.carrot = goal.position;
    // Clearance around the robot for the in-place turn (one period of braking motion at most).
    const int half = static_cast<int>(std::ceil(
                         (params_.footprint.circumscribed_radius() + state.velocity.speed() * params_.control_period) /
                         local.resolution())) +
                     2;
    clearance_.compute(local, dwa::square_window(local, robot_cell, half), params_.unknown_is_obstacle);
    const double T = params_.control_period;
    const core::Twist2& v = state.velocity;
    const double err = core::angle_diff(goal.yaw, state.pose.yaw);
    core::Twist2 cmd;
    cmd.vx = std::clamp(detail::move_toward(v.vx, 0.0, params_.acc_lim_x * T), params_.min_vel_x, params_.max_vel_x);
    cmd.vy = std::clamp(detail::move_toward(v.vy, 0.0, params_.acc_lim_y * T), params_.min_vel_y, params_.max_vel_y);
    double target = 0.0;
    if (std::abs(err) > params_.yaw_goal_tolerance) {
        // The fastest turn that can still stop on the goal heading, and no overshoot within one period.
        const double mag = std::min(
            {params_.max_vel_theta, std::sqrt(2.0 * params_.acc_lim_theta * std::abs(err)), std::abs(err) / T});
        target = err > 0.0 ? mag : -mag;
    }
    cmd.wz = std::clamp(detail::move_toward(v.wz, target, params_.acc_lim_theta * T), -params_.max_vel_theta,
                        params_.max_vel_theta);
    const double speed = cmd.speed();
    if (speed > params_.max_vel_trans) {
        cmd.vx *= params_.max_vel_trans / speed;
        cmd.vy *= params_.max_vel_trans / speed;
    }
    // The turn to the goal heading must not swing the footprint into an obstacle (a circle cannot):
    // sweep the remaining turn in 0.05 rad steps, plus the pose one period ahead.
    bool off = false, collision_now = false, collision = false;
    float d2 = 0.0f;
    std::uint8_t cost = 0;
    pose_bad(local, state.pose, off, collision_now, d2, cost);
    if (!collision_now) {
        const core::Pose2 next = core::integrate(state.pose, cmd, T);
        pose_bad(local, next, off, collision, d2, cost);
        if (params_.footprint.shape() == core::Footprint::Shape::polygon && !collision && !off) {
            const int steps = static_cast<int>(std::ceil(std::abs(err) / 0.05));
            for (int k = 1; k <= steps && !collision; ++k) {
                const core::Pose2 turned(next.position, state.pose.yaw + err * static_cast<double>(k) / steps);
                bool o = false;
                pose_bad(local, turned, o, collision, d2, cost);
            }
        }
        if (off || collision) {
            brake(state, DwaStatus::no_valid_trajectory, out);
            return true;
        }
    }
    out.cmd = cmd;
    const bool stopped = cmd.vx == 0.0 && cmd.vy == 0.0 && cmd.wz == 0.0;
    out.status = (std::abs(err) <= params_.yaw_goal_tolerance && stopped) ? DwaStatus::goal_reached
                                                                          : DwaStatus::rotating_to_goal;
    return true;
}

EMONAV_INLINE void DwaPlanner::compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                                       DwaResult& out) {
    compute(state, global_path, local, no_zones_, out);
}

EMONAV_INLINE void DwaPlanner::compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                                       const std::vector<MovingZone>& zones, DwaResult& out) {
    validate_inputs(state, global_path, local, zones);  // nothing is changed before this
    begin_result(state, out);
    if (global_path.empty()) {
        brake(state, DwaStatus::empty_path, out);
        return;
    }
    costmap::Cell robot_cell;
    if (!local.world_to_map(state.pose.position, robot_cell)) {
        brake(state, DwaStatus::off_map, out);
        return;
    }
    prepare_grids(local);
    const core::Pose2& goal = global_path.poses.back();
    if (latch_goal(state.pose.position, goal)) {
        goal_mode(state, goal, robot_cell, local, out);
        return;
    }
    const double goal_dist = (goal.position - state.pose.position).norm();
    const double fastest = sample_window(state, goal_dist, out);
    if (samples_.empty()) {
        brake(state, DwaStatus::no_valid_trajectory, out);
        return;
    }
    if (!prepare_fields(state, robot_cell, fastest, global_path, local, out)) {
        brake(state, DwaStatus::path_blocked, out);
        return;
    }
    select_zones(state, zones, fastest);
    out.zones_considered = zones_.size();
    score_end_points(state, goal_dist, local, out);
    const std::int64_t best = choose_sample(state, local, out);
    if (best < 0) {
        brake(state, DwaStatus::no_valid_trajectory, out);
        return;
    }
    finish(state, static_cast<std::size_t>(best), samples_[static_cast<std::size_t>(best)].scores.total, out);
}

EMONAV_INLINE void DwaPlanner::validate_inputs(const DwaState& state, const Path& global_path,
                                               const costmap::Costmap2D& local,
                                               const std::vector<MovingZone>& zones) const {
    state.pose.validate("DwaState.pose");
    state.velocity.validate("DwaState.velocity");
    require(!(state.speed_limit <= 0.0) && !std::isnan(state.speed_limit), "DwaState", "speed_limit", state.speed_limit,
            "must be > 0 (infinity: no limit)");
    require(state.speed_limit_axis.allFinite(), "DwaState", "speed_limit_axis", state.speed_limit_axis.transpose(),
            "must be finite");
    for (std::size_t i = 0; i < global_path.poses.size(); ++i) {
        if (!global_path.poses[i].is_finite())
            throw field_error("Path", "poses[" + std::to_string(i) + "]", global_path.poses[i].position.transpose(),
                              "must be finite (x, y and yaw)");
    }
    for (const MovingZone& z : zones) z.validate("DwaPlanner::compute: zone");
    require(local.cell_count() > 0, "DwaPlanner::compute", "local.cell_count()", local.cell_count(),
            "the local costmap is empty");
}

EMONAV_INLINE void DwaPlanner::begin_result(const DwaState& state, DwaResult& out) {
    out.trajectory.poses.clear();
    out.chosen = DwaCandidate{};
    out.best_rejected = DwaCandidate{};
    out.samples = out.rolled_out = out.rejected = out.person_rejections = out.zones_considered = 0;
    out.blocking_zone_id = -1;
    out.window = {};
    out.closest_path_index = 0;
    out.local_goal = out.carrot = state.pose.position;
}

EMONAV_INLINE bool DwaPlanner::latch_goal(const core::Vec2& robot, const core::Pose2& goal) {
    // ROS latch_xy_goal_tolerance: once inside the xy tolerance, stay in goal mode (until the goal moves).
    if (xy_latched_ && (goal.position - latched_goal_).norm() > params_.xy_goal_tolerance) xy_latched_ = false;
    if ((goal.position - robot).norm() <= params_.xy_goal_tolerance) {
        xy_latched_ = true;
        latched_goal_ = goal.position;
    }
    return xy_latched_;
}

EMONAV_INLINE void DwaPlanner::finish(const DwaState& state, std::size_t best, double best_total, DwaResult& out) {
    Sample& chosen = samples_[best];
    chosen.scores.total = best_total;
    out.chosen.present = true;
    out.chosen.twist = chosen.twist;
    out.chosen.scores = chosen.scores;
    out.chosen.rejection = DwaRejection::none;
    out.cmd = chosen.twist;
    out.status = escape_mode_ ? DwaStatus::escaping : (soft_walkers_ ? DwaStatus::yielding : DwaStatus::ok);
    fill_trajectory(state.pose, chosen.twist, out.trajectory);
    update_oscillation(state.pose, chosen.twist);
}

}  // namespace emonav::planning
