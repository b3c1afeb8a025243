// Walkers' predicted lanes in the global plan: the space-time projection against hand-computed cells, the
// keep-side band for oncoming walkers only.
#include <catch2/catch.hpp>

#include "emonav/costmap/cost_values.hpp"
#include "emonav/nav/walker_lanes.hpp"

using namespace emonav;
using core::Vec2;
using nav::WalkerLane;

namespace {

nav::PredictionParams prediction() {
    nav::PredictionParams p;
    p.plan_horizon = 4.0;
    p.arrival_slack = 1.0;
    p.speed_error = 0.0;
    p.growth = 0.0;
    return p;
}

WalkerLane crossing() {
    // Crossing the robot's line y = 0 at x = 3, from y = -2 upwards at 1 m/s; zone 0.5 m.
    WalkerLane w;
    w.position = Vec2(3.0, -2.0);
    w.velocity = Vec2(0.0, 1.0);
    w.radius = 0.5;
    return w;
}

}  // namespace

TEST_CASE("a crossing walker's lane: in front of them is dear, behind them is free") {
    const auto p = prediction();
    const Vec2 robot(0.0, 0.0);
    const double speed = 1.0;  // the robot reaches (3, 0) at t = 3; the walker is there at t = 2
    // (3, 0): the walker is within 0.5 m during [1.5, 2.5]; the robot arrives at 3, minus the 1 s slack = 2:
    // the windows overlap, the cell is in the lane.
    CHECK(nav::in_walker_lane(Vec2(3.0, 0.0), crossing(), robot, speed, p));
    // (3, -1.5): the walker leaves it at t = 1; the robot arrives at 3.35 - 1 > 1: free (behind them).
    CHECK_FALSE(nav::in_walker_lane(Vec2(3.0, -1.5), crossing(), robot, speed, p));
    // (3, 1.5): the walker gets there at t = 3..4, the robot at 3.35 - 1: in the lane (in front of them).
    CHECK(nav::in_walker_lane(Vec2(3.0, 1.5), crossing(), robot, speed, p));
    // Beyond the horizon: the walker reaches (3, 3) after 4.5 s.
    CHECK_FALSE(nav::in_walker_lane(Vec2(3.0, 3.0), crossing(), robot, speed, p));
    // Off the lane sideways.
    CHECK_FALSE(nav::in_walker_lane(Vec2(3.6, 0.0), crossing(), robot, speed, p));
}

TEST_CASE("a standing walker's lane is their zone's disc, and speed error widens the time window") {
    auto p = prediction();
    WalkerLane still = crossing();
    still.velocity = Vec2::Zero();
    CHECK(nav::in_walker_lane(Vec2(3.0, -1.6), still, Vec2(0.0, 0.0), 1.0, p));
    CHECK_FALSE(nav::in_walker_lane(Vec2(3.0, -1.4), still, Vec2(0.0, 0.0), 1.0, p));
    // (3, 1.5) at the edge of the horizon for a faster robot: the walker arrives at 3.0, the robot at
    // 1.68 - 1 s slack: in. Beyond the horizon: (3, 2.6) reached at 4.1 s.
    CHECK_FALSE(nav::in_walker_lane(Vec2(3.0, 2.6), crossing(), Vec2(0.0, 0.0), 2.0, p));
    p.speed_error = 0.2;  // up to 1.2 m/s: there at 4.1 / 1.2 = 3.4 s
    CHECK(nav::in_walker_lane(Vec2(3.0, 2.6), crossing(), Vec2(0.0, 0.0), 2.0, p));
}

TEST_CASE("draw_walker_lane writes the lane and the wrong side of an oncoming walker, never over obstacles") {
    costmap::Costmap2D map(200, 80, 0.05, Vec2(0.0, -2.0));  // 10 x 4 m
    map.set_cost(100, 40, costmap::cost::lethal);
    nav::MannersParams manners;
    manners.keep_side = nav::Side::right;
    manners.side_cost = 120.0;
    // 4 m ahead of a robot at 1 m/s: at (3, 0) the walker is within 1 m during [1, 3] s, the robot arrives
    // at 2 s (1 s with the slack).
    WalkerLane oncoming;
    oncoming.position = Vec2(5.0, 0.0);
    oncoming.velocity = Vec2(-1.0, 0.0);
    oncoming.radius = 1.0;
    nav::draw_walker_lane(map, oncoming, Vec2(1.0, 0.0), Vec2(1.0, 0.0), 1.0, prediction(), manners);
    costmap::Cell c;
    REQUIRE(map.world_to_map(Vec2(3.0, 0.0), c));
    CHECK(map.cost(c.x, c.y) == nav::kLaneCost);
    CHECK(map.cost(100, 40) == costmap::cost::lethal);
    // The walker walks towards -x: their right is +y. Keeping right, the robot passes at -y: +y is dear.
    REQUIRE(map.world_to_map(Vec2(3.0, 1.5), c));
    CHECK(map.cost(c.x, c.y) == 120);
    REQUIRE(map.world_to_map(Vec2(3.0, -1.5), c));
    CHECK(map.cost(c.x, c.y) == 0);

    // A crossing walker gets no side band.
    costmap::Costmap2D other(200, 80, 0.05, Vec2(0.0, -2.0));
    WalkerLane cross = oncoming;
    cross.position = Vec2(3.0, -1.5);
    cross.velocity = Vec2(0.0, 1.0);
    nav::draw_walker_lane(other, cross, Vec2(1.0, 0.0), Vec2(1.0, 0.0), 1.0, prediction(), manners);
    bool any_lane = false;
    for (unsigned y = 0; y < other.size_y(); ++y)
        for (unsigned x = 0; x < other.size_x(); ++x) {
            CHECK((other.cost(x, y) == 0 || other.cost(x, y) == nav::kLaneCost));
            any_lane = any_lane || other.cost(x, y) == nav::kLaneCost;
        }
    CHECK(any_lane);
}
