// Bodies overlapping at t = 0: analytic depths for every pair kind, and the refusal by the loader and by
// the World for scenarios built in code.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "emonav/costmap/cost_values.hpp"
#include "emonav/sim/initial_overlap.hpp"
#include "emonav/sim/world.hpp"

using namespace emonav;
using core::Vec2;

namespace {

sim::Scenario room() {
    sim::Scenario s;
    s.name = "room";
    s.bounds_min = Vec2(0, 0);
    s.bounds_max = Vec2(6, 4);
    s.robot_start = core::Pose2(1.0, 2.0, 0.0);
    s.goal = core::Pose2(5.0, 2.0, 0.0);
    return s;
}

sim::PersonSpec person(int id, double x, double y) {
    sim::PersonSpec p;
    p.id = id;
    p.start = core::Pose2(x, y, 0.0);
    return p;  // adult body radius 0.25 m
}

}  // namespace

TEST_CASE("initial overlap: a clear scenario has none") {
    sim::Scenario s = room();
    s.people = {person(1, 3.0, 3.0)};
    s.obstacles = {sim::Obstacle::box(Vec2(3.0, 1.0), Vec2(0.5, 0.5))};
    CHECK(sim::initial_overlaps(s, nullptr).empty());
    CHECK_NOTHROW(sim::require_no_initial_overlap(s));
    // Touching exactly (distance = sum of radii) is not an overlap.
    s.people = {person(1, 1.55, 2.0)};
    CHECK(sim::initial_overlaps(s, nullptr).empty());
}

TEST_CASE("initial overlap: depths of circle pairs, walls, obstacles and furniture") {
    sim::Scenario s = room();
    s.people = {person(1, 1.2, 2.0), person(2, 3.0, 0.1)};               // on the robot; across the bottom wall
    s.obstacles = {sim::Obstacle::box(Vec2(3.0, 0.2), Vec2(1.0, 0.4))};  // y 0 .. 0.4: person 2's centre 0.1 m inside
    sim::Furniture table;
    table.center = Vec2(1.0, 3.3);
    table.size = Vec2(1.2, 0.8);  // spans y 2.9 .. 3.7; the robot (r 0.30) reaches y 2.3
    s.furniture = {table};
    const auto found = sim::initial_overlaps(s, nullptr);
    REQUIRE(found.size() == 3);
    CHECK(found[0].first == "robot");
    CHECK(found[0].second == "people[0] (id 1)");
    CHECK(found[0].depth_m == Approx(0.30 + 0.25 - 0.2));
    CHECK(found[1].first == "people[1] (id 2)");
    CHECK(found[1].second == "the wall along world.bounds");
    CHECK(found[1].depth_m == Approx(0.25 - 0.1));
    CHECK(found[2].second == "world.obstacles[0]");
    CHECK(found[2].depth_m == Approx(0.25 + 0.1));
    // The table: move the robot up to y = 2.7 (0.2 m from the table's edge).
    sim::Scenario t = room();
    t.robot_start = core::Pose2(1.0, 2.7, 0.0);
    t.furniture = {table};
    const auto f = sim::initial_overlaps(t, nullptr);
    REQUIRE(f.size() == 1);
    CHECK(f[0].second == "world.furniture[0] (table)");
    CHECK(f[0].depth_m == Approx(0.1));
    // Without walls the bounds' edge is not a body.
    sim::Scenario open = room();
    open.walls = false;
    open.robot_start = core::Pose2(0.1, 2.0, 0.0);
    CHECK(sim::initial_overlaps(open, nullptr).empty());
}

TEST_CASE("initial overlap: polygons of either orientation, and the map's occupied cells") {
    sim::Scenario s = room();
    sim::Obstacle cw;
    cw.vertices = {Vec2(0.9, 1.8), Vec2(0.9, 2.2), Vec2(1.3, 2.2), Vec2(1.3, 1.8)};  // clockwise, around the robot
    s.obstacles = {cw};
    const auto found = sim::initial_overlaps(s, nullptr);
    REQUIRE(found.size() == 1);
    CHECK(found[0].depth_m == Approx(0.30 + 0.1));  // centre 0.1 m inside (nearest edge x = 0.9)
    // A map with one occupied 0.1 m cell at x 1.2 .. 1.3, y 2.0 .. 2.1: 0.2 m from the robot's centre.
    sim::Scenario m = room();
    costmap::Costmap2D map(60, 40, 0.1, Vec2(0.0, 0.0));
    map.set_cost(12, 20, costmap::cost::lethal);
    const auto cells = sim::initial_overlaps(m, &map);
    REQUIRE(cells.size() == 1);
    CHECK(cells[0].second == "the map's occupied cell (12, 20)");
    CHECK(cells[0].depth_m == Approx(0.1));
}

TEST_CASE("initial overlap: the error names the file, both bodies and the depth; the World refuses too") {
    sim::Scenario s = room();
    s.source = "crowded.yaml";
    s.people = {person(4, 1.0, 2.0), person(5, 1.1, 2.0)};
    try {
        sim::require_no_initial_overlap(s);
        FAIL("no throw");
    } catch (const Error& e) {
        const std::string msg = e.what();
        CHECK_THAT(msg, Catch::StartsWith("crowded.yaml: robot and people[0] (id 4) overlap by 0.550 m at t = 0"));
        CHECK_THAT(msg, Catch::Contains("(2 more overlaps)"));
    }
    CHECK_THROWS_WITH(sim::World(s), Catch::Contains("robot and people[0] (id 4)"));
}
