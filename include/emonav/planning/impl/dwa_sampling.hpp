// Inline definitions of emonav/planning/dwa_planner.hpp, which includes this file at its end: not for direct use.
// DwaPlanner's sampling stages: the dynamic window and its samples, the zones that can matter, the
// end-point critics, and the choice of a sample by forward simulation in order of partial score.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include "emonav/core/inline.hpp"

#include "emonav/planning/detail/dwa_common.hpp"
#include "emonav/planning/dwa_planner.hpp"

namespace emonav::planning {
namespace detail {

inline constexpr double kEps = 1e-9;

// The distance from zero to the closest value of [lo, hi].
EMONAV_INLINE double closest_to_zero(double lo, double hi) {
    if (lo <= 0.0 && hi >= 0.0) return 0.0;
    return std::min(std::abs(lo), std::abs(hi));
}

// The window [lo, hi] of one axis: current +- acc * period, clipped to [vmin, vmax]. When the current
// velocity lies outside the limits the velocity limits win: the window collapses onto the nearest limit.
EMONAV_INLINE void axis_window(double current, double acc, double period, double vmin, double vmax, double& lo,
                               double& hi) {
    lo = std::max(vmin, current - acc * period);
    hi = std::min(vmax, current + acc * period);
    if (lo > hi) lo = hi = std::clamp(current, vmin, vmax);
}

}  // namespace detail

EMONAV_INLINE double DwaPlanner::sample_window(const DwaState& state, double goal_dist, DwaResult& out) {
    const double T = params_.control_period;
    const core::Twist2& v = state.velocity;
    double lo_x, hi_x, lo_y, hi_y, lo_w, hi_w;
    detail::axis_window(v.vx, params_.acc_lim_x, T, params_.min_vel_x, params_.max_vel_x, lo_x, hi_x);
    detail::axis_window(v.vy, params_.acc_lim_y, T, params_.min_vel_y, params_.max_vel_y, lo_y, hi_y);
    detail::axis_window(v.wz, params_.acc_lim_theta, T, -params_.max_vel_theta, params_.max_vel_theta, lo_w, hi_w);
    const double slowest = std::hypot(detail::closest_to_zero(lo_x, hi_x), detail::closest_to_zero(lo_y, hi_y));
    const bool along_axis = state.speed_limit_axis.squaredNorm() > 0.0;
    double cap = along_axis ? params_.max_vel_trans : std::min(params_.max_vel_trans, state.speed_limit);
    if (params_.slow_down_near_goal)
        cap = std::min(cap, std::sqrt(2.0 * std::min(params_.acc_lim_x, params_.acc_lim_y) * goal_dist));
    // Never cap below the slowest planar speed the window can reach (the window would be empty).
    cap = std::max(cap, slowest) + detail::kEps;
    // The cap along an axis, in the body frame: |v . axis| <= axis_cap.
    const core::Vec2 axis = along_axis
                                ? core::Vec2(state.pose.rotation().inverse() * state.speed_limit_axis.normalized())
                                : core::Vec2::Zero();
    double axis_cap = 0.0;
    if (along_axis) {
        // The least |v . axis| over the window's box: 0 when the box straddles the line v . axis = 0, else
        // at a corner. The cap never goes below it.
        const double corners[4] = {lo_x * axis.x() + lo_y * axis.y(), lo_x * axis.x() + hi_y * axis.y(),
                                   hi_x * axis.x() + lo_y * axis.y(), hi_x * axis.x() + hi_y * axis.y()};
        const double lo = *std::min_element(corners, corners + 4), hi = *std::max_element(corners, corners + 4);
        const double least = (lo <= 0.0 && hi >= 0.0) ? 0.0 : std::min(std::abs(lo), std::abs(hi));
        axis_cap = std::max(state.speed_limit, least) + detail::kEps;
    }

    const std::size_t nx = dwa_velocity_samples(lo_x, hi_x, params_.vx_samples, vx_values_.data());
    const std::size_t ny = dwa_velocity_samples(lo_y, hi_y, params_.vy_samples, vy_values_.data());
    const std::size_t nw = dwa_velocity_samples(lo_w, hi_w, params_.vth_samples, wz_values_.data());
    samples_.clear();
    double fastest = 0.0;
    for (std::size_t ix = 0; ix < nx; ++ix) {
        for (std::size_t iy = 0; iy < ny; ++iy) {
            const double speed = std::hypot(vx_values_[ix], vy_values_[iy]);
            if (speed > cap) continue;
            if (along_axis && std::abs(vx_values_[ix] * axis.x() + vy_values_[iy] * axis.y()) > axis_cap) continue;
            for (std::size_t iw = 0; iw < nw; ++iw) {
                if (speed + detail::kEps < params_.min_vel_trans &&
                    std::abs(wz_values_[iw]) + detail::kEps < params_.min_vel_theta)
                    continue;
                Sample s;
                s.twist = {vx_values_[ix], vy_values_[iy], wz_values_[iw]};
                samples_.push_back(s);
                fastest = std::max(fastest, speed);
            }
        }
    }
    out.samples = samples_.size();
    return fastest;
}

EMONAV_INLINE void DwaPlanner::select_zones(const DwaState& state, const std::vector<MovingZone>& zones,
                                            double fastest) {
    // A zone matters when the robot (within fastest * sim_time) and the zone's spine over the horizon can
    // come within the zone's largest radius of each other.
    zones_.clear();
    const double horizon = params_.sim_time;
    const double robot_reach = fastest * horizon;
    for (const MovingZone& z : zones) {
        const double person_reach = z.velocity.norm() * (horizon + z.front_time);
        const double d = (z.position - state.pose.position).norm();
        if (d > robot_reach + person_reach + z.radius_at(horizon) + params_.zone_tolerance) continue;
        ActiveZone a;
        a.zone = &z;
        a.inside = z.gap(state.pose.position, 0.0) < -params_.zone_tolerance;
        zones_.push_back(a);
    }
}

EMONAV_INLINE void DwaPlanner::score_end_points(const DwaState& state, double goal_dist,
                                                const costmap::Costmap2D& local, DwaResult& out) {
    const double res = local.resolution();
    const DwaCriticWeights& w = params_.weights;
    const double align_scale = goal_dist <= params_.forward_point_distance ? 0.0 : 1.0;
    const double ox = local.origin().x(), oy = local.origin().y();
    const auto field_at = [&](const detail::ChamferField& f, const core::Vec2& p) {
        // The floor((w - origin) / resolution) cell; far-off points are simply outside the window.
        const double fx = std::floor((p.x() - ox) / res), fy = std::floor((p.y() - oy) / res);
        if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) return detail::ChamferField::kUnreachable;
        return f.at(static_cast<int>(fx), static_cast<int>(fy));
    };
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        Sample& s = samples_[i];
        s.scored = false;
        const core::Pose2 end = core::integrate(state.pose, s.twist, params_.sim_time);
        const std::int32_t pd = field_at(path_field_, end.position);
        const std::int32_t gd = field_at(goal_field_, end.position);
        if (pd == detail::ChamferField::kUnreachable || gd == detail::ChamferField::kUnreachable) {
            ++out.rejected;  // the end lies in a blocked or cut-off cell, or off the window
            continue;
        }
        const core::Vec2 forward =
            end.position + params_.forward_point_distance * core::Vec2(std::cos(end.yaw), std::sin(end.yaw));
        const std::int32_t pf = field_at(path_field_, forward);
        const std::int32_t gf = field_at(front_field_, forward);
        DwaCriticScores& c = s.scores;
        c.path_distance = dwa::field_metres(pd, res);
        c.goal_distance = dwa::field_metres(gd, res);
        c.path_alignment = pf == detail::ChamferField::kUnreachable ? c.path_distance + params_.forward_point_distance
                                                                    : dwa::field_metres(pf, res);
        c.goal_heading = gf == detail::ChamferField::kUnreachable ? c.goal_distance + params_.forward_point_distance
                                                                  : dwa::field_metres(gf, res);
        c.progress = (end.position - out.carrot).norm();
        const double values[3] = {s.twist.vx, s.twist.vy, s.twist.wz};
        c.oscillation = 0.0;
        for (int a = 0; a < 3; ++a)
            if (lock_[a] != 0 && dwa::sign_of(values[a]) == -lock_[a]) c.oscillation += 1.0;
        c.twirling = std::abs(s.twist.wz);
        c.obstacle = c.escape = c.people = c.people_intrusion = 0.0;
        c.total = w.path_distance * c.path_distance + align_scale * w.path_alignment * c.path_alignment +
                  w.goal_distance * c.goal_distance + w.goal_heading * c.goal_heading + w.progress * c.progress +
                  w.oscillation * c.oscillation + w.twirling * c.twirling;
        s.partial = static_cast<float>(c.total);
        s.partial_total = c.total;
        s.scored = true;
    }
}

