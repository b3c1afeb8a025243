#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include "dwa_test_world.hpp"

using namespace dwa_test;
using emonav::planning::DwaPlanner;
using emonav::planning::DwaRejection;
using emonav::planning::DwaResult;
using emonav::planning::DwaStatus;

namespace {

emonav::planning::Path straight(double x0, double x1, double y) {
    emonav::planning::Path p;
    for (double x = x0; x <= x1 + 1e-9; x += 0.05) p.poses.emplace_back(x, y, 0.0);
    return p;
}

std::string message_of(DwaPlanner& planner, const emonav::planning::DwaState& s, const emonav::planning::Path& path,
                       const Costmap2D& map, DwaResult& out) {
    try {
        planner.compute(s, path, map, out);
    } catch (const emonav::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("DWA reports no_valid_trajectory and brakes when every sample collides") {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    map.fill(map.window_of(Vec2(0.7, -5.0), Vec2(0.8, 5.0)), 254);  // a wall 0.7 m ahead
    const auto path = straight(0.0, 3.0, 0.0);
    DwaPlanner planner;
    // At 0.5 m/s the window cannot stop the robot before the wall within sim_time.
    const DwaResult& r = planner.compute({Pose2(0.0, 0.0, 0.0), Twist2{0.5, 0.0, 0.0}}, path, map);
    CHECK(r.status == DwaStatus::no_valid_trajectory);
    CHECK_FALSE(r.chosen.present);
    CHECK(r.trajectory.poses.empty());
    REQUIRE(r.best_rejected.present);
    CHECK(r.best_rejected.rejection == DwaRejection::collision);
    CHECK(r.rejected == r.samples);
    // The command is the acceleration-limited stop, not a silent zero.
    CHECK(r.cmd.vx == Approx(0.5 - 0.055));
    CHECK(r.cmd.vy == 0.0);
    CHECK(r.cmd.wz == 0.0);
    CHECK(emonav::planning::to_string(r.status) == "no_valid_trajectory");
}

TEST_CASE("DWA exposes the best rejected trajectory next to the chosen one") {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    // A post right on the path ahead: the straight trajectories (the best partial scores) hit it.
    paint_disc(map, Vec2(1.0, 0.0), 0.1, 254);
    const auto path = straight(-1.0, 3.0, 0.0);
    DwaPlanner planner;
    const DwaResult& r = planner.compute({Pose2(0.0, 0.0, 0.0), Twist2{0.4, 0.0, 0.0}}, path, map);
    REQUIRE(r.status == DwaStatus::ok);
    REQUIRE(r.best_rejected.present);
    CHECK(r.best_rejected.rejection == DwaRejection::collision);
    // It scored better than the chosen one before its collision was found.
    CHECK(r.best_rejected.scores.total < r.chosen.scores.total);
    CHECK(r.rolled_out >= 2);
}

TEST_CASE("DWA statuses for an empty path a robot off the map and a blocked path") {
    Costmap2D map(100, 100, 0.05, Vec2(0.0, 0.0));
    DwaPlanner planner;
    DwaResult r;
    planner.compute({Pose2(1.0, 1.0, 0.0), Twist2{0.2, 0.0, 0.5}}, emonav::planning::Path{}, map, r);
    CHECK(r.status == DwaStatus::empty_path);
    CHECK(r.cmd.vx == Approx(0.145));
    CHECK(r.cmd.wz == Approx(0.2));
    planner.compute({Pose2(-1.0, 1.0, 0.0), Twist2{}}, straight(0.5, 2.0, 1.0), map, r);
    CHECK(r.status == DwaStatus::off_map);
    // The whole path lies inside an obstacle block.
    map.fill(map.window_of(Vec2(2.0, 0.0), Vec2(5.0, 5.0)), 254);
    planner.compute({Pose2(1.0, 1.0, 0.0), Twist2{}}, straight(2.5, 4.0, 1.0), map, r);
    CHECK(r.status == DwaStatus::path_blocked);
}

TEST_CASE("DWA rejects non-finite input with emonav::Error and leaves the result untouched") {
    Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    const auto path = straight(0.0, 2.0, 0.0);
    DwaPlanner planner;
    DwaResult r;
    planner.compute({Pose2(0.0, 0.0, 0.0), Twist2{}}, path, map, r);
    REQUIRE(r.status == DwaStatus::ok);
    const auto cmd = r.cmd;
    CHECK(message_of(planner, {Pose2(NAN, 0.0, 0.0), Twist2{}}, path, map, r).find("DwaState.pose: x") !=
          std::string::npos);
    CHECK(message_of(planner, {Pose2(0.0, 0.0, INFINITY), Twist2{}}, path, map, r).find("yaw") != std::string::npos);
    CHECK(message_of(planner, {Pose2(0.0, 0.0, 0.0), Twist2{0.1, NAN, 0.0}}, path, map, r)
              .find("DwaState.velocity: vy") != std::string::npos);
    auto bad = path;
    bad.poses[3].yaw = NAN;
    CHECK(message_of(planner, {Pose2(0.0, 0.0, 0.0), Twist2{}}, bad, map, r).find("Path: poses[3]") !=
          std::string::npos);
    CHECK(message_of(planner, {Pose2(0.0, 0.0, 0.0), Twist2{}}, path, Costmap2D(), r).find("empty") !=
          std::string::npos);
    CHECK(r.status == DwaStatus::ok);
    CHECK(r.cmd.vx == cmd.vx);
    CHECK(r.cmd.wz == cmd.wz);
}
