// Inline definitions of emonav/nav/detail/path_tracker.hpp, which includes this file at its end: not for direct use.
// The navigator's hold on the global path, and the carrot follower.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/detail/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace emonav::nav::detail {

inline constexpr std::size_t kPathReserve = 8192;  // poses; a 400 m path at 0.05 m cells
inline constexpr std::size_t kIndexSearch = 40;    // path poses searched ahead of the tracked index per tick
inline constexpr double kNearRobot = 0.4;          // [m] path poses this close to the robot are not checked for blocks

EMONAV_INLINE PathTracker::PathTracker() {
    path_.poses.reserve(kPathReserve);
    remaining_.poses.reserve(kPathReserve);
}

EMONAV_INLINE void PathTracker::set_path(const planning::Path& path, const core::Pose2& goal) {
    path_.poses.assign(path.poses.begin(), path.poses.end());
    index_ = 0;
    goal_yaw_ = goal.yaw;
}

EMONAV_INLINE void PathTracker::clear() {
    path_.poses.clear();
    remaining_.poses.clear();
    index_ = 0;
}

EMONAV_INLINE void PathTracker::advance(const core::Pose2& robot) {
    if (path_.poses.empty()) {
        remaining_.poses.clear();
        return;
    }
    double best = std::numeric_limits<double>::infinity();
    const std::size_t end = std::min(path_.poses.size(), index_ + kIndexSearch);
    for (std::size_t i = index_; i < end; ++i) {
        const double d = (path_.poses[i].position - robot.position).squaredNorm();
        if (d < best) best = d, index_ = i;
    }
    remaining_.poses.assign(path_.poses.begin() + static_cast<std::ptrdiff_t>(index_), path_.poses.end());
    remaining_.poses.back().yaw = goal_yaw_;
}

EMONAV_INLINE double PathTracker::remaining_length(const core::Vec2& robot) const {
    if (remaining_.poses.empty()) return std::numeric_limits<double>::infinity();
    return (remaining_.poses.front().position - robot).norm() + remaining_.length();
}

EMONAV_INLINE bool PathTracker::ahead_blocked(const core::Pose2& robot, double distance,
                                              const std::function<bool(const core::Vec2&)>& blocked) const {
    const auto& poses = path_.poses;
    double along = 0.0;
    for (std::size_t i = index_; i + 1 < poses.size() && along < distance; ++i) {
        const core::Vec2& next = poses[i + 1].position;
        along += (next - poses[i].position).norm();
        if ((next - robot.position).norm() <= kNearRobot) continue;
        if (blocked(next)) return true;
    }
    return false;
}

EMONAV_INLINE core::Vec2 PathTracker::direction_ahead(const core::Vec2& robot, double distance) const {
    const auto& poses = path_.poses;
    if (poses.empty()) return core::Vec2::Zero();
    std::size_t c = index_;
    double along = 0.0;
    while (c + 1 < poses.size() && along < distance) {
        along += (poses[c + 1].position - poses[c].position).norm();
        ++c;
    }
    const core::Vec2 d = poses[c].position - robot;
    return d.norm() > 1e-6 ? core::Vec2(d / d.norm()) : core::Vec2::Zero();
}

EMONAV_INLINE bool PathTracker::passes_within(const core::Vec2& centre, double radius) const {
    for (std::size_t i = index_; i < path_.poses.size(); ++i)
        if ((path_.poses[i].position - centre).squaredNorm() < radius * radius) return true;
    return false;
}

EMONAV_INLINE core::Twist2 PathTracker::follow(const core::Pose2& robot, const core::Vec2& goal,
                                               const FollowerParams& f) const {
    const auto& poses = path_.poses;
    core::Twist2 cmd;
    if (poses.empty()) return cmd;
    std::size_t c = index_;
    double along = 0.0;
    while (c + 1 < poses.size() && along < f.lookahead) {
        along += (poses[c + 1].position - poses[c].position).norm();
        ++c;
    }
    const core::Vec2 to = poses[c].position - robot.position;
    const double speed = f.max_speed * std::min(1.0, (goal - robot.position).norm() / f.slow_radius);
    if (to.norm() <= 1e-6) return cmd;
    const core::Vec2 v = robot.rotation().inverse() * (to.normalized() * speed);
    cmd.vx = v.x();
    cmd.vy = v.y();
    cmd.wz = std::clamp(1.5 * core::angle_diff(std::atan2(to.y(), to.x()), robot.yaw), -f.max_yaw_rate, f.max_yaw_rate);
    return cmd;
}

}  // namespace emonav::nav::detail
