#pragma once
/// \file
/// The pedestrians' motion: standing, straight waypoint following, and the Helbing-Molnar social force
/// model as PySocialForce parameterises it (desired force, elliptical pedestrian repulsion with a field of
/// view, exponential obstacle repulsion), plus the leg gait. Pure functions over plain state (no Box2D).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/sim/body_params.hpp"
#include "emonav/sim/scenario.hpp"

namespace emonav::sim {
struct PersonState;
}

namespace emonav::sim::detail {

/// The integrator state of one walker.
struct WalkerState {
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s] world frame
    double speed = 0.0;                        ///< [m/s] |velocity|
    double yaw = 0.0;                          ///< [rad] facing direction
    double phase = 0.0;                        ///< [rad] gait phase, advancing pi per step
    std::size_t waypoint = 0;                  ///< index of the waypoint walked to
    bool done = false;                         ///< the last waypoint was reached (not looping)
};

/// Half the step length: each leg swings +-amplitude along the heading, in antiphase [m]. A step is
/// speed / cadence long (0.7 m at 1.34 m/s and 1.9 steps/s; reference section 5).
inline double gait_amplitude(double speed, double cadence) { return 0.5 * speed / cadence; }

/// Elliptical Helbing-Molnar potential of agent b at offset r = x_a - x_b when b moves with velocity v_b:
/// b(r) = 0.5 sqrt((|r| + |r - s e_b|)^2 - s^2), s = |v_b| dt_step; V = V0 exp(-b / sigma).
inline double ped_potential(const core::Vec2& r, const core::Vec2& vb, double step, double v0, double sigma) {
    const double s = vb.norm() * step;
    const core::Vec2 e = s > 0.0 ? core::Vec2(vb / vb.norm()) : core::Vec2::Zero();
    const double n1 = r.norm();
    const double n2 = (r - s * e).norm();
    const double inner = std::max(0.0, (n1 + n2) * (n1 + n2) - s * s);
    const double b = 0.5 * std::sqrt(inner);
    return v0 * std::exp(-b / sigma);
}

/// -grad_r of ped_potential by central differences (step 1e-3 m, as PySocialForce).
inline core::Vec2 ped_force(const core::Vec2& r, const core::Vec2& vb, const SocialForceParams& p) {
    const double h = 1e-3;
    const core::Vec2 dx(h, 0.0), dy(0.0, h);
    const double gx = (ped_potential(r + dx, vb, p.ped_step, p.ped_v0, p.ped_sigma) -
                       ped_potential(r - dx, vb, p.ped_step, p.ped_v0, p.ped_sigma)) /
                      (2.0 * h);
    const double gy = (ped_potential(r + dy, vb, p.ped_step, p.ped_v0, p.ped_sigma) -
                       ped_potential(r - dy, vb, p.ped_step, p.ped_v0, p.ped_sigma)) /
                      (2.0 * h);
    return {-gx, -gy};
}

/// Field-of-view weight: 1 when the source of a repulsive force (the direction -force points to) lies
/// within fov_half_angle of the walker's direction of desire `e`, else fov_factor (socialforce's w(e, -f)).
inline double fov_weight(const core::Vec2& e, const core::Vec2& force, const SocialForceParams& p) {
    const double fn = force.norm();
    if (fn == 0.0 || e.squaredNorm() == 0.0) return 1.0;
    return -e.dot(force) >= fn * std::cos(core::deg_to_rad(p.fov_half_angle)) ? 1.0 : p.fov_factor;
}

/// Distance from p to a convex polygon's boundary (0 inside) and the nearest boundary point.
inline double outline_distance(const std::vector<core::Vec2>& poly, const core::Vec2& p, core::Vec2& nearest) {
    bool inside = true;
    double best = INFINITY;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const core::Vec2& a = poly[i];
        const core::Vec2 e = poly[(i + 1) % n] - a;
        const core::Vec2 d = p - a;
        if (e.x() * d.y() - e.y() * d.x() < 0.0) inside = false;
        const double u = std::clamp(d.dot(e) / e.squaredNorm(), 0.0, 1.0);
        const core::Vec2 q = a + u * e;
        const double dist = (p - q).norm();
        if (dist < best) {
            best = dist;
            nearest = q;
        }
    }
    return inside ? 0.0 : best;
}

