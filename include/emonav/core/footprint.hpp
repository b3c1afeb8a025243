#pragma once
/// \file
/// The robot's outline on the floor: a circle or a convex polygon in the robot frame.

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "emonav/core/error.hpp"
#include "emonav/core/geometry.hpp"

namespace emonav::core {

/// [m] Pepper's base radius, the one home of this number: the robot radius used in social-navigation
/// evaluations of Pepper (Cardiff social_nav_metrics config robot_radius 0.3). Footprint::pepper(), the
/// metrics' robot cylinder, the simulator's Pepper, the proxemics policy and the CLI defaults use it.
inline constexpr double kPepperRadius = 0.30;

/// A robot footprint in the robot's base frame (x forward, y left), either a circle centred on the origin
/// or a convex polygon (vertices in counter-clockwise or clockwise order, at least 3, origin inside).
/// Thread safety: immutable after construction; const use from many threads is safe.
class Footprint {
public:
    enum class Shape { circle, polygon };

    /// Pepper's base as a circle of radius 0.30 m: the robot radius used in social-navigation evaluations
    /// of Pepper (Cardiff social_nav_metrics config), which covers the 0.48 x 0.425 m spec-sheet outline
    /// to within 2 cm (its circumscribed radius is 0.32 m).
    static Footprint pepper() { return circle(kPepperRadius); }

    /// Pepper's spec-sheet outline as a box, 0.425 m deep (x) by 0.48 m wide (y), centred on the base.
    static Footprint pepper_box() { return box(0.425, 0.48); }

    /// A circle of `radius` [m] > 0. Throws emonav::Error otherwise.
    static Footprint circle(double radius) {
        require(std::isfinite(radius) && radius > 0.0, "Footprint", "radius", radius, "must be finite and > 0");
        Footprint f;
        f.shape_ = Shape::circle;
        f.radius_ = radius;
        f.inscribed_ = radius;
        return f;
    }

    /// An axis-aligned box `length` [m] along x by `width` [m] along y, centred on the origin.
    static Footprint box(double length, double width) {
        require(std::isfinite(length) && length > 0.0, "Footprint", "length", length, "must be finite and > 0");
        require(std::isfinite(width) && width > 0.0, "Footprint", "width", width, "must be finite and > 0");
        const double hx = 0.5 * length, hy = 0.5 * width;
        return polygon({Vec2(hx, hy), Vec2(-hx, hy), Vec2(-hx, -hy), Vec2(hx, -hy)});
    }

    /// A convex polygon. Throws emonav::Error when there are fewer than 3 vertices, a vertex is not finite,
    /// the polygon is not strictly convex, or the origin is not strictly inside.
    static Footprint polygon(std::vector<Vec2> vertices) {
        require(vertices.size() >= 3, "Footprint", "vertices.size()", vertices.size(), "needs at least 3");
        for (const Vec2& v : vertices) require(v.allFinite(), "Footprint", "vertex", v.transpose(), "must be finite");
        double signed_area = 0.0;
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            const Vec2& a = vertices[i];
            const Vec2& b = vertices[(i + 1) % vertices.size()];
            signed_area += a.x() * b.y() - a.y() * b.x();
        }
        if (signed_area < 0.0) std::reverse(vertices.begin(), vertices.end());
        double inscribed = INFINITY, circumscribed = 0.0;
        const std::size_t n = vertices.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2& a = vertices[i];
            const Vec2& b = vertices[(i + 1) % n];
            const Vec2& c = vertices[(i + 2) % n];
            const Vec2 e1 = b - a, e2 = c - b;
            require(e1.x() * e2.y() - e1.y() * e2.x() > 0.0, "Footprint", "vertex index", (i + 1) % n,
                    "polygon must be strictly convex");
            const double len = e1.norm();
            // Distance from the origin to edge a-b (positive when the origin is on the inner side).
            const double dist = (e1.x() * (-a.y()) - e1.y() * (-a.x())) / len;
            require(dist > 0.0, "Footprint", "vertex index", i, "origin must lie strictly inside the polygon");
            inscribed = std::min(inscribed, dist);
            circumscribed = std::max(circumscribed, a.norm());
        }
        Footprint f;
        f.shape_ = Shape::polygon;
        f.vertices_ = std::move(vertices);
        f.radius_ = circumscribed;
        f.inscribed_ = inscribed;
        return f;
    }

    Shape shape() const { return shape_; }
    /// Polygon vertices in counter-clockwise order (empty for a circle).
    const std::vector<Vec2>& vertices() const { return vertices_; }
    /// Radius of the largest circle about the origin inside the footprint [m] (costmap_2d's inscribed radius).
    double inscribed_radius() const { return inscribed_; }
    /// Radius of the smallest circle about the origin containing the footprint [m].
    double circumscribed_radius() const { return radius_; }

    /// This footprint grown by `padding` [m] >= 0 on every side (costmap_2d's footprint_padding): a circle's
    /// radius grows by it, a polygon's edges move outward by it (its vertices along the bisectors). Throws
    /// emonav::Error on a negative or non-finite padding.
    Footprint padded(double padding) const {
        require(std::isfinite(padding) && padding >= 0.0, "Footprint", "padding", padding, "must be finite and >= 0");
        if (shape_ == Shape::circle) return circle(radius_ + padding);
        const std::size_t n = vertices_.size();
        std::vector<Vec2> grown(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2& prev = vertices_[(i + n - 1) % n];
            const Vec2& v = vertices_[i];
            const Vec2& next = vertices_[(i + 1) % n];
            // Outward normals of the edges prev->v and v->next (counter-clockwise order: right-hand side).
            const Vec2 e1 = (v - prev).normalized(), e2 = (next - v).normalized();
            const Vec2 n1(e1.y(), -e1.x()), n2(e2.y(), -e2.x());
            grown[i] = v + padding * (n1 + n2) / (1.0 + n1.dot(n2));
        }
        return polygon(std::move(grown));
    }

    /// True when `p` (robot frame) lies inside or on the footprint.
    bool contains(const Vec2& p) const {
        if (shape_ == Shape::circle) return p.squaredNorm() <= radius_ * radius_;
        const std::size_t n = vertices_.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 e = vertices_[(i + 1) % n] - vertices_[i];
            const Vec2 d = p - vertices_[i];
            if (e.x() * d.y() - e.y() * d.x() < 0.0) return false;
        }
        return true;
    }

private:
    Footprint() = default;
    Shape shape_ = Shape::circle;
    double radius_ = 0.0;
    double inscribed_ = 0.0;
    std::vector<Vec2> vertices_;
};

}  // namespace emonav::core
