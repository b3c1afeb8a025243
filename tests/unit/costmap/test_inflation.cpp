#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "emonav/costmap.hpp"

using namespace emonav::costmap;
using emonav::core::Vec2;

namespace {

/// A random grid: lethal cells with probability p_lethal, unknown with p_unknown, otherwise a random
/// graded cost below 253 (or free).
Costmap2D random_grid(std::mt19937& rng, unsigned w, unsigned h, double p_lethal, double p_unknown, double res = 0.05) {
    Costmap2D map(w, h, res, Vec2(-1.0, 0.5));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (unsigned y = 0; y < h; ++y)
        for (unsigned x = 0; x < w; ++x) {
            const double r = u(rng);
            std::uint8_t c = cost::free_space;
            if (r < p_lethal) c = cost::lethal;
            else if (r < p_lethal + p_unknown) c = cost::unknown;
            else if (u(rng) < 0.2) c = static_cast<std::uint8_t>(rng() % 253);
            map.set_cost(x, y, c);
        }
    return map;
}

/// Squared distance to the nearest site by brute force, or -1 when there is none.
long brute_d2(const Costmap2D& map, unsigned cx, unsigned cy, bool unknown_is_site) {
    long best = -1;
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) {
            const std::uint8_t c = map.cost(x, y);
            if (c != cost::lethal && !(unknown_is_site && c == cost::unknown)) continue;
            const long dx = static_cast<long>(x) - cx, dy = static_cast<long>(y) - cy;
            const long d2 = dx * dx + dy * dy;
            if (best < 0 || d2 < best) best = d2;
        }
    return best;
}

/// The exact-distance definition of costmap_2d inflation, cell by cell.
Costmap2D brute_inflate(const Costmap2D& in, const InflationParams& p, double inscribed) {
    Costmap2D out = in;
    for (unsigned y = 0; y < in.size_y(); ++y)
        for (unsigned x = 0; x < in.size_x(); ++x) {
            const long d2 = brute_d2(in, x, y, p.inflate_around_unknown);
            if (d2 <= 0) continue;  // no obstacle, or the cell is one
            const double d = std::sqrt(static_cast<double>(d2)) * in.resolution();
            if (d > p.inflation_radius + 1e-9) continue;
            const std::uint8_t c = inflation_cost(d, inscribed, p.cost_scaling_factor);
            const std::uint8_t old = in.cost(x, y);
            if (old == cost::unknown) {
                if (p.inflate_unknown ? c > 0 : c >= cost::inscribed) out.set_cost(x, y, c);
            } else {
                out.set_cost(x, y, std::max(old, c));
            }
        }
    return out;
}

bool same_cells(const Costmap2D& a, const Costmap2D& b) {
    return a.cell_count() == b.cell_count() && std::equal(a.data(), a.data() + a.cell_count(), b.data());
}

}  // namespace

TEST_CASE("inflation_cost matches the costmap_2d reference tables") {
    const double pi = 3.14159265358979323846;
    // ROS 1 defaults: cost_scaling_factor 10, robot_radius 0.46 as a 16-gon, resolution 0.05.
    const double ros_inscribed = 0.46 * std::cos(pi / 16);
    const int ros[] = {254, 253, 253, 253, 253, 253, 253, 253, 253, 253, 154, 93};
    for (int d = 0; d < 12; ++d) CHECK(inflation_cost(d * 0.05, ros_inscribed, 10.0) == ros[d]);
    // Nav2 bringup: cost_scaling_factor 3, robot_radius 0.22.
    const double nav2_inscribed = 0.22 * std::cos(pi / 16);
    const int nav2[] = {254, 253, 253, 253, 253, 227, 195, 168, 145, 124, 107, 92};
    for (int d = 0; d < 12; ++d) CHECK(inflation_cost(d * 0.05, nav2_inscribed, 3.0) == nav2[d]);
}

