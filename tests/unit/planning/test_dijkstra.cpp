#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "dijkstra_reference.hpp"
#include "emonav/planning.hpp"
#include "emonav/planning/detail/grid_segment.hpp"

using namespace emonav;
using namespace emonav::planning;
using core::Pose2;
using core::Vec2;
using costmap::Costmap2D;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelTol = 1e-9;  // documented: the planner's cost equals the textbook optimum to rounding

double navfn_cost(std::uint8_t v, const DijkstraParams& p) {
    if (v < costmap::cost::inscribed) return p.neutral_cost + p.cost_factor * v;
    if (v == costmap::cost::unknown && p.allow_unknown) return p.unknown_cost;
    return -1.0;
}

Pose2 centre_pose(const Costmap2D& map, unsigned x, unsigned y, double yaw = 0.0) {
    return Pose2(map.map_to_world(x, y), yaw);
}

/// A random map: lethal blocks, inscribed cells, graded costs and unknown cells.
Costmap2D random_map(std::mt19937& rng, unsigned nx, unsigned ny) {
    Costmap2D map(nx, ny, 0.05, Vec2(-0.3, 0.7));
    std::uniform_int_distribution<int> pick(0, 99);
    std::uniform_int_distribution<int> graded(1, 252);
    for (unsigned y = 0; y < ny; ++y) {
        for (unsigned x = 0; x < nx; ++x) {
            const int r = pick(rng);
            std::uint8_t v = 0;
            if (r < 14) v = costmap::cost::lethal;
            else if (r < 18) v = costmap::cost::inscribed;
            else if (r < 22) v = costmap::cost::unknown;
            else if (r < 50) v = static_cast<std::uint8_t>(graded(rng));
            map.set_cost(x, y, v);
        }
    }
    return map;
}

/// Samples every segment of `path` densely (1/50 cell) and checks each sample lies in a traversable cell.
/// With `corner_touch`, a sample exactly on a cell corner (where corner cutting passes) is accepted.
bool path_is_clear(const Costmap2D& map, const Path& path, const DijkstraParams& p, bool corner_touch = false) {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Vec2 a = path.poses[i].position, b = path.poses[i + 1].position;
        const int samples = std::max(2, static_cast<int>(std::ceil((b - a).norm() / map.resolution() * 50.0)));
        for (int k = 0; k <= samples; ++k) {
            const Vec2 q = a + (b - a) * (static_cast<double>(k) / samples);
            costmap::Cell c;
            if (!map.world_to_map(q, c)) return false;
            if (navfn_cost(map.cost(c.x, c.y), p) >= 0.0) continue;
            const double fx = (q.x() - map.origin().x()) / map.resolution();
            const double fy = (q.y() - map.origin().y()) / map.resolution();
            const bool on_corner = std::fabs(fx - std::round(fx)) < 1e-9 && std::fabs(fy - std::round(fy)) < 1e-9;
            if (!(corner_touch && on_corner)) return false;
        }
    }
    return true;
}

}  // namespace

