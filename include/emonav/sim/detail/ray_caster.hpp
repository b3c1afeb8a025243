#pragma once
/// \file
/// Exact 2D ray casting of a fan of beams against segments and circles, in double precision.
/// Shape-major: each shape is intersected only with the beams inside its angular extent as seen from the
/// sensor, so a scan costs O(beams + sum of the shapes' angular extents) instead of O(beams x shapes).
/// The result is identical to testing every beam against every shape (see the unit test).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "emonav/core/geometry.hpp"

namespace emonav::sim::detail {

/// What a beam hit.
enum class HitKind : std::uint8_t { none = 0, wall = 1, furniture = 2, leg = 3 };

/// A line segment seen by the laser [m], with the kind of object it belongs to.
struct Segment {
    core::Vec2 a, b;
    HitKind kind = HitKind::wall;
};
/// A circle seen by the laser [m].
struct Circle {
    core::Vec2 center;
    double radius = 0.0;
    HitKind kind = HitKind::furniture;
};

/// Smallest t > 0 with origin + t*dir on segment [a, b]; INFINITY when none. `dir` is a unit vector.
inline double ray_segment(const core::Vec2& origin, const core::Vec2& dir, const core::Vec2& a, const core::Vec2& b) {
    const core::Vec2 e = b - a;
    const double denom = dir.x() * e.y() - dir.y() * e.x();
    if (denom == 0.0) return INFINITY;  // parallel: a grazing ray never counts as a return
    const core::Vec2 w = a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
    const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
    if (t <= 0.0 || u < 0.0 || u > 1.0) return INFINITY;
    return t;
}

/// Smallest t > 0 with origin + t*dir on the circle's boundary, entering from outside; INFINITY when the ray
/// misses or the origin is inside. `dir` is a unit vector.
inline double ray_circle(const core::Vec2& origin, const core::Vec2& dir, const core::Vec2& c, double r) {
    const core::Vec2 m = origin - c;
    const double b = m.dot(dir);
    const double cc = m.squaredNorm() - r * r;
    if (cc <= 0.0) return INFINITY;  // origin inside: no return from this shape
    if (b > 0.0) return INFINITY;    // pointing away
    const double disc = b * b - cc;
    if (disc < 0.0) return INFINITY;
    const double t = -b - std::sqrt(disc);
    return t > 0.0 ? t : INFINITY;
}

/// Casts `n` beams from `origin` at world angles angle0 + i*increment (increment > 0) and keeps, per beam,
/// the nearest hit within max_range. Buffers are reused across calls (no allocation after the first scan of
/// a given size). Not thread-safe (owns scratch state).
class RayCaster {
public:
    /// Prepares for n beams; dist and kind are resized to n. The fan's unit vectors relative to its first
    /// beam are cached per (increment, n), so a scan costs one rotation per beam, not a sin/cos.
    void begin(const core::Vec2& origin, double angle0, double increment, std::size_t n, double max_range) {
        origin_ = origin;
        angle0_ = angle0;
        inc_ = increment;
        max_range_ = max_range;
        if (fan_.size() != n || fan_inc_ != increment) {
            fan_.resize(n);
            fan_inc_ = increment;
            for (std::size_t i = 0; i < n; ++i) {
                const double a = increment * static_cast<double>(i);
                fan_[i] = core::Vec2(std::cos(a), std::sin(a));
            }
        }
        dirs_.resize(n);
        dist_.assign(n, INFINITY);
        kind_.assign(n, HitKind::none);
        const double c = std::cos(angle0), s = std::sin(angle0);
        for (std::size_t i = 0; i < n; ++i)
            dirs_[i] = core::Vec2(c * fan_[i].x() - s * fan_[i].y(), s * fan_[i].x() + c * fan_[i].y());
    }

    /// Intersects one segment with the beams inside its angular extent.
    void add(const Segment& s) {
        const core::Vec2 da = s.a - origin_, db = s.b - origin_;
        // Reject a segment entirely beyond max_range (distance from the origin to the segment).
        const core::Vec2 e = s.b - s.a;
        const double len2 = e.squaredNorm();
        double u = len2 > 0.0 ? std::clamp(-da.dot(e) / len2, 0.0, 1.0) : 0.0;
        if ((da + u * e).norm() > max_range_) return;
        const double a0 = std::atan2(da.y(), da.x());
        const double span = core::normalize_angle(std::atan2(db.y(), db.x()) - a0);
        const double start = span >= 0.0 ? a0 : a0 + span;
        visit(start, std::abs(span), [&](std::size_t i) {
            const double t = ray_segment(origin_, dirs_[i], s.a, s.b);
            if (t < dist_[i]) {
                dist_[i] = t;
                kind_[i] = s.kind;
            }
        });
    }

    /// Intersects one circle with the beams inside its angular extent.
    void add(const Circle& c) {
        const core::Vec2 d = c.center - origin_;
        const double dn = d.norm();
        if (dn <= c.radius || dn - c.radius > max_range_) return;
        const double half = std::asin(std::min(1.0, c.radius / dn));
        const double a = std::atan2(d.y(), d.x());
        visit(a - half, 2.0 * half, [&](std::size_t i) {
            const double t = ray_circle(origin_, dirs_[i], c.center, c.radius);
            if (t < dist_[i]) {
                dist_[i] = t;
                kind_[i] = c.kind;
            }
        });
    }

    /// Nearest hit distance per beam [m] (INFINITY for none, or beyond max_range once finish() ran).
    const std::vector<double>& distances() const { return dist_; }
    /// What each beam hit.
    const std::vector<HitKind>& kinds() const { return kind_; }
    /// Drops hits beyond max_range.
    void finish() {
        for (std::size_t i = 0; i < dist_.size(); ++i)
            if (dist_[i] > max_range_) {
                dist_[i] = INFINITY;
                kind_[i] = HitKind::none;
            }
    }
    const core::Vec2& direction(std::size_t i) const { return dirs_[i]; }

private:
    // Calls f(i) for every beam whose angle lies within [start - margin, start + span + margin] modulo 2 pi.
    template <typename F>
    void visit(double start, double span, F&& f) {
        const double two_pi = 2.0 * core::kPi;
        const std::size_t n = dirs_.size();
        if (n == 0) return;
        double rel = std::fmod(start - angle0_, two_pi);
        if (rel < 0.0) rel += two_pi;
        const double margin = inc_;  // one beam either side guards against rounding at the edges
        auto range = [&](double lo, double hi) {
            const double first = std::ceil((lo - margin) / inc_);
            const double last = std::floor((hi + margin) / inc_);
            const double nmax = static_cast<double>(n - 1);
            const long i0 = static_cast<long>(std::max(0.0, first));
            const long i1 = static_cast<long>(std::min(nmax, last));
            for (long i = i0; i <= i1; ++i) f(static_cast<std::size_t>(i));
        };
        // The interval [rel, rel + span] may wrap past 2 pi, and the margin may reach below 0.
        range(rel, std::min(rel + span, two_pi));
        if (rel + span > two_pi) range(0.0, rel + span - two_pi);
        if (rel < margin) range(rel + two_pi - margin, two_pi);  // beams just below the fan's wrap point
    }

    core::Vec2 origin_ = core::Vec2::Zero();
    double angle0_ = 0.0, inc_ = 1.0, max_range_ = 0.0;
    std::vector<core::Vec2> fan_;  // unit vectors at i * increment
    double fan_inc_ = 0.0;
    std::vector<core::Vec2> dirs_;
    std::vector<double> dist_;
    std::vector<HitKind> kind_;
};

}  // namespace emonav::sim::detail
