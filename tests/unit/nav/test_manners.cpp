// The speed cap near people against its formula.
#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "emonav/nav/manners.hpp"

using namespace emonav;
using core::Vec2;

namespace {

planning::MovingZone standing(const Vec2& at, double radius) {
    planning::MovingZone z;
    z.position = at;
    z.radius = radius;
    z.contact_radius = 0.5;
    return z;
}

}  // namespace

TEST_CASE("the speed cap follows near_speed + (max - near) * gap / slow_distance") {
    nav::MannersParams m;
    m.near_speed = 0.25;
    m.slow_distance = 1.0;
    const std::vector<planning::MovingZone> zones{standing(Vec2(2.0, 0.0), 1.0)};
    // Gap 1.0 - 0 at the robot's position (2 m from a 1 m zone): full speed.
    CHECK(nav::speed_limit_near_people(Vec2(0.0, 0.0), zones, 1.7, 0.55, m) == std::numeric_limits<double>::infinity());
    CHECK(nav::speed_limit_near_people(Vec2(0.5, 0.0), zones, 1.7, 0.55, m) == Approx(0.25 + 0.30 * 0.5));
    CHECK(nav::speed_limit_near_people(Vec2(1.0, 0.0), zones, 1.7, 0.55, m) == Approx(0.25));
    CHECK(nav::speed_limit_near_people(Vec2(1.5, 0.0), zones, 1.7, 0.55, m) == Approx(0.25));  // inside
    m.slow_down = false;
    CHECK(nav::speed_limit_near_people(Vec2(1.0, 0.0), zones, 1.7, 0.55, m) == std::numeric_limits<double>::infinity());
}

TEST_CASE("a walker coming closer counts at their closest within the horizon") {
    planning::MovingZone w = standing(Vec2(4.0, 0.0), 1.0);
    w.velocity = Vec2(-1.0, 0.0);
    const std::vector<planning::MovingZone> zones{w};
    // Now 3 m away (gap 2); at t = 1.5 s 1.5 m away (gap 0.5).
    CHECK(nav::least_zone_gap(Vec2(1.0, 0.0), zones, 1.5) == Approx(0.5));
    CHECK(nav::least_zone_gap(Vec2(1.0, 0.0), zones, 0.0) == Approx(2.0));
    CHECK(nav::least_zone_gap(Vec2(1.0, 0.0), {}, 1.5) == std::numeric_limits<double>::infinity());
}

TEST_CASE("a person already passed (behind the robot's heading) does not slow it; one abeam does") {
    nav::MannersParams m;
    const std::vector<planning::MovingZone> behind{standing(Vec2(-1.5, 0.0), 1.0)};
    const std::vector<planning::MovingZone> abeam{standing(Vec2(0.0, 1.5), 1.0)};
    const Vec2 heading(1.0, 0.0);
    CHECK(nav::least_zone_gap(Vec2::Zero(), behind, 1.7) == Approx(0.5));  // no heading: counted
    CHECK(nav::least_zone_gap(Vec2::Zero(), behind, 1.7, heading) == std::numeric_limits<double>::infinity());
    CHECK(nav::least_zone_gap(Vec2::Zero(), abeam, 1.7, heading) == Approx(0.5));
    CHECK(nav::speed_limit_near_people(Vec2::Zero(), behind, 1.7, 0.55, m, heading) ==
          std::numeric_limits<double>::infinity());
    CHECK(nav::speed_limit_near_people(Vec2::Zero(), abeam, 1.7, 0.55, m, heading) == Approx(0.25 + 0.30 * 0.5));
    // Inside a zone, it counts even from behind.
    const std::vector<planning::MovingZone> close_behind{standing(Vec2(-0.6, 0.0), 1.0)};
    CHECK(nav::least_zone_gap(Vec2::Zero(), close_behind, 1.7, heading) == Approx(-0.4));
    // A walker overtaking from behind counts once their predicted centre is level with the robot.
    planning::MovingZone overtaking = standing(Vec2(-1.0, 1.2), 1.0);
    overtaking.velocity = Vec2(1.0, 0.0);
    const std::vector<planning::MovingZone> over{overtaking};
    CHECK(nav::least_zone_gap(Vec2::Zero(), over, 1.7, heading) == Approx(0.2));  // at t = 1 s: (0, 1.2)
}
