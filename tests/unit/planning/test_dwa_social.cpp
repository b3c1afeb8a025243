#include <catch2/catch.hpp>

#include <cmath>

#include "dwa_test_world.hpp"

using namespace dwa_test;
using emonav::planning::DwaPlanner;
using emonav::planning::DwaResult;
using emonav::planning::DwaStatus;

namespace {

emonav::planning::Path straight(double x0, double x1, double y) {
    emonav::planning::Path p;
    for (double x = x0; x <= x1 + 1e-9; x += 0.05) p.poses.emplace_back(x, y, 0.0);
    return p;
}

struct Pass {
    bool reached = false;
    double min_distance = 1e9;  // robot centre to the person [m]
};

// The robot drives a straight global path (the global plan did not see the person) past a person
// standing 0.4 m beside it; the local costmap holds the person's zone.
Pass pass_person(double radius) {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    const Vec2 person(0.0, 0.4);
    paint_zone(map, person, radius);
    const auto path = straight(-3.8, 3.8, 0.0);
    DwaPlanner planner;
    const RunLog log = drive(planner, path, map, Pose2(-3.8, 0.0, 0.0), 1500);
    Pass out;
    out.reached = log.reached;
    for (const Pose2& q : log.poses) out.min_distance = std::min(out.min_distance, (q.position - person).norm());
    return out;
}

}  // namespace

TEST_CASE("DWA keeps a person's personal radius and the clearance grows happy to neutral to angry") {
    // Paper radii: happy 0.5 m, neutral 1.0 m, angry 1.5 m.
    const Pass happy = pass_person(0.5);
    const Pass neutral = pass_person(1.0);
    const Pass angry = pass_person(1.5);
    CHECK(happy.reached);
    CHECK(neutral.reached);
    CHECK(angry.reached);
    // The zone is painted on cells whose centre lies within the radius and the planner keeps the robot's
    // cell out of it: the centre stays outside the radius less half a cell diagonal (0.035 m).
    const double slack = 0.05 * std::sqrt(0.5);
    CHECK(happy.min_distance >= 0.5 - slack);
    CHECK(neutral.min_distance >= 1.0 - slack);
    CHECK(angry.min_distance >= 1.5 - slack);
    CHECK(happy.min_distance < neutral.min_distance);
    CHECK(neutral.min_distance < angry.min_distance);
}

TEST_CASE("DWA escapes when a walker's zone already covers the robot") {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    const Vec2 person(0.4, 0.2);  // came within 0.45 m: the robot stands deep inside the 1.0 m zone
    paint_zone(map, person, 1.0);
    const auto path = straight(0.0, 4.0, 0.0);
    DwaPlanner planner;
    Pose2 pose(0.0, 0.0, 0.0);
    Twist2 v;
    DwaResult r;
    int escaping = 0, cycles_inside = 0;
    bool left = false;
    double last_distance = (pose.position - person).norm();
    double last_escape = 0.0;
    for (int i = 0; i < 200 && !left; ++i) {
        planner.compute({pose, v}, path, map, r);
        INFO("cycle " << i << " status " << emonav::planning::to_string(r.status));
        REQUIRE(r.status == DwaStatus::escaping);
        ++escaping;
        CHECK(r.cmd.speed() + std::abs(r.cmd.wz) > 0.0);  // never freezes
        CHECK(r.chosen.scores.escape > 0.0);
        INFO("escape " << r.chosen.scores.escape << " cmd " << r.cmd.vx << " " << r.cmd.vy << " " << r.cmd.wz);
        // Time to leave: exact within the horizon, else horizon + remaining depth at top speed.
        CHECK(r.chosen.scores.escape <= planner.params().sim_time + 1.0 / planner.params().max_vel_trans);
        pose = emonav::core::integrate(pose, r.cmd, 0.1);
        v = r.cmd;
        const double d = (pose.position - person).norm();
        // Moving out, not deeper in (the base cannot reverse, so it first slides sideways: allow a few
        // millimetres of swing), and the estimated time to leave keeps falling (within grid effects).
        CHECK(d >= last_distance - 0.01);
        if (i > 0) CHECK(r.chosen.scores.escape <= last_escape + 0.15);
        last_escape = r.chosen.scores.escape;
        last_distance = d;
        emonav::costmap::Cell c;
        REQUIRE(map.world_to_map(pose.position, c));
        left = map.cost(c.x, c.y) < 253;
        ++cycles_inside;
    }
    CHECK(left);
    CHECK(escaping >= 3);
    CHECK(cycles_inside <= 60);
    // Out of the zone, normal operation resumes.
    planner.compute({pose, v}, path, map, r);
    CHECK(r.status == DwaStatus::ok);
}