/// What a walker reacts to.
template <typename People>
struct NeighboursT {
    const People& people;                                ///< every pedestrian (position, velocity)
    std::size_t self;                                    ///< index of the walker itself
    core::Vec2 robot_position;                           ///< [m]
    core::Vec2 robot_velocity;                           ///< [m/s] world frame
    double robot_radius;                                 ///< [m]
    const std::vector<std::vector<core::Vec2>>& solids;  ///< static outlines
};
using Neighbours = NeighboursT<std::vector<PersonState>>;

/// The social-force acceleration on a walker at `pos` with velocity `v`, desired direction `e` and
/// desired speed `v0` [m/s^2].
template <typename People>
core::Vec2 social_acceleration(const core::Vec2& pos, const core::Vec2& v, const core::Vec2& e, double v0,
                               const NeighboursT<People>& nb, const SocialForceParams& p) {
    core::Vec2 a = p.desired_factor * (v0 * e - v) / p.tau;
    for (std::size_t j = 0; j < nb.people.size(); ++j) {
        if (j == nb.self) continue;
        const core::Vec2 f = ped_force(pos - nb.people[j].position, nb.people[j].velocity, p);
        a += p.ped_factor * fov_weight(e, f, p) * f;
    }
    {
        const core::Vec2 f = ped_force(pos - nb.robot_position, nb.robot_velocity, p);
        a += p.ped_factor * p.robot_factor * fov_weight(e, f, p) * f;
    }
    for (const auto& poly : nb.solids) {
        core::Vec2 q = pos;
        const double d = outline_distance(poly, pos, q);
        if (d <= 0.0 || d > p.obstacle_threshold) continue;
        const core::Vec2 dir = (pos - q) / d;
        a += p.obstacle_factor * std::exp(-(d - p.agent_radius) / p.obstacle_sigma) * dir;
    }
    return a;
}

/// Advances one walker by dt [s] at time `time` [s]: chooses its velocity (the caller applies it to the
/// body, which the physics may then stop) and advances its gait phase.
template <typename People>
void advance_walker(const PersonSpec& spec, const SocialForceParams& p, WalkerState& w, const core::Vec2& pos,
                    const NeighboursT<People>& nb, double time, double dt) {
    core::Vec2 e = core::Vec2::Zero();
    if (!w.done && !spec.waypoints.empty()) {
        core::Vec2 to = spec.waypoints[w.waypoint] - pos;
        if (to.norm() < p.goal_radius) {
            ++w.waypoint;
            if (w.waypoint >= spec.waypoints.size()) {
                if (spec.loop) w.waypoint = 0;
                else w.done = true;
            }
            if (!w.done) to = spec.waypoints[w.waypoint] - pos;
        }
        if (!w.done && to.norm() > 0.0) e = to / to.norm();
    }
    const bool moving = spec.behaviour != Behaviour::standing && time >= spec.start_delay;
    if (!moving) {
        w.velocity.setZero();
    } else if (spec.behaviour == Behaviour::waypoints) {
        w.velocity = spec.speed * e;
    } else {
        w.velocity += social_acceleration(pos, w.velocity, e, w.done ? 0.0 : spec.speed, nb, p) * dt;
        const double vmax = p.max_speed_factor * spec.speed;
        const double s = w.velocity.norm();
        if (s > vmax) w.velocity *= vmax / s;
    }
    w.speed = w.velocity.norm();
    if (w.speed > 0.05) w.yaw = std::atan2(w.velocity.y(), w.velocity.x());
    const double v_ref = std::max(spec.speed, 0.1);
    w.phase = std::fmod(w.phase + core::kPi * spec.body.cadence * w.speed / v_ref * dt, 2.0 * core::kPi);
}

}  // namespace emonav::sim::detail
