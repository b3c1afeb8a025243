#include <catch2/catch.hpp>

#include "emonav/costmap/occupancy_grid.hpp"

using namespace emonav::costmap;

TEST_CASE("cost_to_published_occupancy follows the costmap_2d publisher table") {
    CHECK(cost_to_published_occupancy(0) == 0);
    CHECK(cost_to_published_occupancy(1) == 1);
    CHECK(cost_to_published_occupancy(252) == 98);
    CHECK(cost_to_published_occupancy(253) == 99);
    CHECK(cost_to_published_occupancy(254) == 100);
    CHECK(cost_to_published_occupancy(255) == -1);
    // Monotone over the graded band.
    for (int c = 1; c < 252; ++c)
        CHECK(cost_to_published_occupancy(static_cast<std::uint8_t>(c)) <=
              cost_to_published_occupancy(static_cast<std::uint8_t>(c + 1)));
}

TEST_CASE("published_occupancy_to_cost reads grids as the static layer does") {
    CHECK(published_occupancy_to_cost(-1) == cost::unknown);
    CHECK(published_occupancy_to_cost(-1, true, false) == cost::free_space);
    CHECK(published_occupancy_to_cost(100) == cost::lethal);
    CHECK(published_occupancy_to_cost(99) == cost::free_space);
    CHECK(published_occupancy_to_cost(50, false) == 127);
    CHECK(published_occupancy_to_cost(-7) == cost::unknown);
    // Round trip of the four special values.
    for (std::uint8_t c : {cost::free_space, cost::lethal, cost::unknown})
        CHECK(published_occupancy_to_cost(cost_to_published_occupancy(c)) == c);
}

TEST_CASE("to_occupancy_grid converts a whole map in row-major order") {
    Costmap2D map(3, 2, 0.1, emonav::core::Vec2(0, 0));
    map.set_cost(2, 1, cost::lethal);
    map.set_cost(0, 1, cost::unknown);
    std::vector<std::int8_t> out;
    to_occupancy_grid(map, out);
    REQUIRE(out.size() == 6);
    CHECK(out[5] == 100);
    CHECK(out[3] == -1);
    CHECK(out[0] == 0);
}