TEST_CASE("distance transform equals brute force on random grids") {
    std::mt19937 rng(5);
    DistanceTransform edt;
    std::vector<std::uint32_t> d2;
    std::vector<float> metres;
    for (int trial = 0; trial < 60; ++trial) {
        const unsigned w = 1 + rng() % 40, h = 1 + rng() % 40;
        const double density = trial % 10 == 0 ? 0.0 : (trial % 10 == 1 ? 1.0 : 0.002 * (rng() % 200));
        const Costmap2D map = random_grid(rng, w, h, density, 0.05);
        const bool with_unknown = trial % 2 == 0;
        ObstacleCells cells;
        cells.unknown = with_unknown;
        edt.squared(map, d2, cells);
        edt.metres(map, metres, cells);
        REQUIRE(d2.size() == map.cell_count());
        for (unsigned y = 0; y < h; ++y)
            for (unsigned x = 0; x < w; ++x) {
                const long expect = brute_d2(map, x, y, with_unknown);
                const std::size_t i = map.index(x, y);
                if (expect < 0) {
                    CHECK(d2[i] == kNoObstacle);
                    CHECK(std::isinf(metres[i]));
                } else {
                    CHECK(d2[i] == static_cast<std::uint32_t>(expect));
                    CHECK(metres[i] == Approx(std::sqrt(static_cast<double>(expect)) * map.resolution()));
                }
            }
    }
    // One-shot forms and the obstacle threshold.
    Costmap2D map(5, 1, 1.0, Vec2(0, 0));
    map.set_cost(0, 0, 200);
    map.set_cost(4, 0, cost::lethal);
    ObstacleCells graded;
    graded.min_cost = 200;
    squared_distance_transform(map, d2, graded);
    CHECK(d2 == std::vector<std::uint32_t>{0, 1, 4, 1, 0});
    distance_transform(map, metres);
    CHECK(metres[0] == Approx(4.0));
}

TEST_CASE("inflate equals the exact-distance definition on random grids") {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 80; ++trial) {
        const unsigned w = 1 + rng() % 48, h = 1 + rng() % 48;
        const double res = 0.02 + 0.01 * (rng() % 9);
        const Costmap2D map = random_grid(rng, w, h, 0.001 * (rng() % 80), 0.001 * (rng() % 100), res);
        InflationParams p;
        p.inflation_radius = 0.05 * (rng() % 14);
        p.cost_scaling_factor = 0.5 * (rng() % 30);
        p.inflate_unknown = rng() % 2 == 0;
        p.inflate_around_unknown = rng() % 3 == 0;
        const double inscribed = 0.03 * (rng() % 12);
        Costmap2D ours = map;
        inflate(ours, p, inscribed);
        const Costmap2D expect = brute_inflate(map, p, inscribed);
        INFO("trial " << trial << " " << w << "x" << h << " res " << res << " radius " << p.inflation_radius);
        REQUIRE(same_cells(ours, expect));
    }
}

TEST_CASE("inflating a window equals the full inflation inside it and touches nothing outside") {
    std::mt19937 rng(9);
    Inflator inflator(InflationParams{}, 0.3);
    for (int trial = 0; trial < 40; ++trial) {
        const Costmap2D map = random_grid(rng, 60, 45, 0.01, 0.02);
        Costmap2D full = map;
        inflator.inflate(full);
        const int x0 = static_cast<int>(rng() % 70) - 5, y0 = static_cast<int>(rng() % 50) - 5;
        const CellWindow window{x0, y0, x0 + static_cast<int>(rng() % 40), y0 + static_cast<int>(rng() % 30)};
        Costmap2D part = map;
        inflator.inflate(part, window);
        const CellWindow clipped = map.clip(window);
        for (unsigned y = 0; y < map.size_y(); ++y)
            for (unsigned x = 0; x < map.size_x(); ++x) {
                const bool inside = clipped.contains(static_cast<int>(x), static_cast<int>(y));
                REQUIRE(part.cost(x, y) == (inside ? full.cost(x, y) : map.cost(x, y)));
            }
    }
}

