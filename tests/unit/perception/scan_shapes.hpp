#pragma once
// Test utilities: analytic laser scans by ray casting circles and segments from the origin.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "emonav/core/laser_scan.hpp"

namespace emonav::test {

struct CircleShape {
    core::Vec2 center;
    double radius;
};
struct SegmentShape {
    core::Vec2 a, b;
};

/// Range along unit direction d from the origin to the circle (nearest positive hit) or +inf.
inline double ray_circle(const core::Vec2& d, const CircleShape& c) {
    const double b = d.dot(c.center);
    const double disc = b * b - (c.center.squaredNorm() - c.radius * c.radius);
    if (disc < 0.0) return std::numeric_limits<double>::infinity();
    const double t = b - std::sqrt(disc);
    return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

inline double ray_segment(const core::Vec2& d, const SegmentShape& s) {
    const core::Vec2 e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-15) return std::numeric_limits<double>::infinity();
    const double t = (s.a.x() * e.y() - s.a.y() * e.x()) / den;
    const double u = (s.a.x() * d.y() - s.a.y() * d.x()) / den;
    return (t > 0.0 && u >= 0.0 && u <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

/// A scan of `beams` beams over [angle_min, angle_min + (beams-1) inc]; NaN where nothing is hit.
inline core::LaserScan cast_scan(const std::vector<CircleShape>& circles, const std::vector<SegmentShape>& segments,
                                 int beams = 768, double angle_min = -2.356194496, double inc = 0.006135923,
                                 double range_max = 11.0) {
    core::LaserScan s;
    s.angle_min = angle_min;
    s.angle_increment = inc;
    s.range_min = 0.03;
    s.range_max = range_max;
    s.ranges.resize(static_cast<std::size_t>(beams));
    for (int i = 0; i < beams; ++i) {
        const double a = angle_min + inc * i;
        const core::Vec2 d(std::cos(a), std::sin(a));
        double r = std::numeric_limits<double>::infinity();
        for (const auto& c : circles) r = std::min(r, ray_circle(d, c));
        for (const auto& g : segments) r = std::min(r, ray_segment(d, g));
        s.ranges[static_cast<std::size_t>(i)] =
            (r < range_max) ? static_cast<float>(r) : std::numeric_limits<float>::quiet_NaN();
    }
    return s;
}

}  // namespace emonav::test
