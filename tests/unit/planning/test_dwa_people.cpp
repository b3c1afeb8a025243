// The DWA with people checked in time (MovingZone): no chosen trajectory enters a predicted zone, a walker
// coming at the robot is yielded to, standing zones stay hard, the speed limit and its axis.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "dwa_test_world.hpp"
#include "emonav/planning/moving_zone.hpp"

using namespace dwa_test;
using emonav::planning::DwaPlanner;
using emonav::planning::DwaResult;
using emonav::planning::DwaState;
using emonav::planning::DwaStatus;
using emonav::planning::MovingZone;

namespace {

emonav::planning::Path straight(double x0, double x1, double y) {
    emonav::planning::Path p;
    for (double x = x0; x <= x1 + 1e-9; x += 0.05) p.poses.emplace_back(x, y, 0.0);
    return p;
}

Costmap2D open_map() { return Costmap2D(200, 200, 0.05, Vec2(-5.0, -5.0)); }

MovingZone zone(const Vec2& at, const Vec2& velocity, double radius) {
    MovingZone z;
    z.id = 7;
    z.position = at;
    z.velocity = velocity;
    z.radius = radius;
    z.contact_radius = std::min(0.5, radius);
    return z;
}

// The least clearance of the chosen trajectory to `z`, pose k taken at time k * dt.
double least_gap(const DwaResult& r, const MovingZone& z) {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < r.trajectory.poses.size(); ++k)
        least = std::min(least, z.gap(r.trajectory.poses[k].position, r.trajectory.dt * static_cast<double>(k)));
    return least;
}

}  // namespace

TEST_CASE("DWA: without people, the zone overload chooses what the plain one chooses") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    DwaPlanner a, b;
    DwaResult ra, rb;
    const DwaState s{Pose2(-3.0, 0.0, 0.0), Twist2{0.3, 0.0, 0.0}};
    a.compute(s, path, map, ra);
    b.compute(s, path, map, std::vector<MovingZone>{}, rb);
    CHECK(ra.status == rb.status);
    CHECK(ra.cmd.vx == rb.cmd.vx);
    CHECK(ra.cmd.vy == rb.cmd.vy);
    CHECK(ra.cmd.wz == rb.cmd.wz);
    CHECK(ra.chosen.scores.total == rb.chosen.scores.total);
}

TEST_CASE("DWA: no chosen trajectory enters a walker's predicted zone, at any of its poses' times") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    // A walker crossing the path 1.2 m ahead, from the right, at 1 m/s.
    const std::vector<MovingZone> people{zone(Vec2(0.0, -1.5), Vec2(0.0, 1.0), 0.8)};
    DwaPlanner planner;
    DwaResult r;
    for (double vx : {0.0, 0.25, 0.5}) {
        planner.reset();
        planner.compute({Pose2(-1.2, 0.0, 0.0), Twist2{vx, 0.0, 0.0}}, path, map, people, r);
        INFO("start vx " << vx << " status " << emonav::planning::to_string(r.status));
        REQUIRE(r.trajectory.poses.size() > 1);
        CHECK(r.zones_considered == 1);
        if (r.status == DwaStatus::ok) {
            CHECK(least_gap(r, people[0]) >= -planner.params().zone_tolerance);
        } else {
            // Too fast to keep out of the zone (0.5 m/s, 1.2 m away): it yields, outside the contact radius.
            REQUIRE(r.status == DwaStatus::yielding);
            const MovingZone& z = people[0];
            for (std::size_t k = 0; k < r.trajectory.poses.size(); ++k)
                CHECK((r.trajectory.poses[k].position - z.centre_at(r.trajectory.dt * k)).norm() >= z.contact_radius);
        }
    }
}

TEST_CASE("DWA: a walker who will cross the path rejects the fast samples straight through it") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    DwaPlanner planner;
    DwaResult with, without;
    const DwaState s{Pose2(-1.0, 0.0, 0.0), Twist2{0.5, 0.0, 0.0}};
    planner.compute(s, path, map, without);
    REQUIRE(without.status == DwaStatus::ok);
    // Straight on at 0.5 m/s would be at x = -0.15 at t = 1.7 s; a walker reaching the path there then.
    const std::vector<MovingZone> people{zone(Vec2(0.0, -1.2), Vec2(0.0, 0.8), 0.6)};
    planner.reset();
    planner.compute(s, path, map, people, with);
    CHECK(with.person_rejections > 0);
    CHECK(with.blocking_zone_id == 7);
    CHECK(least_gap(with, people[0]) >= -planner.params().zone_tolerance);
    CHECK_FALSE((with.cmd.vx == without.cmd.vx && with.cmd.vy == without.cmd.vy && with.cmd.wz == without.cmd.wz));
}

