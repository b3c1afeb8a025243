// Inline definitions of emonav/planning/dijkstra_planner.hpp, which includes this file at its end: not for direct use.
// DijkstraPlanner: from the optimal cell path to a smooth world-frame path (cost-bounded line-of-sight
// shortcuts), then to poses.
#pragma once
#include <algorithm>
#include <cmath>
#include "emonav/core/inline.hpp"

#include "emonav/planning/detail/grid_segment.hpp"
#include "emonav/planning/dijkstra_planner.hpp"

namespace emonav::planning {
namespace detail {

/// Greedy string pulling over `pts` with prefix costs `prefix`: from each anchor, the farthest later vertex
/// (found by doubling, then bisection) whose straight segment is traversable and costs at most the
/// replaced part of the polyline times (1 + tol). Writes the kept vertices and their prefix costs.
EMONAV_INLINE void pull_string(const costmap::Costmap2D& map, const double* lut, bool check_corners, double tol,
                               const std::vector<core::Vec2>& pts, const std::vector<double>& prefix,
                               std::vector<core::Vec2>& out, std::vector<double>& out_prefix) {
    out.clear();
    out_prefix.clear();
    const std::size_t n = pts.size();
    if (n == 0) return;
    out.push_back(pts[0]);
    out_prefix.push_back(0.0);
    std::size_t i = 0;
    while (i + 1 < n) {
        double seg = 0.0;
        auto shortcut = [&](std::size_t j, double& c) {
            const double replaced = prefix[j] - prefix[i];
            return detail::segment_cost(map, lut, pts[i], pts[j], check_corners, c) &&
                   c <= replaced * (1.0 + tol) + 1e-9 * std::max(1.0, replaced);
        };
        std::size_t lo = i + 1;  // the polyline's own segment is always acceptable
        double lo_cost = prefix[i + 1] - prefix[i];
        std::size_t hi = n;  // first index known to fail (or n)
        for (std::size_t step = 2; i + step < n; step *= 2) {
            if (shortcut(i + step, seg)) {
                lo = i + step;
                lo_cost = seg;
            } else {
                hi = i + step;
                break;
            }
        }
        if (hi == n && lo != n - 1) {
            if (shortcut(n - 1, seg)) {
                lo = n - 1;
                lo_cost = seg;
            } else {
                hi = n - 1;
            }
        }
        while (hi > lo + 1 && lo != n - 1) {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (shortcut(mid, seg)) {
                lo = mid;
                lo_cost = seg;
            } else {
                hi = mid;
            }
        }
        out.push_back(pts[lo]);
        out_prefix.push_back(out_prefix.back() + lo_cost);
        i = lo;
    }
}

/// Slides each interior vertex of `pts` by a shrinking step (1/2 to 1/16 cell, 8 directions) whenever that
/// lowers the cost integral of its two segments, both staying traversable; so the corners of the pulled
/// string move from cell centres towards the obstacle corners they wrap. Every accepted move lowers the
/// cost, so the polyline's cost never increases. Rewrites `prefix` to the new prefix costs.
EMONAV_INLINE void refine_vertices(const costmap::Costmap2D& map, const double* lut, bool check_corners,
                                   std::vector<core::Vec2>& pts, std::vector<double>& prefix,
                                   std::vector<double>& seg) {
    const std::size_t n = pts.size();
    if (n < 3) return;
    seg.resize(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) seg[i] = prefix[i + 1] - prefix[i];
    const double res = map.resolution();
    static constexpr double dirs[8][2] = {{1, 0},
                                          {-1, 0},
                                          {0, 1},
                                          {0, -1},
                                          {0.7071067811865476, 0.7071067811865476},
                                          {-0.7071067811865476, 0.7071067811865476},
                                          {0.7071067811865476, -0.7071067811865476},
                                          {-0.7071067811865476, -0.7071067811865476}};
    for (double step = 0.5; step >= 1.0 / 16.0; step *= 0.5) {
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double base = seg[i - 1] + seg[i];
            double best = base - 1e-9 * std::max(1.0, base);
            core::Vec2 best_point = pts[i];
            double best_a = 0.0, best_b = 0.0;
            for (const auto& d : dirs) {
                const core::Vec2 q = pts[i] + core::Vec2(d[0], d[1]) * (step * res);
                double ca = 0.0, cb = 0.0;
                if (!detail::segment_cost(map, lut, pts[i - 1], q, check_corners, ca) || ca >= best) continue;
                if (!detail::segment_cost(map, lut, q, pts[i + 1], check_corners, cb) || ca + cb >= best) continue;
                best = ca + cb;
                best_point = q;
                best_a = ca;
                best_b = cb;
            }
            if (best_point != pts[i]) {
                pts[i] = best_point;
                seg[i - 1] = best_a;
                seg[i] = best_b;
            }
        }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) prefix[i + 1] = prefix[i] + seg[i];
}

}  // namespace detail

