#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "emonav/costmap.hpp"

using namespace emonav::costmap;
using emonav::core::Vec2;

TEST_CASE("Costmap2D world <-> map conversions") {
    Costmap2D map(100, 50, 0.05, Vec2(-1.0, 2.0));
    Cell c;
    REQUIRE(map.world_to_map(Vec2(-1.0, 2.0), c));
    CHECK(c == Cell{0, 0});
    REQUIRE(map.world_to_map(Vec2(-1.0 + 0.05 * 10.5, 2.0 + 0.05 * 3.2), c));
    CHECK(c == Cell{10, 3});
    const Vec2 centre = map.map_to_world(10, 3);
    CHECK(centre.x() == Approx(-1.0 + 0.525));
    CHECK(centre.y() == Approx(2.0 + 0.175));
    // Off the map: a status, never wrapping or clamping.
    c = Cell{7, 7};
    CHECK_FALSE(map.world_to_map(Vec2(-1.001, 2.1), c));
    CHECK_FALSE(map.world_to_map(Vec2(4.0, 2.1), c));  // x = 5 m past origin, map is 5 m wide
    CHECK_FALSE(map.world_to_map(Vec2(0.0, 4.5), c));
    CHECK_FALSE(map.world_to_map(Vec2(NAN, 2.5), c));
    CHECK(c == Cell{7, 7});
}

TEST_CASE("Costmap2D rejects bad geometry") {
    CHECK_THROWS_WITH(Costmap2D(10, 10, -0.05, Vec2(0, 0)), Catch::Contains("resolution"));
    CHECK_THROWS_WITH(Costmap2D(10, 10, 0.0, Vec2(0, 0)), Catch::Contains("resolution"));
    CHECK_THROWS_WITH(Costmap2D(10, 10, 0.05, Vec2(NAN, 0)), Catch::Contains("origin.x"));
    CHECK_THROWS_AS(Costmap2D(100000, 100000, 0.05, Vec2(0, 0)), emonav::Error);
}

TEST_CASE("Costmap2D windows clip fill and copy") {
    Costmap2D map(20, 10, 0.1, Vec2(0, 0));
    const CellWindow w = map.window_of(Vec2(0.25, 0.25), Vec2(0.55, 0.35));
    CHECK(w == CellWindow{2, 2, 6, 4});
    CHECK(map.window_of(Vec2(-5, -5), Vec2(-4, -4)).empty());
    CHECK(map.clip(CellWindow{-3, -3, 100, 100}) == map.full_window());
    map.fill(w, cost::lethal);
    int lethal = 0;
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) lethal += map.cost(x, y) == cost::lethal;
    CHECK(lethal == 8);
    const Costmap2D part = map.copy_window(CellWindow{1, 1, 7, 5});
    CHECK(part.size_x() == 6);
    CHECK(part.size_y() == 4);
    CHECK(part.origin().x() == Approx(0.1));
    CHECK(part.cost(1, 1) == cost::lethal);
    CHECK(part.cost(0, 0) == cost::free_space);
}

TEST_CASE("Costmap2D::shift_origin keeps world-fixed content world-fixed") {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> shift(-12, 12);
    for (int trial = 0; trial < 100; ++trial) {
        Costmap2D map(30, 20, 0.1, Vec2(1.0, -1.0));
        std::uniform_int_distribution<int> value(0, 254);
        for (unsigned y = 0; y < 20; ++y)
            for (unsigned x = 0; x < 30; ++x) map.set_cost(x, y, static_cast<std::uint8_t>(value(rng)));
        const Costmap2D before = map;
        const int dx = shift(rng), dy = shift(rng);
        const auto applied = map.shift_origin(map.origin() + Vec2(dx * 0.1 + 0.01, dy * 0.1 - 0.02), cost::unknown);
        CHECK(applied.first == dx);
        CHECK(applied.second == dy);
        for (unsigned y = 0; y < 20; ++y)
            for (unsigned x = 0; x < 30; ++x) {
                const Vec2 w = map.map_to_world(x, y);
                Cell old;
                if (before.world_to_map(w, old)) CHECK(map.cost(x, y) == before.cost(old.x, old.y));
                else CHECK(map.cost(x, y) == cost::unknown);
            }
    }
}
