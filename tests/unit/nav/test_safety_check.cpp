// The last-line safety check: commands into obstacles or towards threatening people are cut, motions that
// keep or gain clearance pass, the replacement keeps the most clearance.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/nav/safety_check.hpp"

using namespace emonav;
using core::Pose2;
using core::Twist2;
using core::Vec2;

namespace {

// A 360-beam scan from the origin seeing a wall at x = wall (returns only in front of the robot).
core::LaserScan wall_scan(double wall) {
    core::LaserScan s;
    s.angle_min = -core::kPi;
    s.angle_increment = 2.0 * core::kPi / 360.0;
    s.range_min = 0.05;
    s.range_max = 10.0;
    s.ranges.assign(360, NAN);
    for (int i = 0; i < 360; ++i) {
        const double a = s.angle_min + i * s.angle_increment;
        if (std::cos(a) > 0.05) s.ranges[static_cast<std::size_t>(i)] = static_cast<float>(wall / std::cos(a));
    }
    return s;
}

nav::SafetyCheck check() { return nav::SafetyCheck(nav::SafetyParams{}, nav::SafetyLimits{}); }

planning::MovingZone person(const Vec2& at, const Vec2& v) {
    planning::MovingZone z;
    z.position = at;
    z.velocity = v;
    z.radius = 1.0;
    z.contact_radius = 0.5;
    return z;
}

}  // namespace

TEST_CASE("safety: a command into a wall within braking distance is cut") {
    auto sc = check();
    const costmap::Costmap2D empty;
    const core::LaserScan scan = wall_scan(0.55);  // 0.25 m beyond the 0.3 m footprint
    sc.set_obstacles(&scan, Pose2(), Pose2(), empty);
    // At 0.3 m/s the robot needs 0.03 m for the period and 0.08 m to stop; at 0.55 m/s 0.055 + 0.275 m.
    const auto ok = sc.filter(Pose2(), Twist2{0.3, 0.0, 0.0}, Twist2{0.3, 0.0, 0.0}, {});
    CHECK_FALSE(ok.cut);
    CHECK(ok.clearance >= 0.0);
    const auto cut = sc.filter(Pose2(), Twist2{0.55, 0.0, 0.0}, Twist2{0.55, 0.0, 0.0}, {});
    CHECK(cut.cut);
    CHECK(cut.cmd.vx < 0.55);
    // Moving sideways along the wall passes.
    const auto side = sc.filter(Pose2(), Twist2{0.0, 0.5, 0.0}, Twist2{0.0, 0.5, 0.0}, {});
    CHECK_FALSE(side.cut);
}

TEST_CASE("safety: close to a wall, moving away or along it is never cut") {
    auto sc = check();
    const costmap::Costmap2D empty;
    const core::LaserScan scan = wall_scan(0.31);
    sc.set_obstacles(&scan, Pose2(), Pose2(), empty);
    CHECK_FALSE(sc.filter(Pose2(), Twist2{}, Twist2{-0.2, 0.0, 0.0}, {}).cut);
    CHECK_FALSE(sc.filter(Pose2(), Twist2{}, Twist2{0.0, -0.3, 0.0}, {}).cut);
    // Already inside the margin, even from rest a push towards it is cut (it gains 6 mm, more than the 3 mm
    // the check tolerates: a slow creep into a wall must not pass); moving at 0.3 m/s it would hit.
    CHECK(sc.filter(Pose2(), Twist2{}, Twist2{0.3, 0.0, 0.0}, {}).cut);
    CHECK(sc.filter(Pose2(), Twist2{0.3, 0.0, 0.0}, Twist2{0.3, 0.0, 0.0}, {}).cut);
}

TEST_CASE("safety: lethal cells the laser does not see (behind the robot) count") {
    auto sc = check();
    costmap::Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    for (unsigned y = 0; y < 100; ++y) map.set_cost(40, y, costmap::cost::lethal);  // centres at x = -0.475 m
    sc.set_obstacles(nullptr, Pose2(), Pose2(), map);
    CHECK(sc.filter(Pose2(), Twist2{-0.4, 0.0, 0.0}, Twist2{-0.4, 0.0, 0.0}, {}).cut);
    CHECK_FALSE(sc.filter(Pose2(), Twist2{}, Twist2{0.3, 0.0, 0.0}, {}).cut);
}

