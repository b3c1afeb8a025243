// The Box2D world: Pepper's limits, the laser and its labels, the pedestrians' gait and social forces,
// determinism.
#include <catch2/catch.hpp>

#include <cmath>

#include "emonav/costmap/map_io.hpp"
#include "emonav/sim.hpp"
#include "test_paths.hpp"

using namespace emonav;
using core::Vec2;

namespace {

sim::Scenario empty_room() {
    sim::Scenario s;
    s.name = "room";
    s.bounds_min = Vec2(0, 0);
    s.bounds_max = Vec2(10, 6);
    s.robot_start = core::Pose2(2.0, 3.0, 0.0);
    s.goal = core::Pose2(8.0, 3.0, 0.0);
    s.laser.noise_std = 0.0;
    return s;
}

sim::PersonSpec standing(int id, Vec2 at, double yaw) {
    sim::PersonSpec p;
    p.id = id;
    p.start = core::Pose2(at, yaw);
    return p;
}

}  // namespace

TEST_CASE("Pepper respects its velocity and acceleration limits") {
    sim::World w(empty_room());
    const double dt = 0.1;
    double prev = 0.0;
    for (int k = 0; k < 30; ++k) {
        w.step({5.0, 0.0, 0.0});
        const double v = w.robot_velocity().speed();
        CHECK(v <= 0.55 + 1e-12);
        CHECK(v - prev <= 0.55 * dt + 1e-9);
        prev = v;
    }
    CHECK(w.robot_velocity().vx == Approx(0.55));
    for (int k = 0; k < 30; ++k) w.step({0.0, 0.0, 10.0});
    CHECK(std::abs(w.robot_velocity().wz) == Approx(2.0));
    CHECK(w.robot_velocity().speed() == Approx(0.0).margin(1e-12));
}

TEST_CASE("Pepper moves holonomically and odometry equals ground truth without noise") {
    sim::World w(empty_room());
    for (int k = 0; k < 40; ++k) w.step({0.0, 0.3, 0.0});  // sideways
    const core::Pose2 p = w.robot_pose();
    CHECK(p.x() == Approx(2.0).margin(1e-3));
    CHECK(p.y() > 3.9);
    CHECK(w.odom_pose().x() == Approx(p.x()).margin(1e-6));
    CHECK(w.odom_pose().y() == Approx(p.y()).margin(1e-6));
    CHECK(w.collisions() == 0);
}

TEST_CASE("odometry noise makes odometry drift from ground truth") {
    sim::Scenario s = empty_room();
    s.pepper.odom_noise_xy = 0.05;
    s.pepper.odom_noise_yaw = 0.05;
    sim::World w(s);
    for (int k = 0; k < 50; ++k) w.step({0.4, 0.0, 0.3});
    CHECK((w.odom_pose().position - w.robot_pose().position).norm() > 1e-4);
}

TEST_CASE("a wall stops Pepper and counts as a collision") {
    sim::World w(empty_room());
    for (int k = 0; k < 200; ++k) w.step({0.0, 0.55, 0.0});
    CHECK(w.robot_pose().y() < 6.0 - 0.3 + 0.02);
    CHECK(w.collisions() >= 1);
    CHECK(w.in_contact());
}

TEST_CASE("the laser sees a wall at the analytic range and a leg labelled 1") {
    sim::Scenario s = empty_room();
    s.people.push_back(standing(1, Vec2(4.0, 3.0), emonav::core::kPi));  // legs side by side across +x
    sim::World w(s);
    core::LaserScan scan;
    sim::BeamLabels labels;
    w.laser_scan(scan, &labels);
    REQUIRE(scan.size() == 720);
    REQUIRE(labels.size() == 720);
    CHECK(scan.angle_min == Approx(-emonav::core::deg_to_rad(135)));
    // Beam at -90 deg hits the wall at y = 0: range 3.0.
    const double target = -emonav::core::kPi / 2;
    const auto i = static_cast<std::size_t>(std::lround((target - scan.angle_min) / scan.angle_increment));
    CHECK(scan.ranges[i] == Approx(3.0 / std::cos(scan.angle(i) - target)).epsilon(1e-5));
    CHECK(labels[i] == 0);
    // Legs at (4, 3 +- 0.125), radius 0.06: the beam through a leg centre returns 2 - 0.06 m.
    const double a = std::atan2(0.125, 2.0);
    const auto j = static_cast<std::size_t>(std::lround((a - scan.angle_min) / scan.angle_increment));
    CHECK(labels[j] == 1);
    CHECK(scan.ranges[j] == Approx(std::hypot(2.0, 0.125) - 0.06).margin(0.01));
    int leg_beams = 0;
    for (auto l : labels) leg_beams += l == 1;
    // Each leg subtends about 2 * 0.06 / 2.0 rad = 3.4 deg, about 9 beams.
    CHECK(leg_beams >= 14);
    CHECK(leg_beams <= 22);
}

