// MovingZone: the predicted zone's spine and gap against hand-computed values, and its validation.
#include <catch2/catch.hpp>

#include <cmath>

#include "emonav/core/error.hpp"
#include "emonav/planning/moving_zone.hpp"

using emonav::core::Vec2;
using emonav::planning::MovingZone;

namespace {

MovingZone walker() {
    MovingZone z;
    z.position = Vec2(0.0, 0.0);
    z.velocity = Vec2(1.0, 0.0);
    z.radius = 1.0;
    z.contact_radius = 0.5;
    return z;
}

}  // namespace

TEST_CASE("a standing person's zone is a disc about their centre") {
    MovingZone z = walker();
    z.velocity = Vec2::Zero();
    CHECK(z.spine_distance(Vec2(3.0, 4.0), 2.0) == Approx(5.0));
    CHECK(z.gap(Vec2(3.0, 4.0), 2.0) == Approx(4.0));
    CHECK(z.gap(Vec2(0.5, 0.0), 0.0) == Approx(-0.5));
}

TEST_CASE("a walker's zone moves with constant velocity") {
    const MovingZone z = walker();
    CHECK(z.centre_at(1.5).isApprox(Vec2(1.5, 0.0)));
    CHECK(z.spine_distance(Vec2(1.5, 2.0), 1.5) == Approx(2.0));
    CHECK(z.spine_distance(Vec2(1.5, 2.0), 0.0) == Approx(2.5));  // 3-4-5 to the start position
}

TEST_CASE("the front stretch and the speed error lengthen the spine along the walk") {
    MovingZone z = walker();
    z.front_time = 0.5;  // 0.5 m ahead at 1 m/s
    // At t = 1 the spine runs from x = 1 to x = 1.5.
    CHECK(z.spine_distance(Vec2(1.5, 1.0), 1.0) == Approx(1.0));
    CHECK(z.spine_distance(Vec2(2.5, 0.0), 1.0) == Approx(1.0));
    CHECK(z.spine_distance(Vec2(0.0, 0.0), 1.0) == Approx(1.0));  // behind the walker: no stretch
    z.speed_error = 0.2;
    // At t = 2 the walker is somewhere in [1.6, 2.4], and the spine reaches 2.4 + 0.5.
    CHECK(z.spine_distance(Vec2(1.0, 0.0), 2.0) == Approx(0.6));
    CHECK(z.spine_distance(Vec2(3.4, 0.0), 2.0) == Approx(0.5));
    CHECK(z.spine_distance(Vec2(2.0, 0.7), 2.0) == Approx(0.7));
    z.growth = 0.1;
    CHECK(z.radius_at(2.0) == Approx(1.2));
    CHECK(z.gap(Vec2(2.0, 0.7), 2.0) == Approx(-0.5));
}

TEST_CASE("MovingZone::validate names the bad field") {
    MovingZone z = walker();
    CHECK_NOTHROW(z.validate());
    z.radius = 0.0;
    CHECK_THROWS_WITH(z.validate("zone"), Catch::Contains("radius"));
    z = walker();
    z.velocity = Vec2(std::nan(""), 0.0);
    CHECK_THROWS_WITH(z.validate("zone"), Catch::Contains("velocity"));
    z = walker();
    z.speed_error = 1.0;
    CHECK_THROWS_WITH(z.validate("zone"), Catch::Contains("speed_error"));
    z = walker();
    z.contact_radius = 2.0;
    CHECK_THROWS_WITH(z.validate("zone"), Catch::Contains("contact_radius"));
    z = walker();
    z.front_time = -1.0;
    CHECK_THROWS_WITH(z.validate("zone"), Catch::Contains("front_time"));
}