TEST_CASE("DWA: a walker coming straight at the robot is yielded to, never within their contact radius") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    // Coming down the path at 1.2 m/s from 2.75 m ahead: in 1.7 s they are 0.71 m from the robot's start,
    // inside their 1 m zone and outside their 0.5 m contact radius, whatever the robot does from rest.
    const std::vector<MovingZone> people{zone(Vec2(1.75, 0.0), Vec2(-1.2, 0.0), 1.0)};
    DwaPlanner planner;
    DwaResult r;
    planner.compute({Pose2(-1.0, 0.0, 0.0), Twist2{}}, path, map, people, r);
    REQUIRE(r.status == DwaStatus::yielding);
    REQUIRE(!r.trajectory.poses.empty());
    const MovingZone& z = people[0];
    for (std::size_t k = 0; k < r.trajectory.poses.size(); ++k) {
        const double t = r.trajectory.dt * static_cast<double>(k);
        CHECK((r.trajectory.poses[k].position - z.centre_at(t)).norm() >= z.contact_radius);
    }
    CHECK(std::abs(r.cmd.vy) > 0.0);  // it steps aside
    CHECK(r.chosen.scores.people_intrusion > 0.0);
}

TEST_CASE("DWA: inside a walker's zone, no chosen trajectory moves towards them") {
    const Costmap2D map = open_map();
    // The path leads across the walker's line (y = 1); the walker comes along it, already within 1.6 m.
    emonav::planning::Path path;
    for (double y = 0.0; y <= 3.0 + 1e-9; y += 0.05) path.poses.emplace_back(0.0, y, 1.5707963);
    const MovingZone walker = zone(Vec2(1.0, 1.0), Vec2(-1.0, 0.0), 1.6);
    REQUIRE(walker.gap(Vec2(0.0, 0.0), 0.0) < 0.0);
    DwaPlanner planner;
    DwaResult r;
    planner.compute({Pose2(0.0, 0.0, 1.5707963), Twist2{}}, path, map, std::vector<MovingZone>{walker}, r);
    CHECK(r.person_rejections > 0);  // the samples towards the walker's line were refused
    const double tol = planner.params().zone_tolerance;
    for (std::size_t k = 0; k < r.trajectory.poses.size(); ++k) {
        const double t = r.trajectory.dt * static_cast<double>(k);
        INFO("pose " << k << " status " << emonav::planning::to_string(r.status));
        CHECK(walker.spine_distance(r.trajectory.poses[k].position, t) >=
              walker.spine_distance(Vec2(0.0, 0.0), t) - tol);
    }
}

TEST_CASE("DWA: a standing person's zone stays hard (no yielding into it)") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    // The robot already at the zone's edge, heading into it.
    const std::vector<MovingZone> people{zone(Vec2(0.0, 0.0), Vec2::Zero(), 1.0)};
    DwaPlanner planner;
    DwaResult r;
    planner.compute({Pose2(-1.02, 0.0, 0.0), Twist2{0.3, 0.0, 0.0}}, path, map, people, r);
    CHECK(r.status != DwaStatus::yielding);
    if (!r.trajectory.poses.empty()) CHECK(least_gap(r, people[0]) >= -planner.params().zone_tolerance);
}

TEST_CASE("DWA: the speed limit caps the planar speed, or only its component along an axis") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    DwaPlanner planner;
    DwaResult r;
    DwaState s{Pose2(-2.0, 0.0, 0.0), Twist2{0.5, 0.0, 0.0}};
    s.speed_limit = 0.3;
    planner.compute(s, path, map, r);
    REQUIRE(r.status == DwaStatus::ok);
    // Never below what the window can reach: from 0.5 m/s the slowest is 0.445 m/s.
    CHECK(r.cmd.speed() <= 0.5 - 0.055 + 1e-9);
    s.velocity = Twist2{0.3, 0.0, 0.0};
    planner.compute(s, path, map, r);
    CHECK(r.cmd.speed() <= 0.3 + 1e-9);
    // Along +x only: sideways motion stays free.
    s.speed_limit_axis = Vec2(1.0, 0.0);
    s.velocity = Twist2{0.3, 0.3, 0.0};
    const auto side = straight(-3.0, 3.0, 1.0);  // the path is 1 m to the left
    planner.compute(s, side, map, r);
    REQUIRE(!r.trajectory.poses.empty());
    CHECK(std::abs(r.cmd.vx) <= 0.3 + 1e-9);
    CHECK(r.cmd.vy > 0.3);
}

TEST_CASE("DWA: an invalid zone or speed limit throws and leaves the result alone") {
    const Costmap2D map = open_map();
    const auto path = straight(-3.0, 3.0, 0.0);
    DwaPlanner planner;
    DwaResult r;
    r.status = DwaStatus::goal_reached;
    MovingZone bad = zone(Vec2(0.0, 0.0), Vec2::Zero(), 1.0);
    bad.radius = -1.0;
    CHECK_THROWS_WITH(planner.compute({Pose2(-2.0, 0.0, 0.0), Twist2{}}, path, map, {bad}, r),
                      Catch::Contains("radius"));
    CHECK(r.status == DwaStatus::goal_reached);
    DwaState s{Pose2(-2.0, 0.0, 0.0), Twist2{}};
    s.speed_limit = 0.0;
    CHECK_THROWS_WITH(planner.compute(s, path, map, r), Catch::Contains("speed_limit"));
    CHECK(r.status == DwaStatus::goal_reached);
}