TEST_CASE("Dijkstra cost equals a textbook Dijkstra on random maps") {
    std::mt19937 rng(20261214);
    DijkstraParams params;
    DijkstraPlanner dijkstra(params);
    DijkstraParams astar_params = params;
    astar_params.use_astar = true;
    DijkstraPlanner astar(astar_params);
    PlanResult result, astar_result;
    int planned = 0, unreachable = 0;
    for (int trial = 0; trial < 400; ++trial) {
        std::uniform_int_distribution<unsigned> size(4, 40);
        const unsigned nx = size(rng), ny = size(rng);
        const Costmap2D map = random_map(rng, nx, ny);
        std::uniform_int_distribution<unsigned> px(0, nx - 1), py(0, ny - 1);
        const unsigned sx = px(rng), sy = py(rng), gx = px(rng), gy = py(rng);
        std::uniform_real_distribution<double> off(0.05, 0.95);
        const Pose2 start(map.origin() + Vec2((sx + off(rng)) * 0.05, (sy + off(rng)) * 0.05), 0.3);
        const Pose2 goal(map.origin() + Vec2((gx + off(rng)) * 0.05, (gy + off(rng)) * 0.05), -1.0);
        dijkstra.plan(map, start, goal, result);
        astar.plan(map, start, goal, astar_result);
        const bool start_free = navfn_cost(map.cost(sx, sy), params) >= 0.0;
        const bool goal_free = navfn_cost(map.cost(gx, gy), params) >= 0.0;
        INFO("trial " << trial << " size " << nx << "x" << ny);
        if (!start_free) {
            CHECK(result.status == PlanStatus::start_in_obstacle);
            continue;
        }
        if (!goal_free) {
            CHECK(result.status == PlanStatus::goal_in_obstacle);
            continue;
        }
        const auto ref = test::reference_potentials(
            map, [&](std::uint8_t v) { return navfn_cost(v, params); }, sx, sy, false);
        const double expected = ref[gy * nx + gx];
        if (expected == kInf) {
            CHECK(result.status == PlanStatus::no_path);
            CHECK(astar_result.status == PlanStatus::no_path);
            CHECK(result.path.empty());
            ++unreachable;
            continue;
        }
        REQUIRE(result.status == PlanStatus::ok);
        REQUIRE(astar_result.status == PlanStatus::ok);
        ++planned;
        CHECK(result.cost >= expected * (1.0 - 1e-12));  // never beats the optimum
        CHECK(result.cost == Approx(expected).epsilon(kRelTol));
        CHECK(astar_result.cost == Approx(expected).epsilon(kRelTol));

        // Every expanded cell's potential is exact; check all finite potentials are upper bounds.
        for (unsigned y = 0; y < ny; ++y)
            for (unsigned x = 0; x < nx; ++x)
                if (dijkstra.potential(x, y) < kInf) CHECK(dijkstra.potential(x, y) >= ref[y * nx + x] * (1 - 1e-12));
        // The path: from start to goal, clear of lethal/inscribed (and here unknown is allowed).
        REQUIRE(result.path.size() >= 2);
        CHECK((result.path.poses.front().position - start.position).norm() < 1e-12);
        CHECK((result.path.poses.back().position - goal.position).norm() < 1e-12);
        CHECK(result.path.poses.back().yaw == -1.0);
        CHECK(path_is_clear(map, result.path, params));
        CHECK(path_is_clear(map, astar_result.path, params));
        CHECK(result.length_m == Approx(result.path.length()).epsilon(1e-12));
        // Smoothing never raises the cost: at most the optimum plus the two pieces inside the end cells.
        const double max_c = params.unknown_cost;
        CHECK(result.path_cost <= result.cost + std::sqrt(2.0) * max_c + 1e-9);
        // path_cost is the integral along the returned path.
        double integral = 0.0;
        double lut[256];
        for (int v = 0; v < 256; ++v) lut[v] = navfn_cost(static_cast<std::uint8_t>(v), params);
        for (std::size_t i = 0; i + 1 < result.path.size(); ++i) {
            double c = 0.0;
            REQUIRE(planning::detail::segment_cost(map, lut, result.path.poses[i].position,
                                                   result.path.poses[i + 1].position, true, c));
            integral += c;
        }
        CHECK(integral == Approx(result.path_cost).epsilon(1e-9));
    }
    CHECK(planned > 100);
    CHECK(unreachable > 5);
}

