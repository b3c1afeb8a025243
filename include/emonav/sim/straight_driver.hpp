#pragma once
/// \file
/// The simplest robot controller: drive straight at the goal (holonomic), turning to face it. Used to
/// record labelled scans without the navigation stack, and as a baseline.

#include <algorithm>
#include <cmath>

#include "emonav/core/geometry.hpp"

namespace emonav::sim {

/// Body-frame command towards `goal` at up to `speed` [m/s], slowing linearly within `slow_radius` [m]
/// and stopping within `tolerance` [m]; yaw rate 1.0 * heading error, clamped to `max_wz` [rad/s].
inline core::Twist2 straight_to_goal(const core::Pose2& pose, const core::Vec2& goal, double speed = 0.4,
                                     double tolerance = 0.2, double slow_radius = 1.0, double max_wz = 1.0) {
    const core::Vec2 to = goal - pose.position;
    const double d = to.norm();
    core::Twist2 cmd;
    if (!(d > tolerance)) return cmd;
    const double v = speed * std::min(1.0, d / std::max(slow_radius, 1e-9));
    const core::Vec2 local = pose.rotation().inverse() * (to / d * v);
    cmd.vx = local.x();
    cmd.vy = local.y();
    cmd.wz = std::clamp(core::angle_diff(std::atan2(to.y(), to.x()), pose.yaw), -max_wz, max_wz);
    return cmd;
}

}  // namespace emonav::sim
