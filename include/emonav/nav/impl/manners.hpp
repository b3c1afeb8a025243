// Inline definitions of emonav/nav/manners.hpp, which includes this file at its end: not for direct use.
// The speed cap near people.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/manners.hpp"

#include <algorithm>
#include <limits>

namespace emonav::nav {

EMONAV_INLINE double least_zone_gap(const core::Vec2& robot, const std::vector<planning::MovingZone>& zones,
                                    double horizon, const core::Vec2& heading) {
    constexpr double kStep = 0.25;  // [s]
    double least = std::numeric_limits<double>::infinity();
    for (const planning::MovingZone& z : zones) {
        for (double t = 0.0; t <= horizon + 1e-9; t += kStep) {
            const double gap = z.gap(robot, t);
            if (gap > 0.0 && (z.centre_at(t) - robot).dot(heading) < 0.0) continue;  // passed, being left
            least = std::min(least, gap);
        }
    }
    return least;
}

EMONAV_INLINE double speed_limit_near_people(const core::Vec2& robot, const std::vector<planning::MovingZone>& zones,
                                             double horizon, double max_speed, const MannersParams& manners,
                                             const core::Vec2& heading) {
    if (!manners.slow_down || zones.empty()) return std::numeric_limits<double>::infinity();
    const double gap = least_zone_gap(robot, zones, horizon, heading);
    if (!(gap < manners.slow_distance)) return std::numeric_limits<double>::infinity();
    const double top = std::max(max_speed, manners.near_speed);
    const double w = std::clamp(gap / manners.slow_distance, 0.0, 1.0);
    return manners.near_speed + (top - manners.near_speed) * w;
}

}  // namespace emonav::nav