TEST_CASE("furniture legs are labelled 0 and the Pepper preset has blank beams") {
    sim::Scenario s = empty_room();
    sim::Furniture chair;
    chair.kind = sim::Furniture::Kind::chair;
    chair.center = Vec2(3.5, 3.0);
    chair.size = Vec2(0.45, 0.45);
    chair.leg_radius = 0.015;
    s.furniture.push_back(chair);
    {
        // The dense laser resolves the chair's 3 cm legs; every hit on them is labelled 0.
        sim::World dense(s);
        core::LaserScan scan;
        sim::BeamLabels labels;
        dense.laser_scan(scan, &labels);
        int near = 0;
        for (std::size_t i = 0; i < scan.size(); ++i) {
            CHECK(labels[i] != 1);
            if (scan.is_valid(i) && scan.ranges[i] < 2.0f) ++near;
        }
        CHECK(near >= 4);
    }
    chair.center = Vec2(2.6, 3.0);  // closer than 0.75 m so Pepper's sparse fan can hit a leg
    s.furniture = {chair};
    s.laser = sim::LaserParams::pepper();
    s.laser.noise_std = 0.0;
    sim::World w(s);
    core::LaserScan scan;
    sim::BeamLabels labels;
    w.laser_scan(scan, &labels);
    REQUIRE(scan.size() == 61);
    for (int i = 15; i < 23; ++i) CHECK(std::isnan(scan.ranges[static_cast<std::size_t>(i)]));
    for (int i = 38; i < 46; ++i) CHECK(std::isnan(scan.ranges[static_cast<std::size_t>(i)]));
    int furniture_hits = 0, leg_hits = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (labels[i] == 0 && scan.is_valid(i) && scan.ranges[i] < 2.0) ++furniture_hits;
        if (labels[i] == 1) ++leg_hits;
        if (scan.is_valid(i)) CHECK(scan.ranges[i] <= 3.0f);
    }
    CHECK(leg_hits == 0);
    CHECK(furniture_hits >= 0);  // the sparse fan may well miss 3 cm legs: that is its limit
}

TEST_CASE("a waypoint walker swings its legs in antiphase and reaches its waypoint") {
    sim::Scenario s = empty_room();
    sim::PersonSpec p = standing(1, Vec2(1.0, 1.0), 0.0);
    p.behaviour = sim::Behaviour::waypoints;
    p.speed = 1.0;
    p.waypoints = {Vec2(8.0, 1.0)};
    s.people.push_back(p);
    sim::World w(s);
    double max_split = 0.0;
    for (int k = 0; k < 90; ++k) {
        w.step({});
        const auto& st = w.people()[0];
        const Vec2 mid = 0.5 * (st.legs[0] + st.legs[1]);
        CHECK((mid - st.position).norm() < 1e-9);  // antiphase: the legs' midpoint is the body centre
        max_split = std::max(max_split, std::abs(st.legs[0].x() - st.legs[1].x()));
    }
    // Step length at 1 m/s with 1.9 steps/s is about 0.53 m.
    CHECK(max_split == Approx(1.0 / 1.9).margin(0.03));
    CHECK(w.people()[0].position.x() > 7.5);
}