TEST_CASE("safety: no motion towards a person who would come near even if the robot braked") {
    auto sc = check();
    const costmap::Costmap2D empty;
    sc.set_obstacles(nullptr, Pose2(), Pose2(), empty);
    // A walker 2 m ahead coming at 1 m/s.
    const std::vector<planning::MovingZone> people{person(Vec2(2.0, 0.0), Vec2(-1.0, 0.0))};
    const auto v = sc.filter(Pose2(), Twist2{0.3, 0.0, 0.0}, Twist2{0.3, 0.2, 0.0}, people);
    CHECK(v.cut);
    CHECK(v.cmd.vx <= 1e-9);  // the component towards them is gone (or replaced by a step away)
    // A walker passing far to the side is no threat.
    const std::vector<planning::MovingZone> far{person(Vec2(2.0, 3.0), Vec2(-1.0, 0.0))};
    const auto w = sc.filter(Pose2(), Twist2{0.3, 0.0, 0.0}, Twist2{0.3, 0.0, 0.0}, far);
    CHECK_FALSE(w.cut);
    CHECK(w.cmd.vx == 0.3);
}

TEST_CASE("safety: the safest command steps out of a walker's way, and a disabled check passes all") {
    auto sc = check();
    const costmap::Costmap2D empty;
    sc.set_obstacles(nullptr, Pose2(), Pose2(), empty);
    const std::vector<planning::MovingZone> people{person(Vec2(2.0, 0.0), Vec2(-1.0, 0.0))};
    const auto s = sc.safest(Pose2(), Twist2{}, people);
    CHECK(std::abs(s.cmd.vy) > 0.0);  // sideways, out of their line
    CHECK(s.cmd.vx <= 0.0);           // never towards them
    CHECK_FALSE(s.cut);
    nav::SafetyParams off;
    off.enabled = false;
    nav::SafetyCheck none(off, nav::SafetyLimits{});
    const auto v = none.filter(Pose2(), Twist2{0.55, 0.0, 0.0}, Twist2{0.55, 0.0, 0.0}, people);
    CHECK_FALSE(v.cut);
    CHECK(v.cmd.vx == 0.55);
}

TEST_CASE("safety: scan points the static map does not explain keep unmapped_margin more") {
    // A wall 0.45 m ahead: 0.13 m beyond the footprint + obstacle_margin (0.32 m), 0.03 m inside the
    // unmapped distance (0.42 m).
    const core::LaserScan scan = wall_scan(0.45);
    const costmap::Costmap2D empty;
    costmap::Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    for (unsigned y = 0; y < 100; ++y) map.set_cost(59, y, costmap::cost::lethal);  // centres at x = 0.475 m
    // At 0.2 m/s the robot stops 0.056 m on (0.02 in the period, 0.036 braking).
    auto mapped = check();
    mapped.set_static_map(&map);
    mapped.set_obstacles(&scan, Pose2(), Pose2(), empty);
    CHECK_FALSE(mapped.filter(Pose2(), Twist2{0.2, 0.0, 0.0}, Twist2{0.2, 0.0, 0.0}, {}).cut);
    auto unmapped = check();  // no static map: every point may be a person the detector missed
    unmapped.set_obstacles(&scan, Pose2(), Pose2(), empty);
    const auto v = unmapped.filter(Pose2(), Twist2{0.2, 0.0, 0.0}, Twist2{0.2, 0.0, 0.0}, {});
    CHECK(v.cut);
    CHECK(v.cmd.vx <= 0.0);
    nav::SafetyParams none;
    none.unmapped_margin = 0.0;
    nav::SafetyCheck plain(none, nav::SafetyLimits{});
    plain.set_obstacles(&scan, Pose2(), Pose2(), empty);
    CHECK_FALSE(plain.filter(Pose2(), Twist2{0.2, 0.0, 0.0}, Twist2{0.2, 0.0, 0.0}, {}).cut);
}

