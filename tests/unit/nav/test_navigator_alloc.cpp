// SocialNavigator::tick does not allocate once warm: people walking, scans every tick, replans, the DWA.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "counting_allocator.hpp"
#include "emonav/core/laser_scan.hpp"
#include "nav_test_world.hpp"

using namespace nav_test;

namespace {

// A 360-beam scan from `sensor` of the axis-aligned room [0, w] x [0, h] (walls only).
void room_scan(const Pose2& sensor, double w, double h, emonav::core::LaserScan& scan) {
    scan.angle_min = -emonav::core::kPi;
    scan.angle_increment = 2.0 * emonav::core::kPi / 360.0;
    scan.range_min = 0.05;
    scan.range_max = 10.0;
    scan.ranges.resize(360);
    for (int i = 0; i < 360; ++i) {
        const double a = sensor.yaw + scan.angle_min + i * scan.angle_increment;
        const double c = std::cos(a), s = std::sin(a);
        double r = 1e9;
        if (c > 1e-9) r = std::min(r, (w - 0.1 - sensor.x()) / c);
        if (c < -1e-9) r = std::min(r, (0.1 - sensor.x()) / c);
        if (s > 1e-9) r = std::min(r, (h - 0.1 - sensor.y()) / s);
        if (s < -1e-9) r = std::min(r, (0.1 - sensor.y()) / s);
        scan.ranges[static_cast<std::size_t>(i)] = r < scan.range_max ? static_cast<float>(r) : INFINITY;
    }
}

}  // namespace

TEST_CASE("navigator: no allocation per tick once warm") {
    emonav::nav::SocialNavigator nav(room(12.0, 6.0), emonav::nav::NavigatorParams{});
    nav.set_goal(Pose2(11.0, 3.0, 0.0));
    std::vector<emonav::proxemics::Person> people{
        person(1, Vec2(6.0, 1.0), emonav::proxemics::Emotion::angry),
        person(2, Vec2(9.0, 5.0), emonav::proxemics::Emotion::neutral, Vec2(-0.8, 0.0)),
        person(3, Vec2(3.0, 5.5), emonav::proxemics::Emotion::happy, Vec2(0.0, -0.6)),
    };
    emonav::core::LaserScan scan;
    Pose2 pose(1.0, 3.0, 0.0);
    Twist2 v;
    long during = 0;
    for (int k = 0; k < 160; ++k) {
        room_scan(pose, 12.0, 6.0, scan);
        emonav::nav::NavigatorInput in;
        in.time = 0.1 * k;
        in.robot_pose = pose;
        in.velocity = v;
        in.scan = &scan;
        in.sensor_pose = pose;
        in.people = &people;
        const long before = emonav::test::allocation_count().load();
        const auto& out = nav.tick(in);
        if (k >= 60) during += emonav::test::allocation_count().load() - before;
        v = out.cmd;
        pose = emonav::core::integrate(pose, v, 0.1);
        for (auto& p : people) p.position += 0.1 * p.velocity;
    }
    CHECK(nav.stats().replans >= 10);
    CHECK(during == 0);
}
