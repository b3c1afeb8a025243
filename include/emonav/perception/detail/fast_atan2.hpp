#pragma once
/// \file
/// Internal to emonav::perception: atan2 without the libm call, for the per-point angles of the leg
/// features (two per cluster point, the largest single cost of the features before). Octant reduction to
/// [0, 1], then to [0, tan(pi/8)] by atan(a) = pi/4 + atan((a - 1) / (a + 1)), then the Taylor series to
/// t^19, whose remainder is below tan(pi/8)^21 / 21 < 5e-10 rad: far below a float feature's resolution.

#include <algorithm>
#include <cmath>

namespace emonav::perception::detail {

/// atan2(y, x) in [-pi, pi] within 1e-9 rad of std::atan2 for finite arguments; 0 when x = y = 0. The
/// sign of a zero `y` is ignored (atan2(-0.0, -1) gives +pi, not -pi). Not for NaN or infinite arguments.
inline double fast_atan2(double y, double x) {
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kTanPi8 = 0.41421356237309503;
    const double ax = std::abs(x), ay = std::abs(y);
    const double hi = std::max(ax, ay), lo = std::min(ax, ay);
    if (!(hi > 0.0)) return 0.0;
    const double a = lo / hi;  // tangent of the angle folded into [0, pi/4]
    const bool upper = a > kTanPi8;
    const double t = upper ? (a - 1.0) / (a + 1.0) : a;  // |t| <= tan(pi/8)
    const double s = t * t;
    double r = 1.0 / 19.0;
    r = 1.0 / 17.0 - s * r;
    r = 1.0 / 15.0 - s * r;
    r = 1.0 / 13.0 - s * r;
    r = 1.0 / 11.0 - s * r;
    r = 1.0 / 9.0 - s * r;
    r = 1.0 / 7.0 - s * r;
    r = 1.0 / 5.0 - s * r;
    r = 1.0 / 3.0 - s * r;
    r = t * (1.0 - s * r);
    if (upper) r += 0.25 * kPi;
    if (ay > ax) r = 0.5 * kPi - r;
    if (x < 0.0) r = kPi - r;
    return y < 0.0 ? -r : r;
}

}  // namespace emonav::perception::detail