TEST_CASE("Dijkstra with corner cutting and without unknown matches the reference") {
    std::mt19937 rng(7);
    DijkstraParams params;
    params.allow_corner_cutting = true;
    params.allow_unknown = false;
    params.cost_factor = 3.0;  // global_planner's factor: steeper cost near obstacles
    DijkstraPlanner planner(params);
    int planned = 0;
    for (int trial = 0; trial < 200; ++trial) {
        std::uniform_int_distribution<unsigned> size(4, 30);
        const unsigned nx = size(rng), ny = size(rng);
        const Costmap2D map = random_map(rng, nx, ny);
        std::uniform_int_distribution<unsigned> px(0, nx - 1), py(0, ny - 1);
        const unsigned sx = px(rng), sy = py(rng), gx = px(rng), gy = py(rng);
        const PlanResult r = planner.plan(map, centre_pose(map, sx, sy), centre_pose(map, gx, gy));
        if (navfn_cost(map.cost(sx, sy), params) < 0.0 || navfn_cost(map.cost(gx, gy), params) < 0.0) {
            CHECK(r.status != PlanStatus::ok);
            continue;
        }
        const auto ref = test::reference_potentials(
            map, [&](std::uint8_t v) { return navfn_cost(v, params); }, sx, sy, true);
        const double expected = ref[gy * nx + gx];
        if (expected == kInf) {
            CHECK(r.status == PlanStatus::no_path);
            continue;
        }
        REQUIRE(r.status == PlanStatus::ok);
        CHECK(r.cost == Approx(expected).epsilon(kRelTol));
        CHECK(path_is_clear(map, r.path, params, true));
        // Start and goal are cell centres: smoothing never increases the cost at all.
        CHECK(r.path_cost <= r.cost * (1 + 1e-9));
        ++planned;
    }
    CHECK(planned > 50);
}

TEST_CASE("Dijkstra on an empty map gives the analytic octile cost and a straight path") {
    Costmap2D map(60, 40, 0.1, Vec2(1.0, -2.0));
    DijkstraPlanner planner;
    const PlanResult r = planner.plan(map, centre_pose(map, 2, 3), centre_pose(map, 52, 13, 0.5));
    REQUIRE(r.status == PlanStatus::ok);
    CHECK(r.cost == Approx(50.0 * (40.0 + 10.0 * std::sqrt(2.0))).epsilon(1e-12));
    const double straight = std::hypot(50.0, 10.0) * 0.1;
    CHECK(r.length_m == Approx(straight).epsilon(1e-12));
    CHECK(r.path_cost == Approx(50.0 * std::hypot(50.0, 10.0)).epsilon(1e-9));
    // Dense poses, at most one cell apart, yaw along travel, last yaw the goal's.
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
        CHECK((r.path.poses[i + 1].position - r.path.poses[i].position).norm() <= 0.1 + 1e-12);
    }
    CHECK(r.path.poses.front().yaw == Approx(std::atan2(10.0, 50.0)));
    CHECK(r.path.poses.back().yaw == 0.5);
    // Start and goal in the same cell.
    const PlanResult same = planner.plan(map, Pose2(1.51, -1.69, 0.0), Pose2(1.58, -1.62, 1.0));
    REQUIRE(same.status == PlanStatus::ok);
    CHECK(same.cost == 0.0);
    CHECK(same.path.size() >= 2);
    CHECK(same.length_m == Approx(std::hypot(0.07, 0.07)));
}

