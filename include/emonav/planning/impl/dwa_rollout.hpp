// Inline definitions of emonav/planning/dwa_planner.hpp, which includes this file at its end: not for direct use.
// DwaPlanner's forward simulation of one sample: the poses over the horizon, their grid checks (normal
// and escape mode), the people checks in time, and the pose checks under the footprint.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include "emonav/core/inline.hpp"

#include "emonav/costmap/cost_values.hpp"
#include "emonav/planning/detail/dwa_common.hpp"
#include "emonav/planning/dwa_planner.hpp"

namespace emonav::planning {

EMONAV_INLINE bool DwaPlanner::footprint_collides(const costmap::Costmap2D& local, const core::Pose2& pose,
                                                  float d2) const {
    if (d2 <= inscribed_d2_) return true;
    const core::Footprint& fp = params_.footprint;
    if (fp.shape() == core::Footprint::Shape::circle || d2 > circumscribed_d2_) return false;
    // Between the inscribed and circumscribed circles: test the obstacle cells under the polygon.
    const double r = fp.circumscribed_radius();
    const costmap::CellWindow box = local.window_of(pose.position - core::Vec2(r, r), pose.position + core::Vec2(r, r));
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (int my = box.min_y; my < box.max_y; ++my) {
        for (int mx = box.min_x; mx < box.max_x; ++mx) {
            const std::uint8_t v = local.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my));
            if (v != costmap::cost::lethal && !(params_.unknown_is_obstacle && v == costmap::cost::unknown)) continue;
            const core::Vec2 d = local.map_to_world(mx, my) - pose.position;
            if (fp.contains(core::Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y()))) return true;
        }
    }
    return false;
}

EMONAV_INLINE bool DwaPlanner::pose_bad(const costmap::Costmap2D& local, const core::Pose2& pose, bool& off_map,
                                        bool& collision, float& clearance_d2, std::uint8_t& centre_cost) const {
    costmap::Cell cell;
    off_map = !local.world_to_map(pose.position, cell);
    collision = false;
    if (off_map) return true;
    centre_cost = local.cost(cell.x, cell.y);
    clearance_d2 = clearance_.at(static_cast<int>(cell.x), static_cast<int>(cell.y));
    collision = footprint_collides(local, pose, clearance_d2);
    return collision || centre_cost >= costmap::cost::inscribed;
}

EMONAV_INLINE DwaPlanner::PoseCheck DwaPlanner::check_pose(const costmap::Costmap2D& local, double x, double y,
                                                           double yaw) const {
    PoseCheck c;
    // world_to_map, inlined: the same floor((w - origin) / resolution) cell.
    const double fx = std::floor((x - local.origin().x()) / local.resolution());
    const double fy = std::floor((y - local.origin().y()) / local.resolution());
    if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(local.size_x()) &&
          fy < static_cast<double>(local.size_y()))) {
        c.off_map = true;
        return c;
    }
    c.mx = static_cast<int>(fx);
    c.my = static_cast<int>(fy);
    c.cost = local.data()[static_cast<std::size_t>(c.my) * local.size_x() + static_cast<std::size_t>(c.mx)];
    c.d2 = clearance_.at(c.mx, c.my);
    c.collision =
        c.d2 <= inscribed_d2_ || (c.d2 <= circumscribed_d2_ && footprint_collides(local, core::Pose2(x, y, yaw), c.d2));
    return c;
}

EMONAV_INLINE DwaPlanner::Rollout DwaPlanner::rollout(const core::Pose2& start, const core::Twist2& twist,
                                                      const costmap::Costmap2D& local) {
    // One step of the constant twist in the body frame (core::integrate, exact arc), composed steps_
    // times; the heading turns by a precomputed rotation instead of a sin/cos per step.
    const core::Pose2 delta = core::integrate(core::Pose2(), twist, dt_);
    const double cd = std::cos(delta.yaw), sd = std::sin(delta.yaw);
    double x = start.x(), y = start.y(), yaw = start.yaw;
    double c = std::cos(yaw), s = std::sin(yaw);
    for (int k = 0; k <= steps_; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        traj_x_[i] = x;
        traj_y_[i] = y;
        traj_yaw_[i] = yaw;
        x += c * delta.x() - s * delta.y();
        y += s * delta.x() + c * delta.y();
        const double c2 = c * cd - s * sd;
        s = s * cd + c * sd;
        c = c2;
        yaw += delta.yaw;
    }
    Rollout r;
    if (escape_mode_) check_grid_escaping(local, r);
    else check_grid(local, r);
    if (r.rejection == DwaRejection::none && !zones_.empty()) check_people(r);
    return r;
}

EMONAV_INLINE void DwaPlanner::check_grid(const costmap::Costmap2D& local, Rollout& r) const {
    // Admissibility and the highest cost do not depend on the order: check from the end, where an
    // obstacle ahead is met first, so that rejected samples cost a few poses only.
    for (int k = steps_; k >= 0; --k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const PoseCheck p = check_pose(local, traj_x_[i], traj_y_[i], traj_yaw_[i]);
        if (p.off_map || p.collision || p.cost >= costmap::cost::inscribed) {
            r.rejection =
                p.off_map ? DwaRejection::off_map : (p.collision ? DwaRejection::collision : DwaRejection::inscribed);
            return;
        }
        r.max_cost = std::max(r.max_cost, static_cast<double>(p.cost));
    }
}

