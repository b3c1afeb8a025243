#pragma once
/// \file
/// Internal: the exact cost integral of a straight segment over a costmap, cell by cell
/// (Amanatides & Woo's grid traversal), used by the global planner's smoothing and by its tests.

#include <cmath>
#include <cstdint>
#include <limits>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"

namespace emonav::planning::detail {

/// Integrates the per-cell cost `lut[value]` [cost/cell] along the segment a -> b (world frame [m]) over
/// `map`, in cost units (cost/cell times cells of length). Every cell the segment passes through, even for
/// an infinitesimal length, must be on the map and traversable (lut >= 0); where the segment passes exactly
/// through a cell corner (within 1e-9 of the step parameter) and `check_corners` is set, the two cells
/// beside the corner must be traversable too. Returns false (leaving `cost` untouched) otherwise.
/// `lut` holds 256 entries. Both points must be finite.
inline bool segment_cost(const costmap::Costmap2D& map, const double* lut, const core::Vec2& a, const core::Vec2& b,
                         bool check_corners, double& cost) {
    const double res = map.resolution();
    const double ax = (a.x() - map.origin().x()) / res;
    const double ay = (a.y() - map.origin().y()) / res;
    const double dx = (b.x() - map.origin().x()) / res - ax;
    const double dy = (b.y() - map.origin().y()) / res - ay;
    const double length = std::hypot(dx, dy);  // [cells]
    long cx = static_cast<long>(std::floor(ax));
    long cy = static_cast<long>(std::floor(ay));
    auto traversable = [&](long x, long y) { return map.in_bounds(x, y) && lut[map.cost(x, y)] >= 0.0; };
    if (!traversable(cx, cy)) return false;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const long step_x = dx > 0.0 ? 1 : -1;
    const long step_y = dy > 0.0 ? 1 : -1;
    const double delta_x = dx != 0.0 ? 1.0 / std::fabs(dx) : inf;
    const double delta_y = dy != 0.0 ? 1.0 / std::fabs(dy) : inf;
    double next_x = dx > 0.0   ? (static_cast<double>(cx) + 1.0 - ax) * delta_x
                    : dx < 0.0 ? (ax - static_cast<double>(cx)) * delta_x
                               : inf;
    double next_y = dy > 0.0   ? (static_cast<double>(cy) + 1.0 - ay) * delta_y
                    : dy < 0.0 ? (ay - static_cast<double>(cy)) * delta_y
                               : inf;
    constexpr double corner_eps = 1e-9;
    double t = 0.0;
    double total = 0.0;
    // At most one step per crossed grid line, plus slack for corner steps.
    const double max_steps = std::fabs(dx) + std::fabs(dy) + 4.0;
    for (double steps = 0.0; steps <= max_steps; steps += 1.0) {
        const double c = lut[map.cost(static_cast<unsigned>(cx), static_cast<unsigned>(cy))];
        const double t_next = std::min({next_x, next_y, 1.0});
        total += (t_next - t) * length * c;
        if (t_next >= 1.0) {
            cost = total;
            return true;
        }
        t = t_next;
        if (next_x < next_y - corner_eps) {
            cx += step_x;
            next_x += delta_x;
        } else if (next_y < next_x - corner_eps) {
            cy += step_y;
            next_y += delta_y;
        } else {  // through a corner: a diagonal step
            if (check_corners && (!traversable(cx + step_x, cy) || !traversable(cx, cy + step_y))) return false;
            cx += step_x;
            cy += step_y;
            next_x += delta_x;
            next_y += delta_y;
        }
        if (!traversable(cx, cy)) return false;
    }
    return false;  // not reached for finite input
}

}  // namespace emonav::planning::detail