TEST_CASE("Dijkstra paths never touch lethal or inscribed cells around a wall corner") {
    // A wall with a single diagonal gap: corner cutting through it is forbidden by default.
    Costmap2D map(20, 20, 0.05, Vec2(0.0, 0.0));
    for (unsigned i = 0; i < 20; ++i) {
        if (i != 10) map.set_cost(i, 10, costmap::cost::lethal);
    }
    map.set_cost(10, 10, 0);
    map.set_cost(9, 11, costmap::cost::inscribed);
    map.set_cost(11, 9, costmap::cost::inscribed);
    DijkstraParams p;
    DijkstraPlanner planner(p);
    const PlanResult r = planner.plan(map, centre_pose(map, 3, 2), centre_pose(map, 17, 18));
    REQUIRE(r.status == PlanStatus::ok);
    CHECK(path_is_clear(map, r.path, p));
    // Closing the gap diagonally: (10,10) lethal, only a diagonal touch between (9,10)-(10,11) remains.
    map.set_cost(10, 10, costmap::cost::lethal);
    map.set_cost(9, 10, 0);
    map.set_cost(9, 11, costmap::cost::lethal);
    map.set_cost(10, 11, 0);
    map.set_cost(10, 9, costmap::cost::lethal);
    // (9,10) free, (10,11) free, diagonal neighbours (9,11) and (10,10) lethal: no passage without cutting.
    map.set_cost(9, 9, costmap::cost::lethal);
    const PlanResult blocked = planner.plan(map, centre_pose(map, 9, 10), centre_pose(map, 10, 11));
    CHECK(blocked.status == PlanStatus::no_path);
    DijkstraParams cutting = p;
    cutting.allow_corner_cutting = true;
    const PlanResult cut = DijkstraPlanner(cutting).plan(map, centre_pose(map, 9, 10), centre_pose(map, 10, 11));
    REQUIRE(cut.status == PlanStatus::ok);
    CHECK(cut.cost == Approx(50.0 * std::sqrt(2.0)));
}

TEST_CASE("Dijkstra gives symmetric costs on symmetric maps") {
    std::mt19937 rng(99);
    DijkstraPlanner planner;
    for (int trial = 0; trial < 40; ++trial) {
        const unsigned n = 25;
        Costmap2D map(n, n, 0.05, Vec2(0.0, 0.0));
        // Symmetric under x <-> y (transpose) and under the point reflection (x, y) -> (n-1-x, n-1-y).
        std::uniform_int_distribution<int> pick(0, 99);
        for (unsigned y = 0; y < n; ++y) {
            for (unsigned x = 0; x <= y; ++x) {
                const int r = pick(rng);
                const std::uint8_t v = r < 12 ? costmap::cost::lethal : r < 40 ? static_cast<std::uint8_t>(r * 5) : 0;
                for (auto [a, b] :
                     {std::pair<unsigned, unsigned>{x, y}, {y, x}, {n - 1 - x, n - 1 - y}, {n - 1 - y, n - 1 - x}})
                    map.set_cost(a, b, v);
            }
        }
        map.set_cost(2, 5, 0);
        map.set_cost(5, 2, 0);
        map.set_cost(n - 3, n - 6, 0);
        map.set_cost(n - 6, n - 3, 0);
        const PlanResult ab = planner.plan(map, centre_pose(map, 2, 5), centre_pose(map, n - 6, n - 3));
        const PlanResult ba = planner.plan(map, centre_pose(map, n - 6, n - 3), centre_pose(map, 2, 5));
        const PlanResult mirrored = planner.plan(map, centre_pose(map, 5, 2), centre_pose(map, n - 3, n - 6));
        REQUIRE(ab.status == ba.status);
        REQUIRE(ab.status == mirrored.status);
        if (ab.status != PlanStatus::ok) continue;
        CHECK(ab.cost == Approx(ba.cost).epsilon(1e-12));
        CHECK(ab.cost == Approx(mirrored.cost).epsilon(1e-12));
    }
}

