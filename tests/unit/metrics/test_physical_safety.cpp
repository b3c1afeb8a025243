#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "emonav/metrics/physical_safety.hpp"

namespace m = emonav::metrics;
using emonav::core::Pose2;
using emonav::core::Vec2;

TEST_CASE("FCL cylinder pair distances at known offsets") {
    m::ClearanceChecker checker;  // Pepper cylinder r = 0.30
    for (double offset : {0.7, 1.0, 1.5, 3.0, 10.0}) {
        const m::Clearance c = checker.query(Pose2(0.0, 0.0, 0.3), Vec2(offset, 0.0), 0.25);
        CHECK(c.distance == Approx(offset - 0.55).margin(1e-4));
        CHECK_FALSE(c.collision);
    }
    // Diagonal offset.
    const m::Clearance c = checker.query(Pose2(1.0, 1.0, 0.0), Vec2(2.0, 2.0), 0.3);
    CHECK(c.distance == Approx(std::sqrt(2.0) - 0.6).margin(1e-4));
}

TEST_CASE("FCL cylinder overlap gives a collision and the penetration depth") {
    m::ClearanceChecker checker;
    const m::Clearance c = checker.query(Pose2(0.0, 0.0, 0.0), Vec2(0.5, 0.0), 0.3);
    CHECK(c.collision);
    CHECK(c.distance < 0.0);
    CHECK(c.distance == Approx(0.5 - 0.6).margin(2e-2));
    CHECK(checker.query(Pose2(0.0, 0.0, 0.0), Vec2(0.0, 0.0), 0.3).collision);
}

TEST_CASE("FCL box distances match the analytic box-disc distance") {
    m::RobotBodyParams p;
    p.shape = m::RobotShape::box;
    m::ClearanceChecker checker(p);
    // Axis-aligned: face distances.
    CHECK(checker.query(Pose2(0, 0, 0), Vec2(1.0, 0.0), 0.3).distance == Approx(1.0 - 0.2125 - 0.3).margin(1e-4));
    CHECK(checker.query(Pose2(0, 0, 0), Vec2(0.0, -1.0), 0.3).distance == Approx(1.0 - 0.24 - 0.3).margin(1e-4));
    // Rotated by 90 degrees: the long side now faces +x.
    CHECK(checker.query(Pose2(0, 0, M_PI / 2), Vec2(1.0, 0.0), 0.3).distance == Approx(1.0 - 0.24 - 0.3).margin(1e-4));
    // Corner region.
    CHECK(checker.query(Pose2(0, 0, 0), Vec2(1.0, 1.0), 0.2).distance ==
          Approx(std::hypot(1.0 - 0.2125, 1.0 - 0.24) - 0.2).margin(1e-4));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        const Pose2 robot(u(rng), u(rng), 3.0 * u(rng));
        const Vec2 person(robot.x() + 2.0 * u(rng), robot.y() + 2.0 * u(rng));
        const double r = 0.2 + 0.2 * std::abs(u(rng));
        const m::Clearance fcl = checker.query(robot, person, r);
        const m::Clearance ref = m::analytic_clearance(p, robot, person, r);
        if (ref.distance > 1e-3) {
            CHECK(fcl.distance == Approx(ref.distance).margin(1e-4));
            CHECK_FALSE(fcl.collision);
        } else if (ref.distance < -1e-3) {
            CHECK(fcl.collision);
        }
    }
}

TEST_CASE("FCL box distances stay exact several metres away") {
    // libccd's GJK distance was off by up to 0.31 m here; FCL's own GJK is used for distances.
    m::RobotBodyParams p;
    p.shape = m::RobotShape::box;
    m::ClearanceChecker checker(p);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (int i = 0; i < 2000; ++i) {
        const Pose2 robot(u(rng), u(rng), u(rng));
        const Vec2 person(u(rng), u(rng));
        const double ref = m::analytic_clearance(p, robot, person, 0.3).distance;
        if (std::abs(ref) > 1e-3) CHECK(checker.query(robot, person, 0.3).distance == Approx(ref).margin(1e-4));
    }
}

TEST_CASE("Analytic cylinder distance and validation") {
    CHECK(m::cylinder_cylinder_distance(Vec2(0, 0), 0.3, Vec2(3, 4), 0.5) == Approx(4.2));
    CHECK(m::cylinder_cylinder_distance(Vec2(0, 0), 0.3, Vec2(0, 0), 0.5) == Approx(-0.8));
    CHECK(m::box_disc_distance(Pose2(0, 0, 0), 2.0, 1.0, Vec2(0, 0), 0.1) == Approx(-0.6));
    m::ClearanceChecker checker;
    CHECK_THROWS_AS(checker.query(Pose2(NAN, 0, 0), Vec2(1, 0), 0.3), emonav::Error);
    CHECK_THROWS_AS(checker.query(Pose2(0, 0, 0), Vec2(1, NAN), 0.3), emonav::Error);
    CHECK_THROWS_AS(checker.query(Pose2(0, 0, 0), Vec2(1, 0), 0.0), emonav::Error);
    m::RobotBodyParams bad;
    bad.radius = -1.0;
    CHECK_THROWS_AS(m::ClearanceChecker(bad), emonav::Error);
}