EMONAV_INLINE void DwaPlanner::fill_heap() {
    heap_.clear();
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        Sample& s = samples_[i];
        if (!s.scored) continue;
        s.scores.total = s.partial_total;
        heap_.push_back({s.partial, static_cast<std::uint32_t>(i)});
    }
}

EMONAV_INLINE std::int64_t DwaPlanner::choose_sample(const DwaState& state, const costmap::Costmap2D& local,
                                                     DwaResult& out) {
    soft_walkers_ = false;
    fill_heap();
    std::int64_t best = select_by_rollout(state, local, out);
    const bool walkers = std::any_of(zones_.begin(), zones_.end(),
                                     [](const ActiveZone& z) { return z.zone->velocity.squaredNorm() > 0.0; });
    if (best < 0 && out.person_rejections > 0 && walkers) {
        // Caught by a walker: the least intrusive way out of their path.
        soft_walkers_ = true;
        fill_heap();
        best = select_by_rollout(state, local, out);
    }
    return best;
}

EMONAV_INLINE std::int64_t DwaPlanner::select_by_rollout(const DwaState& state, const costmap::Costmap2D& local,
                                                         DwaResult& out) {
    // Forward simulation in order of partial score. The obstacle, escape and people terms are >= 0, so a
    // sample whose partial score is not below the best total cannot win: the loop stops there (ROS's early
    // exit, made tight by visiting the best partials first).
    const DwaCriticWeights& w = params_.weights;
    const auto worse = [](const HeapEntry& a, const HeapEntry& b) {
        if (a.partial != b.partial) return a.partial > b.partial;
        return a.index > b.index;  // deterministic ties: lower sample index first
    };
    std::make_heap(heap_.begin(), heap_.end(), worse);
    double best_total = std::numeric_limits<double>::infinity();
    std::int64_t best = -1;
    while (!heap_.empty()) {
        const std::uint32_t i = heap_.front().index;
        std::pop_heap(heap_.begin(), heap_.end(), worse);
        heap_.pop_back();
        Sample& s = samples_[i];
        if (s.scores.total >= best_total) break;
        ++out.rolled_out;
        const Rollout r = rollout(state.pose, s.twist, local);
        if (r.rejection != DwaRejection::none) {
            ++out.rejected;
            if (r.rejection == DwaRejection::person) {
                ++out.person_rejections;
                ++zones_[r.zone].rejections;
            }
            if (!out.best_rejected.present) {
                out.best_rejected.present = true;
                out.best_rejected.twist = s.twist;
                out.best_rejected.scores = s.scores;
                out.best_rejected.rejection = r.rejection;
            }
            continue;
        }
        const double total = s.scores.total + w.obstacle * r.max_cost + w.escape * r.escape_time + w.people * r.people +
                             w.people_intrusion * r.people_intrusion;
        if (total < best_total) {
            best_total = total;
            best = i;
            s.scores.obstacle = r.max_cost;
            s.scores.escape = r.escape_time;
            s.scores.people = r.people;
            s.scores.people_intrusion = r.people_intrusion;
        }
    }
    std::size_t most = 0;
    for (const ActiveZone& z : zones_)
        if (z.rejections > most) {
            most = z.rejections;
            out.blocking_zone_id = z.zone->id;
        }
    if (best >= 0) samples_[static_cast<std::size_t>(best)].scores.total = best_total;
    return best;
}

}  // namespace emonav::planning