TEST_CASE("Dijkstra reports statuses for off-map and blocked ends and never loops") {
    Costmap2D map(30, 30, 0.1, Vec2(0.0, 0.0));
    // A closed lethal ring around cell (20, 20).
    for (unsigned i = 17; i <= 23; ++i) {
        map.set_cost(i, 17, costmap::cost::lethal);
        map.set_cost(i, 23, costmap::cost::lethal);
        map.set_cost(17, i, costmap::cost::lethal);
        map.set_cost(23, i, costmap::cost::lethal);
    }
    map.set_cost(5, 5, costmap::cost::inscribed);
    DijkstraPlanner planner;
    const Pose2 start = centre_pose(map, 2, 2);
    PlanResult r = planner.plan(map, start, centre_pose(map, 20, 20));
    CHECK(r.status == PlanStatus::no_path);
    CHECK(r.path.empty());
    CHECK(r.expanded == 30 * 30 - 24 - 25 - 1);  // the whole outside (less the inscribed cell), once each
    CHECK(planner.potential(20, 20) == kInf);
    CHECK(planner.potential(29, 29) < kInf);
    CHECK(planner.plan(map, Pose2(-0.01, 1.0, 0.0), start).status == PlanStatus::start_off_map);
    CHECK(planner.plan(map, start, Pose2(3.0, 1.0, 0.0)).status == PlanStatus::goal_off_map);
    CHECK(planner.plan(map, centre_pose(map, 5, 5), start).status == PlanStatus::start_in_obstacle);
    CHECK(planner.plan(map, start, centre_pose(map, 5, 5)).status == PlanStatus::goal_in_obstacle);
    CHECK(planner.plan(map, start, centre_pose(map, 17, 20)).status == PlanStatus::goal_in_obstacle);
    CHECK(planner.plan(Costmap2D(), start, start).status == PlanStatus::invalid_input);
    // Unknown cells follow allow_unknown.
    map.set_cost(10, 10, costmap::cost::unknown);
    CHECK(planner.plan(map, start, centre_pose(map, 10, 10)).status == PlanStatus::ok);
    DijkstraParams strict;
    strict.allow_unknown = false;
    planner.set_params(strict);
    CHECK(planner.plan(map, start, centre_pose(map, 10, 10)).status == PlanStatus::goal_in_obstacle);
    CHECK(to_string(PlanStatus::no_path) == "no_path");
    CHECK(to_string(PlanStatus::goal_in_obstacle) == "goal_in_obstacle");
}

TEST_CASE("Dijkstra throws on NaN poses and invalid parameters") {
    Costmap2D map(10, 10, 0.1, Vec2(0.0, 0.0));
    DijkstraPlanner planner;
    const Pose2 ok(0.5, 0.5, 0.0);
    CHECK_THROWS_AS(planner.plan(map, Pose2(NAN, 0.5, 0.0), ok), Error);
    CHECK_THROWS_AS(planner.plan(map, ok, Pose2(0.5, 0.5, std::numeric_limits<double>::infinity())), Error);
    CHECK_THROWS_WITH(planner.plan(map, ok, Pose2(0.5, NAN, 0.0)), Catch::Contains("y"));
    DijkstraParams p;
    p.neutral_cost = 0.0;
    CHECK_THROWS_WITH(DijkstraPlanner(p), Catch::Contains("DijkstraParams") && Catch::Contains("neutral_cost"));
    p = {};
    p.cost_factor = -1.0;
    CHECK_THROWS_WITH(planner.set_params(p), Catch::Contains("cost_factor"));
    CHECK(planner.params().cost_factor == 0.8);  // unchanged after a rejected update
    p = {};
    p.tolerance_m = NAN;
    CHECK_THROWS_AS(p.validate(), Error);
    p = {};
    p.pose_spacing_cells = -0.5;
    CHECK_THROWS_AS(p.validate(), Error);
    p = {};
    p.unknown_cost = 0.0;
    CHECK_THROWS_AS(p.validate(), Error);
    p = {};
    p.smoothing_cost_tolerance = -0.1;
    CHECK_THROWS_AS(p.validate(), Error);
}

