// Inline definitions of emonav/nav/safety_check.hpp, which includes this file at its end: not for direct use.
// The last-line safety check.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/safety_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"

namespace emonav::nav {
namespace detail {

inline constexpr double kStep = 0.05;  // [s] simulation step of the check
// [m] a command is blamed only when it keeps this much less clearance than braking would (motion along a
// wall at the footprint's edge varies the clearance by a millimetre or two; a larger tie lets a slow creep
// into a wall pass).
inline constexpr double kTie = 0.003;
// [m] a person coming within person_distance plus this of a braking robot is a threat: no motion towards them.
inline constexpr double kThreatMargin = 0.3;
// [m/s] the speed of a slow step away (the other steps go at the robot's top speed).
inline constexpr double kSlowStep = 0.2;
// [rad] a step away keeps this far inside the scan's field of view (what lies beyond its edge is unseen).
inline constexpr double kViewMargin = 20.0 * core::kPi / 180.0;

EMONAV_INLINE double toward(double value, double target, double step) {
    if (std::abs(target - value) <= step) return target;
    return value + (target > value ? step : -step);
}

}  // namespace detail

EMONAV_INLINE SafetyCheck::SafetyCheck(const SafetyParams& params, const SafetyLimits& limits)
    : params_(params), limits_(limits) {
    params_.validate();
    constexpr std::string_view self = "SafetyLimits";
    for (const auto& [v, f] :
         {std::pair{limits.acc_x, "acc_x"}, std::pair{limits.acc_y, "acc_y"}, std::pair{limits.acc_theta, "acc_theta"},
          std::pair{limits.max_speed, "max_speed"}, std::pair{limits.control_period, "control_period"}})
        require(std::isfinite(v) && v > 0.0, self, f, v, "must be finite and > 0");
    require(std::isfinite(limits.robot_radius) && limits.robot_radius >= 0.0, self, "robot_radius", limits.robot_radius,
            "must be finite and >= 0");
    require(std::isfinite(limits.person_distance) && limits.person_distance >= 0.0, self, "person_distance",
            limits.person_distance, "must be finite and >= 0");
    scan_points_.reserve(1024);
    unmapped_points_.reserve(1024);
    cell_points_.reserve(1024);
}

EMONAV_INLINE double SafetyCheck::reach() const {
    // The robot's own travel: one period at top speed, then braking; plus its radius and the margin.
    const double acc = std::min(limits_.acc_x, limits_.acc_y);
    const double travel = limits_.max_speed * (limits_.control_period + limits_.max_speed / acc);
    return travel + limits_.robot_radius + params_.obstacle_margin + params_.unmapped_margin + 0.1;
}

EMONAV_INLINE void SafetyCheck::set_obstacles(const core::LaserScan* scan, const core::Pose2& sensor,
                                              const core::Pose2& robot, const costmap::Costmap2D& obstacles,
                                              const std::vector<std::uint8_t>* person_beams) {
    const double r = reach();
    if (scan) {
        scan_points_.clear();
        unmapped_points_.clear();
        for (std::size_t i = 0; i < scan->size(); ++i) {
            if (!scan->is_valid(i)) continue;
            if (person_beams && i < person_beams->size() && (*person_beams)[i]) continue;  // a tracked person's
            const core::Vec2 p = sensor.to_parent(scan->point(i));
            if ((p - robot.position).squaredNorm() > r * r) continue;
            (mapped(p) ? scan_points_ : unmapped_points_).push_back(p);
        }
    }
    if (scan && scan->size() > 1) {
        const double relative_yaw = core::normalize_angle(sensor.yaw - robot.yaw);
        const double a = scan->angle_min, b = scan->angle_max();
        full_view_ = std::abs(b - a) >= 2.0 * core::kPi - 2.0 * detail::kViewMargin;
        view_min_ = relative_yaw + std::min(a, b) + detail::kViewMargin;
        view_max_ = relative_yaw + std::max(a, b) - detail::kViewMargin;
    }
    cell_points_.clear();
    if (obstacles.cell_count() == 0) return;
    cell_slack_ = 0.5 * std::sqrt(2.0) * obstacles.resolution();
    const core::Vec2 span(r, r);
    const costmap::CellWindow w = obstacles.window_of(robot.position - span, robot.position + span);
    for (int my = w.min_y; my < w.max_y; ++my)
        for (int mx = w.min_x; mx < w.max_x; ++mx)
            if (obstacles.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my)) == costmap::cost::lethal) {
                const core::Vec2 c = obstacles.map_to_world(mx, my);
                if ((c - robot.position).squaredNorm() <= r * r) cell_points_.push_back(c);
            }
}