EMONAV_INLINE void DwaPlanner::check_grid_escaping(const costmap::Costmap2D& local, Rollout& r) const {
    // Escape mode, in time order: leave the zone and stay out, never heading deeper in.
    bool exited = false;
    float previous_d2 = 0.0f;
    std::int32_t start_depth = 0, previous_depth = 0, least_depth = 0;
    for (int k = 0; k <= steps_; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const PoseCheck p = check_pose(local, traj_x_[i], traj_y_[i], traj_yaw_[i]);
        if (p.off_map) {
            r.rejection = DwaRejection::off_map;
            return;
        }
        const bool bad = p.collision || p.cost >= costmap::cost::inscribed;
        if (exited) {
            if (bad) {
                r.rejection = DwaRejection::escape_failed;
                return;
            }
            r.max_cost = std::max(r.max_cost, static_cast<double>(p.cost));
        } else if (!bad) {
            exited = true;
            r.escape_time = k * dt_;
            r.max_cost = static_cast<double>(p.cost);
        } else {
            if (p.collision && k > 0 && p.d2 < previous_d2) {
                r.rejection = DwaRejection::collision;  // moving deeper into an obstacle while escaping
                return;
            }
            const std::int32_t depth = escape_field_.at(p.mx, p.my);
            // Heading deeper in fails; one cell of slack absorbs the chamfer metric's anisotropy along
            // a straight line through the grid.
            if (k == 0) start_depth = least_depth = depth;
            if (depth == detail::ChamferField::kUnreachable ||
                depth > least_depth + detail::ChamferField::kUnitsPerCell) {
                r.rejection = DwaRejection::escape_failed;
                return;
            }
            least_depth = std::min(least_depth, depth);
            previous_depth = depth;
        }
        previous_d2 = p.d2;
    }
    if (!exited) {
        // Still inside at the horizon: admissible when it got closer to the way out; the time to leave is
        // the horizon plus the remaining distance at the top speed (a lower bound).
        if (previous_depth >= start_depth) {
            r.rejection = DwaRejection::escape_failed;
            return;
        }
        r.escape_time =
            params_.sim_time + dwa::field_metres(previous_depth, local.resolution()) / params_.max_vel_trans;
    }
}

EMONAV_INLINE void DwaPlanner::check_people(Rollout& r) const {
    // In time order, every zone at the time of each pose.
    const double inv2s2 = 1.0 / (2.0 * params_.people_cost_distance * params_.people_cost_distance);
    double least_gap = std::numeric_limits<double>::infinity();
    const core::Vec2 start(traj_x_[0], traj_y_[0]);
    for (int k = 0; k <= steps_; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const double t = k * dt_;
        const core::Vec2 p(traj_x_[i], traj_y_[i]);
        for (std::size_t z = 0; z < zones_.size(); ++z) {
            const MovingZone& zone = *zones_[z].zone;
            const double d = zone.spine_distance(p, t);
            const double gap = d - zone.radius_at(t);
            if (zones_[z].inside || (soft_walkers_ && zone.velocity.squaredNorm() > 0.0)) {
                // Inside from the start (or yielding to a walker): never within the contact radius of the
                // person's centre, and the depth inside the zone is scored. Inside from the start, also never
                // deeper than standing at the start would be at the same time: the person may come closer,
                // the robot may not move towards them (a robot too fast to keep to that brakes instead).
                if ((p - zone.centre_at(t)).norm() < zone.contact_radius) {
                    r.rejection = DwaRejection::person;
                    r.zone = z;
                    return;
                }
                if (zones_[z].inside && gap < 0.0 && d < zone.spine_distance(start, t) - params_.zone_tolerance) {
                    r.rejection = DwaRejection::person;
                    r.zone = z;
                    return;
                }
                if (gap < 0.0) r.people_intrusion -= gap * dt_;
            } else {
                if (gap < -params_.zone_tolerance) {
                    r.rejection = DwaRejection::person;
                    r.zone = z;
                    return;
                }
                least_gap = std::min(least_gap, gap);
            }
        }
    }
    if (std::isfinite(least_gap)) {
        const double g = std::max(0.0, least_gap);
        r.people = std::exp(-g * g * inv2s2);
    }
}

EMONAV_INLINE void DwaPlanner::fill_trajectory(const core::Pose2& start, const core::Twist2& twist,
                                               DwaTrajectory& out) const {
    out.twist = twist;
    out.dt = dt_;
    out.poses.clear();
    const core::Pose2 delta = core::integrate(core::Pose2(), twist, dt_);
    core::Pose2 pose = start;
    for (int k = 0; k <= steps_; ++k) {
        out.poses.push_back(pose);
        pose = pose.compose(delta);
    }
}

}  // namespace emonav::planning