TEST_CASE("Dijkstra goal tolerance picks the nearest reachable cell") {
    Costmap2D map(40, 40, 0.1, Vec2(0.0, 0.0));
    // A lethal 5x5 block centred on (20, 20), and a ring enclosing (32, 32).
    for (unsigned y = 18; y <= 22; ++y)
        for (unsigned x = 18; x <= 22; ++x) map.set_cost(x, y, costmap::cost::lethal);
    for (unsigned i = 29; i <= 35; ++i) {
        map.set_cost(i, 29, costmap::cost::lethal);
        map.set_cost(i, 35, costmap::cost::lethal);
        map.set_cost(29, i, costmap::cost::lethal);
        map.set_cost(35, i, costmap::cost::lethal);
    }
    const Pose2 start = centre_pose(map, 2, 2);
    DijkstraParams p;
    DijkstraPlanner planner(p);
    const Pose2 in_block(map.map_to_world(21, 20) + Vec2(0.02, 0.0), 0.0);  // 0.18 m from the free cell (23, 20)
    CHECK(planner.plan(map, start, in_block).status == PlanStatus::goal_in_obstacle);
    p.tolerance_m = 0.15;
    planner.set_params(p);
    CHECK(planner.plan(map, start, in_block).status == PlanStatus::goal_in_obstacle);  // nothing within 0.15 m
    p.tolerance_m = 0.35;
    planner.set_params(p);
    PlanResult r = planner.plan(map, start, in_block);
    REQUIRE(r.status == PlanStatus::ok);
    // Brute force: the nearest traversable cell centre within tolerance.
    double best = kInf;
    for (unsigned y = 0; y < 40; ++y)
        for (unsigned x = 0; x < 40; ++x)
            if (map.cost(x, y) == 0) best = std::min(best, (map.map_to_world(x, y) - in_block.position).norm());
    CHECK((map.map_to_world(r.end_cell.x, r.end_cell.y) - in_block.position).norm() == Approx(best));
    CHECK(r.end_cell.x == 23);
    CHECK(r.end_cell.y == 20);
    CHECK((r.path.poses.back().position - map.map_to_world(23, 20)).norm() < 1e-12);
    // A free but unreachable goal inside the ring: the nearest reachable cell outside within tolerance.
    p.tolerance_m = 0.35;
    planner.set_params(p);
    r = planner.plan(map, start, centre_pose(map, 32, 32));
    CHECK(r.status == PlanStatus::no_path);  // the nearest outside cell, (28, 32), is 0.4 m away
    p.tolerance_m = 0.25;
    planner.set_params(p);
    r = planner.plan(map, start, centre_pose(map, 30, 31));
    REQUIRE(r.status == PlanStatus::ok);
    CHECK(r.end_cell.x == 28);
    CHECK(r.end_cell.y == 31);
    // A reachable goal ignores the tolerance.
    r = planner.plan(map, start, centre_pose(map, 10, 30));
    REQUIRE(r.status == PlanStatus::ok);
    CHECK(r.end_cell == costmap::Cell{10, 30});
}

TEST_CASE("Dijkstra reuses its buffers and result storage between plans") {
    std::mt19937 rng(3);
    const Costmap2D map = random_map(rng, 40, 40);
    Costmap2D open(40, 40, 0.05, map.origin());
    DijkstraPlanner planner;
    PlanResult r;
    planner.plan(open, centre_pose(open, 1, 1), centre_pose(open, 38, 30), r);
    REQUIRE(r.status == PlanStatus::ok);
    const auto* storage = r.path.poses.data();
    const double first_cost = r.cost;
    planner.plan(open, centre_pose(open, 1, 1), centre_pose(open, 38, 30), r);
    CHECK(r.cost == first_cost);
    CHECK(r.path.poses.data() == storage);
    planner.plan(map, centre_pose(map, 0, 0), centre_pose(map, 39, 39), r);  // any outcome
    storage = r.path.poses.data();
    planner.plan(open, centre_pose(open, 1, 1), centre_pose(open, 38, 30), r);
    CHECK(r.cost == first_cost);
    CHECK(r.path.poses.data() == storage);
    // A different map size after a plan: potentials follow the new map.
    Costmap2D small(5, 5, 0.05, Vec2(0.0, 0.0));
    planner.plan(small, centre_pose(small, 0, 0), centre_pose(small, 4, 4), r);
    CHECK(r.status == PlanStatus::ok);
    CHECK(planner.potential(4, 4) == Approx(4 * std::sqrt(2.0) * 50.0));
    CHECK(planner.potential(5, 0) == kInf);
}
