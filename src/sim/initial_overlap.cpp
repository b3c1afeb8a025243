// Bodies overlapping at t = 0: circles (robot, people) against each other and the static world.
#include "emonav/sim/initial_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/costmap/map_io.hpp"

namespace emonav::sim {

using core::Vec2;

namespace {

struct Disc {
    std::string name;
    Vec2 centre;
    double radius;
};

/// Signed distance from `p` to the convex polygon `poly` (either orientation) [m]: > 0 outside, < 0 inside
/// (minus the distance to the nearest edge).
double signed_distance(const std::vector<Vec2>& poly, const Vec2& p) {
    double twice_area = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % poly.size()];
        twice_area += a.x() * b.y() - a.y() * b.x();
    }
    const double orientation = twice_area < 0.0 ? -1.0 : 1.0;
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2& a = poly[i];
        const Vec2 edge = poly[(i + 1) % poly.size()] - a;
        const Vec2 rel = p - a;
        if (orientation * (edge.x() * rel.y() - edge.y() * rel.x()) < 0.0) inside = false;  // outside this edge
        const double u = std::clamp(rel.dot(edge) / edge.squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (rel - u * edge).norm());
    }
    return inside ? -nearest : nearest;
}

/// Signed distance from `p` to the axis-aligned box [lo, hi] [m].
double box_distance(const Vec2& lo, const Vec2& hi, const Vec2& p) {
    const Vec2 d = (lo - p).cwiseMax(p - hi);  // per axis: > 0 outside
    const Vec2 outside = d.cwiseMax(Vec2::Zero());
    return outside.norm() + std::min(0.0, d.maxCoeff());
}

std::vector<Disc> bodies(const Scenario& sc) {
    std::vector<Disc> out{{"robot", sc.robot_start.position, sc.pepper.radius}};
    for (std::size_t i = 0; i < sc.people.size(); ++i)
        out.push_back({"people[" + std::to_string(i) + "] (id " + std::to_string(sc.people[i].id) + ")",
                       sc.people[i].start.position, sc.people[i].body.body_radius});
    return out;
}

void add_if_overlapping(std::vector<BodyOverlap>& out, const Disc& d, std::string other, double distance) {
    const double depth = d.radius - distance;
    if (depth > kInitialOverlapTolerance) out.push_back({d.name, std::move(other), depth});
}

// The disc against the occupied (lethal) cells of the map within its reach.
void check_map(std::vector<BodyOverlap>& out, const Disc& d, const costmap::Costmap2D& map) {
    const double res = map.resolution();
    long x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    map.world_to_map_unbounded(d.centre - Vec2(d.radius, d.radius), x0, y0);
    map.world_to_map_unbounded(d.centre + Vec2(d.radius, d.radius), x1, y1);
    double deepest = 0.0;
    long at_x = -1, at_y = -1;
    for (long y = std::max(0L, y0); y <= std::min<long>(y1, static_cast<long>(map.size_y()) - 1); ++y)
        for (long x = std::max(0L, x0); x <= std::min<long>(x1, static_cast<long>(map.size_x()) - 1); ++x) {
            if (map.cost(static_cast<unsigned>(x), static_cast<unsigned>(y)) != costmap::cost::lethal) continue;
            const Vec2 lo = map.origin() + Vec2(static_cast<double>(x) * res, static_cast<double>(y) * res);
            const double depth = d.radius - box_distance(lo, lo + Vec2(res, res), d.centre);
            if (depth > deepest) {
                deepest = depth;
                at_x = x;
                at_y = y;
            }
        }
    if (deepest > kInitialOverlapTolerance)
        out.push_back(
            {d.name, "the map's occupied cell (" + std::to_string(at_x) + ", " + std::to_string(at_y) + ")", deepest});
}

}  // namespace

std::vector<BodyOverlap> initial_overlaps(const Scenario& sc, const costmap::Costmap2D* map) {
    std::vector<BodyOverlap> out;
    const std::vector<Disc> discs = bodies(sc);
    for (std::size_t i = 0; i < discs.size(); ++i) {
        const Disc& d = discs[i];
        for (std::size_t j = i + 1; j < discs.size(); ++j)
            add_if_overlapping(out, d, discs[j].name, (discs[j].centre - d.centre).norm() - discs[j].radius);
        if (sc.walls) {
            // The walls lie just outside the bounds: a disc reaches into one when it crosses the bounds' edge.
            const double inner = std::min({d.centre.x() - sc.bounds_min.x(), sc.bounds_max.x() - d.centre.x(),
                                           d.centre.y() - sc.bounds_min.y(), sc.bounds_max.y() - d.centre.y()});
            add_if_overlapping(out, d, "the wall along world.bounds", inner);
        }
        for (std::size_t k = 0; k < sc.obstacles.size(); ++k)
            add_if_overlapping(out, d, "world.obstacles[" + std::to_string(k) + "]",
                               signed_distance(sc.obstacles[k].vertices, d.centre));
        for (std::size_t k = 0; k < sc.furniture.size(); ++k) {
            const Furniture& f = sc.furniture[k];
            add_if_overlapping(out, d,
                               "world.furniture[" + std::to_string(k) + "] (" +
                                   (f.kind == Furniture::Kind::table ? "table" : "chair") + ")",
                               signed_distance(Obstacle::box(f.center, f.size, f.yaw).vertices, d.centre));
        }
        if (map) check_map(out, d, *map);
    }
    return out;
}

void require_no_initial_overlap(const Scenario& sc) {
    std::vector<BodyOverlap> found;
    if (sc.map_file.empty()) {
        found = initial_overlaps(sc, nullptr);
    } else {
        const costmap::Costmap2D map = costmap::load_map(sc.map_file);
        found = initial_overlaps(sc, &map);
    }
    if (found.empty()) return;
    const BodyOverlap& o = found.front();
    char depth[64];
    std::snprintf(depth, sizeof depth, "%.3f m", o.depth_m);
    std::string message = (sc.source.empty() ? sc.name : sc.source) + ": " + o.first + " and " + o.second +
                          " overlap by " + depth +
                          " at t = 0 (the simulator would push them apart at once); move one of them";
    if (found.size() > 1) message += " (" + std::to_string(found.size() - 1) + " more overlaps)";
    throw Error(message);
}

}  // namespace emonav::sim
