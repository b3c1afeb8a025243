// Inline definitions of emonav/planning/dwa_planner.hpp, which includes this file at its end: not for direct use.
// DwaPlanner's critics' fields: the clearance around the robot, escape mode, and the path, goal, front
// and escape distance fields seeded from a walk along the global path.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include "emonav/core/inline.hpp"

#include "emonav/costmap/cost_values.hpp"
#include "emonav/planning/detail/dwa_common.hpp"
#include "emonav/planning/dwa_planner.hpp"

namespace emonav::planning {

EMONAV_INLINE bool DwaPlanner::prepare_fields(const DwaState& state, const costmap::Cell& robot_cell, double fastest,
                                              const Path& global_path, const costmap::Costmap2D& local,
                                              DwaResult& out) {
    // Clearance around everything the samples can reach, and escape mode when the robot starts in a
    // high-cost cell.
    const double res = local.resolution();
    const double reach = fastest * params_.sim_time;
    const int clearance_half =
        static_cast<int>(std::ceil((reach + params_.footprint.circumscribed_radius()) / res)) + 2;
    const int field_half = std::max(static_cast<int>(std::ceil(params_.field_radius / res)),
                                    static_cast<int>(std::ceil((reach + params_.forward_point_distance) / res)) + 2);
    clearance_.compute(local, dwa::square_window(local, robot_cell, clearance_half), params_.unknown_is_obstacle);
    const costmap::CellWindow base_window = dwa::square_window(local, robot_cell, field_half);
    {
        bool off = false, collision = false;
        float d2 = 0.0f;
        std::uint8_t cost = 0;
        escape_mode_ = pose_bad(local, state.pose, off, collision, d2, cost);
    }
    // In escape mode the critics' fields run through the zone (only obstacles block them), so that
    // samples ending inside it still get path and goal scores; the escape critic rules there.
    const std::uint8_t block_from = escape_mode_ ? costmap::cost::lethal : costmap::cost::inscribed;

    // The path field from the path's free cells; the window grows to take in the free path beyond a
    // blocked stretch, so that the goal field leads around the obstacle instead of into its near end.
    const std::size_t closest = closest_path_index(global_path, state.pose.position);
    out.closest_path_index = closest;
    costmap::CellWindow field_window = base_window;
    path_field_.reset(local, field_window, block_from);
    PathWalk walk = seed_path_field(global_path, closest, robot_cell, field_half, field_window, local);
    if (walk.blocked_exit && walk.have_beyond) {
        costmap::Cell far_cell;
        local.world_to_map(walk.beyond, far_cell);
        const costmap::CellWindow far = dwa::square_window(local, far_cell, field_half / 2);
        field_window = local.clip({std::min(base_window.min_x, far.min_x), std::min(base_window.min_y, far.min_y),
                                   std::max(base_window.max_x, far.max_x), std::max(base_window.max_y, far.max_y)});
        path_field_.reset(local, field_window, block_from);
        walk = seed_path_field(global_path, closest, robot_cell, field_half, field_window, local);
    }
    goal_field_.reset(local, field_window, block_from);
    out.window = field_window;
    out.carrot = carrot_point(global_path, closest, params_.carrot_distance);
    if (!walk.have_local_goal) {
        out.local_goal = state.pose.position;
        return false;
    }
    out.local_goal = walk.local_goal;

    // The goal field from the local goal; the heading critic's target is the local goal pushed
    // forward_point_distance further along the robot-to-goal direction (ROS goal_front), so that the forward
    // point reaches it exactly when the robot reaches the goal facing it; the goal itself when that point is
    // blocked or off the window.
    long mx, my;
    local.world_to_map_unbounded(walk.local_goal, mx, my);
    goal_field_.add_seed(static_cast<int>(mx), static_cast<int>(my));
    front_field_.reset(local, field_window, block_from);
    const core::Vec2 to_goal = walk.local_goal - state.pose.position;
    const double len = to_goal.norm();
    const core::Vec2 front =
        len > 1e-9 ? core::Vec2(walk.local_goal + to_goal * (params_.forward_point_distance / len)) : walk.local_goal;
    long fx, fy;
    local.world_to_map_unbounded(front, fx, fy);
    if (!front_field_.add_seed(static_cast<int>(fx), static_cast<int>(fy)))
        front_field_.add_seed(static_cast<int>(mx), static_cast<int>(my));
    path_field_.propagate();
    goal_field_.propagate();
    front_field_.propagate();
    if (escape_mode_) {
        // Distance to the nearest cell below 253 (the way out), through anything but obstacles.
        escape_field_.reset(local, field_window, costmap::cost::lethal);
        for (int y = field_window.min_y; y < field_window.max_y; ++y)
            for (int x = field_window.min_x; x < field_window.max_x; ++x)
                if (local.cost(static_cast<unsigned>(x), static_cast<unsigned>(y)) < costmap::cost::inscribed)
                    escape_field_.add_seed(x, y);
        escape_field_.propagate();
    }
    return true;
}

EMONAV_INLINE std::size_t DwaPlanner::closest_path_index(const Path& global_path, const core::Vec2& robot) const {
    std::size_t closest = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < global_path.poses.size(); ++i) {
        const double d2 = (global_path.poses[i].position - robot).squaredNorm();
        if (d2 < best_d2) {
            best_d2 = d2;
            closest = i;
        }
    }
    return closest;
}