EMONAV_INLINE void DijkstraPlanner::build_path(const costmap::Costmap2D& costmap, const core::Pose2& start,
                                               const core::Pose2& goal, const core::Vec2& end_point,
                                               PlanResult& result) {
    const bool corners = !params_.allow_corner_cutting;
    // The staircase polyline: start point, the cell centres, the end point, with its exact cost integral.
    points_.clear();
    prefix_cost_.clear();
    // At most the cells and the two end points: reserved, so that a first plan's pushes never reallocate.
    const std::size_t max_points = cell_path_.size() + 2;
    points_.reserve(max_points);
    prefix_cost_.reserve(max_points);
    smooth_.reserve(max_points);
    smooth_prefix_.reserve(max_points);
    auto push_point = [&](const core::Vec2& p, double cost_from_previous) {
        if (!points_.empty() && (p - points_.back()).squaredNorm() == 0.0) return;
        prefix_cost_.push_back(points_.empty() ? 0.0 : prefix_cost_.back() + cost_from_previous);
        points_.push_back(p);
    };
    const std::uint8_t* grid = grid_data();
    double c = 0.0;
    double grid_cost = 0.0;
    push_point(start.position, 0.0);
    for (std::size_t k = 0; k < cell_path_.size(); ++k) {
        const std::size_t idx = cell_path_[k];
        const core::Vec2 centre =
            costmap.map_to_world(static_cast<long>(idx % stride_) - 1, static_cast<long>(idx / stride_) - 1);
        if (k == 0) {
            detail::segment_cost(costmap, cost_lut_, points_.back(), centre, corners, c);  // inside the start cell
        } else {
            // The exact edge cost len * (c(a) + c(b)) / 2, in double precision.
            const std::size_t prev = cell_path_[k - 1];
            const std::size_t step = idx > prev ? idx - prev : prev - idx;
            const double len = (step == 1 || step == stride_) ? 1.0 : 1.41421356237309504880;
            c = len * (half_cost_lut_[grid[idx]] + half_cost_lut_[grid[prev]]);
            grid_cost += c;
        }
        push_point(centre, c);
    }
    c = 0.0;
    detail::segment_cost(costmap, cost_lut_, points_.back(), end_point, corners, c);  // inside the end cell
    push_point(end_point, c);

    result.cost = grid_cost;
    const std::vector<core::Vec2>* verts = &points_;
    const std::vector<double>* vprefix = &prefix_cost_;
    if (params_.smooth_path && points_.size() > 2) {
        const double tol = params_.smoothing_cost_tolerance;
        detail::pull_string(costmap, cost_lut_, corners, tol, points_, prefix_cost_, smooth_, smooth_prefix_);
        // A second pass over the kept vertices removes kinks the first, greedy pass left.
        detail::pull_string(costmap, cost_lut_, corners, tol, smooth_, smooth_prefix_, points_, prefix_cost_);
        detail::refine_vertices(costmap, cost_lut_, corners, points_, prefix_cost_, smooth_prefix_);
        detail::pull_string(costmap, cost_lut_, corners, tol, points_, prefix_cost_, smooth_, smooth_prefix_);
        points_.swap(smooth_);
        prefix_cost_.swap(smooth_prefix_);
    }
    result.path_cost = vprefix->back();

    // Poses along the vertices, at most pose_spacing_cells apart.
    auto& poses = result.path.poses;
    poses.clear();
    double length = 0.0;
    const double spacing = params_.pose_spacing_cells * costmap.resolution();
    const std::size_t n = verts->size();
    auto pieces_of = [&](std::size_t k) {
        const double len = ((*verts)[k + 1] - (*verts)[k]).norm();
        return spacing > 0.0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / spacing))) : 1;
    };
    std::size_t pose_count = 2;
    for (std::size_t k = 0; k + 1 < n; ++k) pose_count += pieces_of(k);
    poses.reserve(pose_count);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const core::Vec2& a = (*verts)[k];
        const core::Vec2& b = (*verts)[k + 1];
        const core::Vec2 d = b - a;
        const double len = d.norm();
        length += len;
        const double yaw = std::atan2(d.y(), d.x());
        const std::size_t pieces = pieces_of(k);
        for (std::size_t p = 0; p < pieces; ++p)
            poses.emplace_back(a + d * (static_cast<double>(p) / static_cast<double>(pieces)), yaw);
    }
    if (poses.empty()) poses.emplace_back(verts->front(), start.yaw);
    poses.emplace_back(verts->back(), goal.yaw);
    result.length_m = length;
}

}  // namespace emonav::planning