EMONAV_INLINE bool SafetyCheck::mapped(const core::Vec2& p) const {
    if (!static_map_ || static_map_->cell_count() == 0) return false;
    const double res = static_map_->resolution();
    const costmap::CellWindow w =
        static_map_->window_of(p - core::Vec2(res, res), p + core::Vec2(res + 1e-9, res + 1e-9));
    for (int my = w.min_y; my < w.max_y; ++my)
        for (int mx = w.min_x; mx < w.max_x; ++mx)
            if (static_map_->cost(static_cast<unsigned>(mx), static_cast<unsigned>(my)) == costmap::cost::lethal)
                return true;
    return false;
}

template <typename Visit>
void SafetyCheck::simulate(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& u, bool hold,
                           Visit&& visit) const {
    double x = robot.x(), y = robot.y(), yaw = robot.yaw;
    core::Twist2 v = velocity;
    double t = 0.0;
    visit(t, core::Vec2(x, y));
    const double ax = limits_.acc_x * detail::kStep, ay = limits_.acc_y * detail::kStep,
                 aw = limits_.acc_theta * detail::kStep;
    const auto advance = [&](const core::Twist2& target) {
        v.vx = detail::toward(v.vx, target.vx, ax);
        v.vy = detail::toward(v.vy, target.vy, ay);
        v.wz = detail::toward(v.wz, target.wz, aw);
        const double c = std::cos(yaw), s = std::sin(yaw);
        x += (c * v.vx - s * v.vy) * detail::kStep;
        y += (s * v.vx + c * v.vy) * detail::kStep;
        yaw += v.wz * detail::kStep;
        t += detail::kStep;
        visit(t, core::Vec2(x, y));
    };
    const int command_steps = std::max(1, static_cast<int>(std::lround(limits_.control_period / detail::kStep)));
    for (int k = 0; k < command_steps; ++k) advance(u);
    if (hold) {
        // Kept up: as long as braking from top speed would take, then look_ahead.
        const double more = limits_.max_speed / std::min(limits_.acc_x, limits_.acc_y) + params_.look_ahead;
        const int steps = static_cast<int>(std::lround(more / detail::kStep));
        for (int k = 0; k < steps; ++k) advance(u);
        return;
    }
    const core::Twist2 rest;
    // Braking to rest takes at most max(|v| / acc) per axis; the bound guards against odd inputs.
    for (int k = 0; k < 1000 && (v.vx != 0.0 || v.vy != 0.0 || v.wz != 0.0); ++k) advance(rest);
    const int standing = static_cast<int>(std::lround(params_.look_ahead / detail::kStep));
    for (int k = 0; k < standing; ++k) advance(rest);
}

EMONAV_INLINE SafetyCheck::Clearance SafetyCheck::clearance_of(const core::Pose2& robot, const core::Twist2& velocity,
                                                               const core::Twist2& u,
                                                               const std::vector<planning::MovingZone>& people,
                                                               bool hold) const {
    const double keep = limits_.robot_radius + params_.obstacle_margin;
    const double keep_unmapped = keep + params_.unmapped_margin;
    Clearance c;
    simulate(robot, velocity, u, hold, [&](double t, const core::Vec2& q) {
        for (const core::Vec2& p : scan_points_) c.obstacles = std::min(c.obstacles, (p - q).norm() - keep);
        for (const core::Vec2& p : unmapped_points_)
            c.obstacles = std::min(c.obstacles, (p - q).norm() - keep_unmapped);
        for (const core::Vec2& p : cell_points_)
            c.obstacles = std::min(c.obstacles, (p - q).norm() - cell_slack_ - keep);
        for (const planning::MovingZone& z : people)
            c.people = std::min(c.people, (z.centre_at(t) - q).norm() - limits_.person_distance);
    });
    return c;
}

EMONAV_INLINE core::Twist2 SafetyCheck::not_towards_threats(const core::Pose2& robot, const core::Twist2& velocity,
                                                            const core::Twist2& cmd,
                                                            const std::vector<planning::MovingZone>& people) const {
    // A threat: a person who comes within person_distance + kThreatMargin of the robot even if it brakes
    // at once. The command may not move towards one (the robot may be walked into, never drive into anyone).
    core::Twist2 out = cmd;
    const core::Twist2 brake;
    for (const planning::MovingZone& z : people) {
        if (person_clearance(robot, velocity, brake, z) >= detail::kThreatMargin) continue;
        const core::Vec2 to = z.position - robot.position;
        if (to.norm() < 1e-9) continue;
        const core::Vec2 u = robot.rotation().inverse() * (to / to.norm());  // body frame
        const double towards = out.vx * u.x() + out.vy * u.y();
        if (towards > 0.0) {
            out.vx -= towards * u.x();
            out.vy -= towards * u.y();
        }
    }
    return out;
}