TEST_CASE("inflation of a single obstacle follows the radial profile") {
    Costmap2D map(41, 41, 0.05, Vec2(0, 0));
    map.set_cost(20, 20, cost::lethal);
    InflationParams p;  // 0.55 m, factor 10
    inflate(map, p, 0.3);
    CHECK(map.cost(20, 20) == cost::lethal);
    CHECK(map.cost(25, 20) == cost::inscribed);  // 0.25 m: within the inscribed radius
    CHECK(map.cost(26, 20) == inflation_cost(6 * 0.05, 0.3, 10.0));
    CHECK(map.cost(27, 20) == inflation_cost(0.35, 0.3, 10.0));
    CHECK(map.cost(31, 20) == inflation_cost(0.55, 0.3, 10.0));  // exactly at the radius: inflated
    CHECK(map.cost(32, 20) == cost::free_space);                 // beyond it: untouched
    CHECK(map.cost(20 + 7, 20 + 7) == inflation_cost(std::sqrt(98.0) * 0.05, 0.3, 10.0));
    CHECK(map.cost(20 + 8, 20 + 8) == cost::free_space);  // 0.566 m
}

TEST_CASE("InflationLayer bounds: whole map first then grown by the radius") {
    Costmap2D master(100, 80, 0.05, Vec2(-1.0, -2.0));
    InflationLayer layer;
    CHECK(layer.inscribed_radius() == Approx(0.30));  // Pepper's circle
    layer.match_size(master);
    WorldBounds b;
    layer.update_bounds({}, b);
    CHECK(b.min_x == Approx(-1.0));
    CHECK(b.max_x == Approx(4.0));
    CHECK(b.max_y == Approx(2.0));
    WorldBounds empty;
    layer.update_bounds({}, empty);
    CHECK(empty.empty());
    WorldBounds box;
    box.expand(1.0, 1.0);
    box.expand(1.5, 1.2);
    const WorldBounds before = box;
    layer.update_bounds({}, box);
    CHECK(box.contains(before));
    CHECK(box.min_x == Approx(1.0 - 0.55));
    CHECK(box.max_y == Approx(1.2 + 0.55));
    // A parameter change asks for the whole map again.
    InflationParams p;
    p.inflation_radius = 0.8;
    layer.set_parameters(p, emonav::core::Footprint::circle(0.25));
    WorldBounds again;
    again.expand(0.0, 0.0);
    layer.update_bounds({}, again);
    CHECK(again.min_x == Approx(-1.0));
    CHECK(layer.inscribed_radius() == Approx(0.25));
}

TEST_CASE("InflationParams validate names the field") {
    InflationParams p;
    p.inflation_radius = -1.0;
    CHECK_THROWS_WITH(p.validate(), Catch::Contains("inflation_radius"));
    p = InflationParams{};
    p.cost_scaling_factor = NAN;
    CHECK_THROWS_WITH(p.validate(), Catch::Contains("cost_scaling_factor"));
    CHECK_THROWS_WITH(Inflator(InflationParams{}, -0.1), Catch::Contains("inscribed_radius"));
    InflationParams huge;
    huge.inflation_radius = 100.0;
    Costmap2D fine(10, 10, 0.001, Vec2(0, 0));
    CHECK_THROWS_WITH(inflate(fine, huge, 0.1), Catch::Contains("inflation_radius"));
}

TEST_CASE("inflate with a radius of many cells uses the envelope path and stays exact") {
    std::mt19937 rng(13);
    for (int trial = 0; trial < 6; ++trial) {
        const Costmap2D map = random_grid(rng, 70, 55, 0.003, 0.01, 0.02);
        InflationParams p;
        p.inflation_radius = 0.7 + 0.1 * trial;  // 35..60 cells: above detail::kSmallCap
        p.cost_scaling_factor = 3.0;
        p.inflate_around_unknown = trial % 2 == 1;
        Costmap2D ours = map;
        inflate(ours, p, 0.2);
        REQUIRE(same_cells(ours, brute_inflate(map, p, 0.2)));
    }
}