TEST_CASE("safety: steps away stay within the scan's view and out of obstacles") {
    const costmap::Costmap2D empty;
    // A 270 degree scan (blind behind), nothing in range.
    core::LaserScan scan;
    scan.angle_min = -0.75 * core::kPi;
    scan.angle_increment = 1.5 * core::kPi / 269.0;
    scan.range_min = 0.05;
    scan.range_max = 10.0;
    scan.ranges.assign(270, INFINITY);
    auto sc = check();
    sc.set_obstacles(&scan, Pose2(), Pose2(), empty);
    CHECK(sc.visible(Vec2(1.0, 0.0)));
    CHECK(sc.visible(Vec2(0.0, -1.0)));
    CHECK_FALSE(sc.visible(Vec2(-1.0, 0.0)));
    CHECK_FALSE(sc.visible(Vec2(-1.0, 1.0)));  // 135 deg: the field's edge, inside the 20 deg margin
    const Vec2 turned = sc.nearest_visible(Vec2(-1.0, 0.05));
    CHECK(std::atan2(turned.y(), turned.x()) == Approx(core::deg_to_rad(115.0)).margin(1e-9));
    // A walker coming head-on: the step away is sideways or back at 45 deg at most, never straight back.
    const std::vector<planning::MovingZone> people{person(Vec2(2.0, 0.0), Vec2(-1.0, 0.0))};
    const auto s = sc.safest(Pose2(), Twist2{}, people);
    REQUIRE(std::hypot(s.cmd.vx, s.cmd.vy) > 0.0);
    CHECK(sc.visible(Vec2(s.cmd.vx, s.cmd.vy)));
    // The same walker with walls 0.45 m to both sides (on the map): no sideways step, the robot brakes.
    core::LaserScan corridor = scan;
    for (std::size_t i = 0; i < corridor.size(); ++i) {
        const double a = corridor.angle(i);
        if (std::abs(std::sin(a)) > 0.05) corridor.ranges[i] = static_cast<float>(0.45 / std::abs(std::sin(a)));
    }
    costmap::Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    for (unsigned x = 0; x < 100; ++x) {
        map.set_cost(x, 59, costmap::cost::lethal);  // y = 0.475 m
        map.set_cost(x, 40, costmap::cost::lethal);  // y = -0.475 m
    }
    auto walled = check();
    walled.set_static_map(&map);
    walled.set_obstacles(&corridor, Pose2(), Pose2(), empty);
    const auto b = walled.safest(Pose2(), Twist2{}, people);
    CHECK(b.cmd.vy == 0.0);
}

TEST_CASE("safety: when someone walks into a braking robot, it steps out of their way") {
    auto sc = check();
    const costmap::Costmap2D empty;
    sc.set_obstacles(nullptr, Pose2(), Pose2(), empty);
    // At rest, a walker 1.2 m ahead at 1.2 m/s: braking (standing) does not keep them off.
    const std::vector<planning::MovingZone> people{person(Vec2(1.2, 0.0), Vec2(-1.2, 0.0))};
    const auto v = sc.filter(Pose2(), Twist2{}, Twist2{}, people);
    CHECK(v.cut);
    CHECK(std::hypot(v.cmd.vx, v.cmd.vy) > 0.0);
    CHECK(v.cmd.vx <= 1e-9);  // away or aside, never towards them
    // Far enough that standing keeps them off: standing stays.
    const std::vector<planning::MovingZone> later{person(Vec2(5.0, 0.0), Vec2(-1.2, 0.0))};
    CHECK_FALSE(sc.filter(Pose2(), Twist2{}, Twist2{}, later).cut);
}

TEST_CASE("safety: invalid limits throw") {
    nav::SafetyLimits l;
    l.acc_x = 0.0;
    CHECK_THROWS_WITH(nav::SafetyCheck(nav::SafetyParams{}, l), Catch::Contains("acc_x"));
    nav::SafetyParams p;
    p.look_ahead = -1.0;
    CHECK_THROWS_WITH(nav::SafetyCheck(p, nav::SafetyLimits{}), Catch::Contains("look_ahead"));
}
