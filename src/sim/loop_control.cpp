// The loop's local control: DWA or carrot follower on the global path.
#include "loop_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace emonav::sim::detail {

namespace {

constexpr std::size_t kPathReserve = 8192;  // poses; a 400 m path at 0.05 m cells
constexpr std::size_t kIndexSearch = 40;    // path poses searched ahead of the tracked index per tick

planning::DwaParams dwa_params(const RunnerParams& params, const Scenario& sc) {
    planning::DwaParams p = params.dwa;
    p.max_vel_x = std::min(p.max_vel_x, sc.pepper.max_linear);
    p.max_vel_trans = std::min(p.max_vel_trans, sc.pepper.max_linear);
    p.control_period = sc.control_dt();
    p.xy_goal_tolerance = std::min(p.xy_goal_tolerance, 0.5 * sc.goal_tolerance);
    p.footprint = core::Footprint::circle(sc.pepper.radius);
    return p;
}

}  // namespace

Controller::Controller(const RunnerParams& params, const Scenario& scenario)
    : params_(params),
      scenario_(scenario),
      use_dwa_(params.local_planner == LocalPlanner::dwa),
      dwa_(dwa_params(params, scenario)) {
    path_.poses.reserve(kPathReserve);
    remaining_.poses.reserve(kPathReserve);
}

void Controller::set_path(const planning::Path& path) {
    path_.poses.assign(path.poses.begin(), path.poses.end());
    index_ = 0;
}

void Controller::clear_path() {
    path_.poses.clear();
    index_ = 0;
}

bool Controller::path_ahead_blocked(const core::Pose2& robot, const std::function<bool(const core::Vec2&)>& blocked) const {
    const auto& poses = path_.poses;
    double along = 0.0;
    for (std::size_t i = index_; i + 1 < poses.size() && along < params_.block_check_distance; ++i) {
        const core::Vec2& next = poses[i + 1].position;
        along += (next - poses[i].position).norm();
        if ((next - robot.position).norm() <= 0.4) continue;
        if (blocked(next)) return true;
    }
    return false;
}

void Controller::advance_index(const core::Pose2& robot) {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t end = std::min(path_.poses.size(), index_ + kIndexSearch);
    for (std::size_t i = index_; i < end; ++i) {
        const double d = (path_.poses[i].position - robot.position).squaredNorm();
        if (d < best) best = d, index_ = i;
    }
}

core::Twist2 Controller::command(const core::Pose2& robot, const core::Twist2& velocity, const costmap::Costmap2D& local,
                                 bool& replan) {
    replan = false;
    if (path_.poses.empty()) return {};
    advance_index(robot);
    if (!use_dwa_) return follow_carrot(robot);
    remaining_.poses.assign(path_.poses.begin() + static_cast<std::ptrdiff_t>(index_), path_.poses.end());
    remaining_.poses.back().yaw = scenario_.goal.yaw;
    dwa_.compute({robot, velocity}, remaining_, local, dwa_result_);
    if (dwa_result_.status == planning::DwaStatus::no_valid_trajectory) ++dwa_no_trajectory_;
    replan = dwa_result_.status == planning::DwaStatus::no_valid_trajectory ||
             dwa_result_.status == planning::DwaStatus::path_blocked;
    return dwa_result_.cmd;
}

core::Twist2 Controller::follow_carrot(const core::Pose2& robot) const {
    const auto& poses = path_.poses;
    std::size_t c = index_;
    double along = 0.0;
    while (c + 1 < poses.size() && along < params_.lookahead) {
        along += (poses[c + 1].position - poses[c].position).norm();
        ++c;
    }
    const core::Vec2 to = poses[c].position - robot.position;
    const double goal_d = (scenario_.goal.position - robot.position).norm();
    const double speed = params_.max_speed * std::min(1.0, goal_d / params_.slow_radius);
    core::Twist2 cmd;
    if (to.norm() <= 1e-6) return cmd;
    const core::Vec2 v = robot.rotation().inverse() * (to.normalized() * speed);
    cmd.vx = v.x();
    cmd.vy = v.y();
    cmd.wz = std::clamp(1.5 * core::angle_diff(std::atan2(to.y(), to.x()), robot.yaw), -params_.max_yaw_rate,
                        params_.max_yaw_rate);
    return cmd;
}

}  // namespace emonav::sim::detail