EMONAV_INLINE SafetyVerdict SafetyCheck::filter(const core::Pose2& robot, const core::Twist2& velocity,
                                                const core::Twist2& cmd,
                                                const std::vector<planning::MovingZone>& people) {
    SafetyVerdict verdict;
    verdict.cmd = cmd;
    if (!params_.enabled) return verdict;
    const core::Twist2 away = not_towards_threats(robot, velocity, cmd, people);
    if (std::abs(away.vx - cmd.vx) + std::abs(away.vy - cmd.vy) > 1e-9) {
        verdict.cmd = away;
        verdict.cut = true;
    }
    const double mine = clearance_of(robot, velocity, verdict.cmd, people, false).least();
    verdict.clearance = mine;
    if (mine >= 0.0) return verdict;
    const core::Twist2 brake;
    const double braking = clearance_of(robot, velocity, brake, people, false).least();
    const bool to_blame = mine < braking - detail::kTie;
    // Not to blame, and clear even when braking: the command stands. A contact that braking cannot avoid
    // either (someone walks into the robot): the best step away, if it keeps more clearance.
    if (!to_blame && braking >= 0.0) return verdict;
    const SafetyVerdict best = safest(robot, velocity, people);
    const bool steps_away = best.cmd.vx != 0.0 || best.cmd.vy != 0.0;  // a step keeps more than braking
    if (!to_blame && !steps_away) return verdict;
    verdict = best;
    verdict.cut = true;
    return verdict;
}

EMONAV_INLINE double SafetyCheck::person_clearance(const core::Pose2& robot, const core::Twist2& velocity,
                                                   const core::Twist2& u, const planning::MovingZone& person) const {
    double least = std::numeric_limits<double>::infinity();
    simulate(robot, velocity, u, false, [&](double t, const core::Vec2& q) {
        least = std::min(least, (person.centre_at(t) - q).norm() - limits_.person_distance);
    });
    return least;
}

EMONAV_INLINE bool SafetyCheck::visible(const core::Vec2& body_direction) const {
    if (full_view_) return true;
    const double mid = 0.5 * (view_min_ + view_max_);
    const double off = core::normalize_angle(std::atan2(body_direction.y(), body_direction.x()) - mid);
    return std::abs(off) <= 0.5 * (view_max_ - view_min_) + 1e-9;
}

EMONAV_INLINE core::Vec2 SafetyCheck::nearest_visible(const core::Vec2& body_direction) const {
    const double angle = std::atan2(body_direction.y(), body_direction.x());
    if (visible(body_direction)) return core::Vec2(std::cos(angle), std::sin(angle));
    const double mid = 0.5 * (view_min_ + view_max_);
    const double off = core::normalize_angle(angle - mid);
    const double edge = mid + (off >= 0.0 ? 1.0 : -1.0) * 0.5 * (view_max_ - view_min_);
    return core::Vec2(std::cos(edge), std::sin(edge));
}

EMONAV_INLINE SafetyVerdict SafetyCheck::safest(const core::Pose2& robot, const core::Twist2& velocity,
                                                const std::vector<planning::MovingZone>& people) const {
    SafetyVerdict verdict;
    const core::Twist2 brake;
    verdict.cmd = brake;
    // All candidates over the same (held) horizon: braking then standing, or stepping away.
    const Clearance braking = clearance_of(robot, velocity, brake, people, true);
    verdict.clearance = braking.least();
    // A step away may not bring the robot nearer an obstacle than the footprint allows, or, when braking
    // already does, nearer than braking: it dodges people, never into a wall.
    const double obstacle_floor = std::min(0.0, braking.obstacles) - detail::kTie;
    for (int k = 0; k < 16; ++k) {
        // Towards direction k % 8 (body frame) at full or at a slow step's speed, kept up over the horizon
        // (a slow step edges out of a tight spot that a full one would cross).
        const double a = (k % 8) * core::kPi / 4.0;
        const double speed = k < 8 ? limits_.max_speed : std::min(detail::kSlowStep, limits_.max_speed);
        const core::Vec2 direction(std::cos(a), std::sin(a));
        if (!visible(direction)) continue;
        core::Twist2 away;
        away.vx = speed * direction.x();
        away.vy = speed * direction.y();
        away = not_towards_threats(robot, velocity, away, people);
        const Clearance c = clearance_of(robot, velocity, away, people, true);
        if (c.obstacles < obstacle_floor) continue;
        if (c.least() > verdict.clearance + detail::kTie) {
            verdict.clearance = c.least();
            verdict.cmd = away;
        }
    }
    return verdict;
}

}  // namespace emonav::nav
