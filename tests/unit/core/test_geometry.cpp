#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "emonav/core.hpp"

using namespace emonav::core;

TEST_CASE("normalize_angle wraps into the half-open interval from -pi to pi") {
    CHECK(normalize_angle(0.0) == 0.0);
    CHECK(normalize_angle(kPi) == Approx(kPi));
    CHECK(normalize_angle(-kPi) == Approx(kPi));
    CHECK(normalize_angle(3 * kPi) == Approx(kPi));
    CHECK(normalize_angle(2 * kPi + 0.5) == Approx(0.5));
    CHECK(normalize_angle(-2 * kPi - 0.5) == Approx(-0.5));
    CHECK(std::isnan(normalize_angle(NAN)));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-100.0, 100.0);
    for (int i = 0; i < 1000; ++i) {
        const double a = u(rng);
        const double n = normalize_angle(a);
        CHECK(n > -kPi - 1e-12);
        CHECK(n <= kPi + 1e-12);
        CHECK(std::cos(n) == Approx(std::cos(a)).margin(1e-9));
        CHECK(std::sin(n) == Approx(std::sin(a)).margin(1e-9));
    }
}

TEST_CASE("angle_diff is the signed shortest rotation") {
    CHECK(angle_diff(deg_to_rad(10), deg_to_rad(350)) == Approx(deg_to_rad(20)));
    CHECK(angle_diff(deg_to_rad(350), deg_to_rad(10)) == Approx(deg_to_rad(-20)));
    CHECK(rad_to_deg(deg_to_rad(123.0)) == Approx(123.0));
}

TEST_CASE("Pose2 follows REP-103 with yaw counter-clockwise from +x") {
    const Pose2 p(1.0, 2.0, kPi / 2);
    const Vec2 ahead = p.to_parent(Vec2(1.0, 0.0));  // forward of a robot facing +y
    CHECK(ahead.x() == Approx(1.0));
    CHECK(ahead.y() == Approx(3.0));
    const Vec2 left = p.to_parent(Vec2(0.0, 1.0));  // its left is -x
    CHECK(left.x() == Approx(0.0).margin(1e-12));
    CHECK(left.y() == Approx(2.0));
    const Vec2 back = p.to_local(ahead);
    CHECK(back.x() == Approx(1.0));
    CHECK(back.y() == Approx(0.0).margin(1e-12));
}

TEST_CASE("Pose2 compose and inverse are consistent") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 200; ++i) {
        const Pose2 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        const Pose2 id = a.compose(a.inverse());
        CHECK(id.position.norm() == Approx(0.0).margin(1e-12));
        CHECK(id.yaw == Approx(0.0).margin(1e-12));
        const Vec2 q(u(rng), u(rng));
        const Vec2 via = a.compose(b).to_parent(q);
        const Vec2 direct = a.to_parent(b.to_parent(q));
        CHECK((via - direct).norm() == Approx(0.0).margin(1e-12));
    }
}

TEST_CASE("Pose2 and Twist2 validation names the bad field") {
    CHECK_NOTHROW(Pose2(1, 2, 3).validate());
    CHECK_THROWS_WITH(Pose2(NAN, 0, 0).validate("robot pose"), Catch::Contains("robot pose") && Catch::Contains("x"));
    CHECK_THROWS_AS(Pose2(0, INFINITY, 0).validate(), emonav::Error);
    CHECK_THROWS_WITH(Pose2(0, 0, NAN).validate(), Catch::Contains("yaw"));
    CHECK_FALSE(Pose2(0, 0, NAN).is_finite());
    CHECK_THROWS_WITH((Twist2{0, NAN, 0}.validate("cmd")), Catch::Contains("cmd") && Catch::Contains("vy"));
    CHECK(Twist2{3, 4, 0}.speed() == Approx(5.0));
}

TEST_CASE("integrate follows exact arcs") {
    // Straight motion along the body x axis of a robot facing +y.
    const Pose2 straight = integrate(Pose2(0, 0, kPi / 2), Twist2{1.0, 0.0, 0.0}, 2.0);
    CHECK(straight.x() == Approx(0.0).margin(1e-12));
    CHECK(straight.y() == Approx(2.0));
    // Quarter circle of radius 1: v = 1, w = 1 for pi/2 seconds from the origin facing +x ends at (1, 1).
    const Pose2 arc = integrate(Pose2(0, 0, 0), Twist2{1.0, 0.0, 1.0}, kPi / 2);
    CHECK(arc.x() == Approx(1.0));
    CHECK(arc.y() == Approx(1.0));
    CHECK(arc.yaw == Approx(kPi / 2));
    // Holonomic sideways motion while turning: many small steps converge to the closed form.
    Pose2 stepped(0, 0, 0);
    const Twist2 t{0.3, 0.2, 0.7};
    for (int i = 0; i < 10000; ++i) {
        stepped = integrate(stepped, Twist2{t.vx, t.vy, 0.0}, 1e-4);
        stepped.yaw += t.wz * 1e-4;
    }
    const Pose2 closed = integrate(Pose2(0, 0, 0), t, 1.0);
    CHECK(stepped.x() == Approx(closed.x()).margin(1e-3));
    CHECK(stepped.y() == Approx(closed.y()).margin(1e-3));
}