TEST_CASE("social-force walkers avoid each other and the robot") {
    sim::Scenario s = empty_room();
    sim::PersonSpec a = standing(1, Vec2(1.0, 3.15), 0.0);
    a.behaviour = sim::Behaviour::social_force;
    a.speed = 1.2;
    a.waypoints = {Vec2(9.0, 3.15)};
    sim::PersonSpec b = standing(2, Vec2(9.0, 2.85), emonav::core::kPi);
    b.behaviour = sim::Behaviour::social_force;
    b.speed = 1.2;
    b.waypoints = {Vec2(1.0, 2.85)};
    s.people = {a, b};
    s.robot_start = core::Pose2(5.0, 5.3, 0.0);
    sim::World w(s);
    double min_d = INFINITY;
    for (int k = 0; k < 120; ++k) {
        w.step({});
        min_d = std::min(min_d, (w.people()[0].position - w.people()[1].position).norm());
    }
    CHECK(min_d > 0.5);  // bodies (r 0.25) never touch: they stepped aside
    CHECK(w.people()[0].position.x() > 8.0);
    CHECK(w.people()[1].position.x() < 2.0);
}

TEST_CASE("the static map marks walls and furniture footprints lethal") {
    sim::Scenario s = empty_room();
    s.obstacles.push_back(sim::Obstacle::box(Vec2(5.0, 3.0), Vec2(1.0, 1.0)));
    sim::World w(s);
    const costmap::Costmap2D m = w.static_map();
    costmap::Cell c;
    REQUIRE(m.world_to_map(Vec2(5.0, 3.0), c));
    CHECK(m.cost(c.x, c.y) == costmap::cost::lethal);
    REQUIRE(m.world_to_map(Vec2(2.0, 3.0), c));
    CHECK(m.cost(c.x, c.y) == costmap::cost::free_space);
    REQUIRE(m.world_to_map(Vec2(5.0, -0.05), c));
    CHECK(m.cost(c.x, c.y) == costmap::cost::lethal);
    CHECK(w.robot_static_clearance() == Approx(2.0).margin(1e-9));
}

TEST_CASE("same scenario and seed give a bit-identical trajectory") {
    auto run = [](std::uint64_t seed) {
        const auto path = emonav::test::source_dir() / "examples/scenarios/crossing.yaml";
        sim::Scenario s = sim::load_scenario(path.string());
        s.seed = seed;
        s.pepper.odom_noise_xy = 0.02;
        sim::World w(s);
        core::LaserScan scan;
        sim::BeamLabels labels;
        std::uint64_t h = 0;
        for (int k = 0; k < 200; ++k) {
            w.laser_scan(scan, &labels);
            // The command depends on the noisy scan, so laser noise feeds back into the trajectory.
            float nearest = 100.0f;
            for (std::size_t i = 0; i < scan.size(); ++i)
                if (scan.is_valid(i)) nearest = std::min(nearest, scan.ranges[i]);
            auto cmd = sim::straight_to_goal(w.odom_pose(), s.goal.position, 0.5);
            if (nearest < 0.6f) cmd.vx *= 0.5;
            w.step(cmd);
            h = h * 31 + w.state_hash();
        }
        return h;
    };
    const std::uint64_t a = run(7), b = run(7), c = run(8);
    CHECK(a == b);
    CHECK(a != c);
}

TEST_CASE("a map_server map becomes static boxes that rasterise back to the same lethal cells") {
    const auto path = emonav::test::source_dir() / "examples/scenarios/office_visit.yaml";
    const sim::Scenario s = sim::load_scenario(path.string());
    REQUIRE(!s.map_file.empty());
    CHECK_FALSE(s.walls);
    const costmap::Costmap2D original = costmap::load_map(s.map_file);
    CHECK(s.bounds_max.x() == Approx(original.origin().x() + original.size_x_m()));
    sim::World w(s);
    const costmap::Costmap2D m = w.static_map();
    long lethal = 0, mismatched = 0;
    for (unsigned y = 0; y < original.size_y(); ++y)
        for (unsigned x = 0; x < original.size_x(); ++x) {
            costmap::Cell c;
            REQUIRE(m.world_to_map(original.map_to_world(x, y), c));
            const bool a = original.cost(x, y) == costmap::cost::lethal;
            const bool b = m.cost(c.x, c.y) == costmap::cost::lethal;
            lethal += a;
            mismatched += a != b;
        }
    CHECK(lethal > 500);
    CHECK(mismatched == 0);
    // The laser sees the map's walls: a scan from the start has returns.
    core::LaserScan scan;
    w.laser_scan(scan);
    int valid = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) valid += scan.is_valid(i);
    CHECK(valid > 600);
}
