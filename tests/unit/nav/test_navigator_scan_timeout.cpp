// SocialNavigator's scan timeout: a stale scan stops the robot with the caller's people too, once scans
// have been given (the ROS node's silent-scan case); a caller who never gives a scan is not stopped.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "emonav/nav/social_navigator.hpp"

namespace {

namespace en = emonav;

en::core::LaserScan wall_scan() {
    en::core::LaserScan s;
    s.angle_min = -M_PI / 2;
    s.angle_increment = M_PI / 180.0;
    s.range_min = 0.05;
    s.range_max = 10.0;
    s.ranges.assign(181, 4.0f);
    return s;
}

struct Loop {
    en::costmap::Costmap2D map{200, 200, 0.05, en::core::Vec2(-5.0, -5.0)};
    en::nav::SocialNavigator nav{map, en::nav::NavigatorParams{}};
    std::vector<en::proxemics::Person> people;  // nobody near: an empty list from the caller's perception
    en::core::LaserScan scan = wall_scan();
    double t = 0.0;
    Loop() { nav.set_goal(en::core::Pose2(3.0, 0.0, 0.0)); }
    const en::nav::NavigatorOutput& tick(bool with_scan) {
        en::nav::NavigatorInput in;
        in.time = t;
        in.people = &people;
        in.scan = with_scan ? &scan : nullptr;
        t += 0.1;
        return nav.tick(in);
    }
};

}  // namespace

TEST_CASE("nav: a silent scan stops the robot with the caller's people once scans were given", "[nav]") {
    Loop loop;
    for (int k = 0; k < 10; ++k) CHECK(loop.tick(true).status == en::nav::NavStatus::navigating);
    // Last scan at t = 0.9; the timeout is 0.5 s: ticks up to t = 1.3 still navigate, from t = 1.5 on
    // they stop (t = 1.4 is the boundary, left to rounding).
    for (int k = 0; k < 4; ++k) CHECK(loop.tick(false).status == en::nav::NavStatus::navigating);
    loop.tick(false);
    const auto& out = loop.tick(false);  // t = 1.5
    CHECK(out.status == en::nav::NavStatus::sensor_timeout);
    CHECK(std::abs(out.cmd.vx) + std::abs(out.cmd.vy) + std::abs(out.cmd.wz) <= 0.1);  // braking from rest
    CHECK(loop.tick(true).status == en::nav::NavStatus::navigating);                   // a scan again: on
}

TEST_CASE("nav: a caller without a laser (people only, never a scan) is not stopped by the timeout", "[nav]") {
    Loop loop;
    for (int k = 0; k < 20; ++k) CHECK(loop.tick(false).status == en::nav::NavStatus::navigating);
}
