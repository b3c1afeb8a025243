// The last-line safety check.
#include "emonav/nav/safety_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"

namespace emonav::nav {
namespace {

constexpr double kStep = 0.05;        // [s] simulation step of the check
// [m] a command is blamed only when it keeps this much less clearance than braking would (motion along a
// wall at the footprint's edge varies the clearance by millimetres).
constexpr double kTie = 0.02;
constexpr double kInscribedCell = -0.1;  // [m] clearance of a centre on an inscribed cell
constexpr double kLethalCell = -0.3;     // [m] ... on a lethal cell

double toward(double value, double target, double step) {
    if (std::abs(target - value) <= step) return target;
    return value + (target > value ? step : -step);
}

}  // namespace

SafetyCheck::SafetyCheck(const SafetyParams& params, const SafetyLimits& limits) : params_(params), limits_(limits) {
    params_.validate();
    constexpr std::string_view self = "SafetyLimits";
    for (const auto& [v, f] : {std::pair{limits.acc_x, "acc_x"}, std::pair{limits.acc_y, "acc_y"},
                               std::pair{limits.acc_theta, "acc_theta"},
                               std::pair{limits.control_period, "control_period"}})
        require(std::isfinite(v) && v > 0.0, self, f, v, "must be finite and > 0");
    require(std::isfinite(limits.robot_radius) && limits.robot_radius >= 0.0, self, "robot_radius",
            limits.robot_radius, "must be finite and >= 0");
    require(std::isfinite(limits.person_distance) && limits.person_distance >= 0.0, self, "person_distance",
            limits.person_distance, "must be finite and >= 0");
    points_.reserve(1024);
}

void SafetyCheck::set_scan(const core::LaserScan* scan, const core::Pose2& sensor, const core::Pose2& robot) {
    if (!scan) return;
    points_.clear();
    // Anything the robot can reach within the horizon: 1 m/s for 2 s is more than Pepper's 0.55 m/s with
    // braking; beyond it no point can matter.
    const double reach = 2.0 + limits_.robot_radius + params_.obstacle_margin;
    for (std::size_t i = 0; i < scan->size(); ++i) {
        if (!scan->is_valid(i)) continue;
        const core::Vec2 p = sensor.to_parent(scan->point(i));
        if ((p - robot.position).squaredNorm() <= reach * reach) points_.push_back(p);
    }
}

double SafetyCheck::clearance_of(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& u,
                                 const std::vector<planning::MovingZone>& people,
                                 const costmap::Costmap2D& obstacles) const {
    const double keep = limits_.robot_radius + params_.obstacle_margin;
    double x = robot.x(), y = robot.y(), yaw = robot.yaw;
    core::Twist2 v = velocity;
    double least = std::numeric_limits<double>::infinity();
    const auto measure = [&](double t) {
        const core::Vec2 q(x, y);
        for (const core::Vec2& p : points_) least = std::min(least, (p - q).norm() - keep);
        for (const planning::MovingZone& z : people)
            least = std::min(least, (z.centre_at(t) - q).norm() - limits_.person_distance);
        costmap::Cell c;
        if (obstacles.cell_count() > 0 && obstacles.world_to_map(q, c)) {
            const std::uint8_t cost = obstacles.cost(c.x, c.y);
            if (cost == costmap::cost::lethal) least = std::min(least, kLethalCell);
            else if (cost == costmap::cost::inscribed) least = std::min(least, kInscribedCell);
        }
    };
    measure(0.0);
    const int command_steps = std::max(1, static_cast<int>(std::lround(limits_.control_period / kStep)));
    const double ax = limits_.acc_x * kStep, ay = limits_.acc_y * kStep, aw = limits_.acc_theta * kStep;
    double t = 0.0;
    const auto advance = [&](const core::Twist2& target) {
        v.vx = toward(v.vx, target.vx, ax);
        v.vy = toward(v.vy, target.vy, ay);
        v.wz = toward(v.wz, target.wz, aw);
        const double c = std::cos(yaw), s = std::sin(yaw);
        x += (c * v.vx - s * v.vy) * kStep;
        y += (s * v.vx + c * v.vy) * kStep;
        yaw += v.wz * kStep;
        t += kStep;
        measure(t);
    };
    for (int k = 0; k < command_steps; ++k) advance(u);
    const core::Twist2 rest;
    // Braking to rest takes at most max(|v| / acc) per axis; the bound guards against odd inputs.
    for (int k = 0; k < 1000 && (v.vx != 0.0 || v.vy != 0.0 || v.wz != 0.0); ++k) advance(rest);
    const int standing = static_cast<int>(std::lround(params_.look_ahead / kStep));
    for (int k = 0; k < standing; ++k) advance(rest);
    return least;
}

SafetyVerdict SafetyCheck::filter(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& cmd,
                                  const std::vector<planning::MovingZone>& people,
                                  const costmap::Costmap2D& obstacles) {
    SafetyVerdict verdict;
    verdict.cmd = cmd;
    if (!params_.enabled) return verdict;
    const double mine = clearance_of(robot, velocity, cmd, people, obstacles);
    verdict.clearance = mine;
    if (mine >= 0.0) return verdict;
    const core::Twist2 brake;
    const double braking = clearance_of(robot, velocity, brake, people, obstacles);
    if (mine >= braking - kTie) return verdict;  // no closer than braking at once: the command is not to blame
    // Replace it: braking, or one period of acceleration away in one of eight directions, whichever keeps the
    // most clearance (braking wins ties).
    verdict.cut = true;
    verdict.cmd = brake;
    verdict.clearance = braking;
    const double step_x = limits_.acc_x * limits_.control_period, step_y = limits_.acc_y * limits_.control_period;
    for (int k = 0; k < 8; ++k) {
        const double a = k * core::kPi / 4.0;
        core::Twist2 away = velocity;
        away.vx += step_x * std::cos(a);
        away.vy += step_y * std::sin(a);
        away.wz = 0.0;
        const double c = clearance_of(robot, velocity, away, people, obstacles);
        if (c > verdict.clearance + kTie) {
            verdict.clearance = c;
            verdict.cmd = away;
        }
    }
    return verdict;
}

}  // namespace emonav::nav