EMONAV_INLINE DwaPlanner::PathWalk DwaPlanner::seed_path_field(const Path& global_path, std::size_t closest,
                                                               const costmap::Cell& robot_cell, int field_half,
                                                               const costmap::CellWindow& window,
                                                               const costmap::Costmap2D& local) {
    // Walks the path from the closest pose in steps of half a cell until it first leaves `window`, seeding
    // the path field with its free cells; the local goal is the last free one. When the path leaves the
    // window inside a blocked stretch (e.g. through a person's zone that extends past the window), the walk
    // goes on to the first free path point after it (`beyond`), at most 2 field_half cells from the robot
    // (which bounds a grown window to 5 field_half + 1 cells a side).
    PathWalk walk;
    bool left_window = false, last_free = true, gave_up = false;
    const auto visit = [&](const core::Vec2& p) {
        long mx, my;
        local.world_to_map_unbounded(p, mx, my);
        if (left_window) {
            if (std::abs(mx - static_cast<long>(robot_cell.x)) > 2L * field_half ||
                std::abs(my - static_cast<long>(robot_cell.y)) > 2L * field_half) {
                gave_up = true;
                return;
            }
            if (local.in_bounds(mx, my) &&
                local.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my)) < costmap::cost::inscribed) {
                walk.have_beyond = true;
                walk.beyond = p;
            }
            return;
        }
        if (!window.contains(static_cast<int>(mx), static_cast<int>(my))) {
            left_window = true;
            walk.blocked_exit = !last_free;
            return;
        }
        last_free = path_field_.add_seed(static_cast<int>(mx), static_cast<int>(my));
        if (last_free) {
            walk.have_local_goal = true;
            walk.local_goal = p;
        }
    };
    const auto done = [&] { return walk.have_beyond || gave_up || (left_window && !walk.blocked_exit); };
    const double step = 0.5 * local.resolution();
    const auto& poses = global_path.poses;
    visit(poses[closest].position);
    for (std::size_t i = closest; i + 1 < poses.size() && !done(); ++i) {
        const core::Vec2& a = poses[i].position;
        const core::Vec2& b = poses[i + 1].position;
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int k = 1; k <= pieces && !done(); ++k) visit(a + (b - a) * (static_cast<double>(k) / pieces));
    }
    return walk;
}

EMONAV_INLINE core::Vec2 DwaPlanner::carrot_point(const Path& global_path, std::size_t closest, double distance) {
    const auto& poses = global_path.poses;
    core::Vec2 carrot = poses[closest].position;
    double remaining = distance;
    for (std::size_t i = closest; i + 1 < poses.size(); ++i) {
        const core::Vec2& a = poses[i].position;
        const core::Vec2& b = poses[i + 1].position;
        const double len = (b - a).norm();
        if (len >= remaining) return a + (b - a) * (len > 0.0 ? remaining / len : 0.0);
        remaining -= len;
        carrot = b;
    }
    return carrot;
}

}  // namespace emonav::planning
