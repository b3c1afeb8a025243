// Inline definitions of emonav/nav/walker_lanes.hpp, which includes this file at its end: not for direct use.
// Walkers' predicted lanes in the global plan's grid.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/walker_lanes.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/cost_values.hpp"

namespace emonav::nav {
EMONAV_INLINE bool in_walker_lane(const core::Vec2& cell_centre, const WalkerLane& walker, const core::Vec2& robot,
                                  double robot_speed, const PredictionParams& prediction) {
    if (!(robot_speed > 0.0)) return false;
    const double horizon = prediction.plan_horizon;
    const double arrival = (cell_centre - robot).norm() / robot_speed;
    const double t_lo = std::max(0.0, arrival - prediction.arrival_slack);
    if (t_lo > horizon) return false;
    const double r = walker.radius + prediction.growth * std::min(arrival, horizon);
    const core::Vec2 w = cell_centre - walker.position;
    const double vv = walker.velocity.squaredNorm();
    if (vv < 1e-12) return w.squaredNorm() <= r * r;
    // |w - v t| <= r  <=>  vv t^2 - 2 (w.v) t + |w|^2 - r^2 <= 0: the walker is near c during [t1, t2].
    const double b = w.dot(walker.velocity);
    const double disc = b * b - vv * (w.squaredNorm() - r * r);
    if (disc < 0.0) return false;
    const double root = std::sqrt(disc);
    // At a speed off by up to speed_error the walker is near c from t1 / (1 + e) to t2 / (1 - e).
    const double e = prediction.speed_error;
    const double t1 = (b - root) / vv / (1.0 + e), t2 = (b + root) / vv / (1.0 - e);
    return t2 >= t_lo && t1 <= horizon;
}

EMONAV_INLINE void draw_walker_lane(costmap::Costmap2D& map, const WalkerLane& walker, const core::Vec2& robot,
                                    const core::Vec2& travel, double robot_speed, const PredictionParams& prediction,
                                    const MannersParams& manners) {
    if (!(robot_speed > 0.0) || map.cell_count() == 0) return;
    const double horizon = prediction.plan_horizon;
    const double speed = walker.velocity.norm();
    const core::Vec2 heading = speed > 1e-9 ? core::Vec2(walker.velocity / speed) : core::Vec2(1.0, 0.0);
    const core::Vec2 left(-heading.y(), heading.x());
    const double r_max = walker.radius + prediction.growth * horizon;

    // The keep-side band: only for an oncoming walker ahead of the robot.
    double side_sign = 0.0;  // the wrong side's sign of the lateral coordinate (walker frame, y to the left)
    const double travel_norm = travel.norm();
    if (manners.keep_side != Side::none && manners.side_cost > 0.0 && speed > 1e-9 && travel_norm > 1e-9) {
        const core::Vec2 dir = travel / travel_norm;
        const bool oncoming = heading.dot(dir) < std::cos(core::deg_to_rad(manners.oncoming_angle_deg));
        const bool ahead = (walker.position - robot).dot(dir) > 0.0;
        // Keeping right, the robot passes with the walker on its left: on the walker's left too (both pass
        // left shoulder to left shoulder), so the walker's right side (y < 0) is the wrong one.
        if (oncoming && ahead) side_sign = manners.keep_side == Side::right ? -1.0 : 1.0;
    }
    const double band = side_sign != 0.0 ? r_max + manners.side_width : r_max;
    const core::Vec2 end = walker.position + walker.velocity * (horizon * (1.0 + prediction.speed_error));
    const core::Vec2 lo(std::min(walker.position.x(), end.x()) - band, std::min(walker.position.y(), end.y()) - band);
    const core::Vec2 hi(std::max(walker.position.x(), end.x()) + band, std::max(walker.position.y(), end.y()) + band);
    const costmap::CellWindow win = map.window_of(lo, hi);
    const std::uint8_t side_value = static_cast<std::uint8_t>(std::floor(manners.side_cost));
    const double length = speed * horizon * (1.0 + prediction.speed_error);
    for (int my = win.min_y; my < win.max_y; ++my) {
        for (int mx = win.min_x; mx < win.max_x; ++mx) {
            const unsigned ux = static_cast<unsigned>(mx), uy = static_cast<unsigned>(my);
            const std::uint8_t old = map.cost(ux, uy);
            if (old == costmap::cost::unknown || old >= kLaneCost) continue;
            const core::Vec2 c = map.map_to_world(mx, my);
            std::uint8_t value = 0;
            if (in_walker_lane(c, walker, robot, robot_speed, prediction)) {
                value = kLaneCost;
            } else if (side_sign != 0.0) {
                const core::Vec2 w = c - walker.position;
                const double along = w.dot(heading), across = w.dot(left);
                if (along >= -r_max && along <= length + r_max && across * side_sign > 0.0 && std::abs(across) <= band)
                    value = side_value;
            }
            if (value > old) map.set_cost(ux, uy, value);
        }
    }
}

}  // namespace emonav::nav
