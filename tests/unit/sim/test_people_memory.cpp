// The navigator remembers a standing person whose track ends when the robot turns its 270 degree laser
// away from them (NavigatorParams::people_memory), and sees them as one person again when it turns back; a
// walker is believed to walk on at their last velocity for a while (walker_memory).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "emonav/nav.hpp"
#include "emonav/perception/default_model.hpp"
#include "emonav/sim.hpp"
#include "test_paths.hpp"

using namespace emonav;
using core::Vec2;

namespace {

// Turns the robot in place (0.8 rad/s) for `ticks` control periods and returns, per tick, how many of the
// navigator's people lie within 0.5 m of the standing person and whether the person is behind the laser.
std::vector<std::pair<int, bool>> turn_in_place(double people_memory, int ticks,
                                                const sim::PersonSpec* walker = nullptr, double walker_memory = 2.0) {
    sim::Scenario sc;
    sc.name = "memory";
    sc.bounds_min = Vec2(0, 0);
    sc.bounds_max = Vec2(10, 8);
    sc.robot_start = core::Pose2(4.0, 4.0, 0.0);
    sc.goal = core::Pose2(8.0, 6.5, 0.0);
    sc.laser.noise_std = 0.0;
    sim::PersonSpec p;
    p.id = 1;
    p.start = core::Pose2(Vec2(6.0, 4.0), core::kPi);
    sc.people.push_back(walker ? *walker : p);

    sim::RunnerParams rp;
    rp.navigator.people_memory = people_memory;
    rp.navigator.walker_memory = walker_memory;
    const nav::NavigatorParams np = sim::navigator_params(rp, sc);
    sim::World world(sc);
    auto forest = perception::RandomForest::load((test::source_dir() / "models/legs_default.forest").string(),
                                                 perception::kLegFeatureCount);
    nav::SocialNavigator navigator(world.static_map(), np, std::move(forest));
    navigator.set_goal(sc.goal);
    core::LaserScan scan;
    std::vector<std::pair<int, bool>> seen;
    for (int k = 0; k < ticks; ++k) {
        world.laser_scan(scan);
        nav::NavigatorInput in;
        in.time = world.time();
        in.robot_pose = world.robot_pose();
        in.velocity = world.robot_velocity();
        in.scan = &scan;
        in.sensor_pose = in.robot_pose.compose(sc.laser.mount);
        const nav::NavigatorOutput& out = navigator.tick(in);
        const Vec2 truth = world.people()[0].position;
        int near = 0;
        for (const nav::PlannedPerson& q : *out.people)
            if ((q.person.position - truth).norm() < 0.5) ++near;
        const Vec2 local = in.sensor_pose.to_local(truth);
        const bool behind = std::abs(std::atan2(local.y(), local.x())) > core::deg_to_rad(150.0);
        seen.emplace_back(near, behind);
        world.step(core::Twist2{0.0, 0.0, 0.8});  // turn in place, whatever the navigator wants
    }
    return seen;
}

}  // namespace

TEST_CASE("people memory: a standing person behind the laser stays planned, as one person when seen again") {
    const int ticks = 90;  // 9 s at 0.8 rad/s: once around and back in front
    const auto with = turn_in_place(30.0, ticks);
    const auto without = turn_in_place(0.0, ticks);
    int behind_ticks = 0, kept_behind = 0, lost_behind = 0, duplicates = 0, seen_in_front = 0;
    for (int k = 0; k < ticks; ++k) {
        const auto& [near_with, behind] = with[static_cast<std::size_t>(k)];
        if (near_with > 1) ++duplicates;
        if (!behind) {
            if (near_with == 1) ++seen_in_front;
            continue;
        }
        ++behind_ticks;
        if (near_with == 1) ++kept_behind;
        if (without[static_cast<std::size_t>(k)].first == 0) ++lost_behind;
    }
    REQUIRE(behind_ticks >= 10);             // the person was behind the laser for at least a second
    CHECK(kept_behind == behind_ticks);      // remembered the whole time
    CHECK(lost_behind >= behind_ticks / 2);  // without memory the track ends (0.8 s unseen)
    CHECK(duplicates == 0);                  // seen again, the memory gives way to the new track
    CHECK(seen_in_front > 30);
}

TEST_CASE("people memory: a walker behind the laser is believed to walk on, for walker_memory") {
    // Walking across the robot's front, 2 m away, at 0.8 m/s (no social forces: a constant velocity).
    sim::PersonSpec w;
    w.id = 1;
    w.start = core::Pose2(Vec2(6.0, 1.0), core::kPi / 2.0);
    w.behaviour = sim::Behaviour::waypoints;
    w.waypoints = {Vec2(6.0, 7.5)};
    w.speed = 0.8;
    const int ticks = 60;
    const auto with = turn_in_place(30.0, ticks, &w, 5.0);  // longer than the walker is out of view
    const auto without = turn_in_place(30.0, ticks, &w, 0.0);
    int behind_ticks = 0, kept_first_second = 0, kept_first_second_without = 0, lost = 0;
    for (int k = 0; k < ticks; ++k) {
        const auto& [near_with, behind] = with[static_cast<std::size_t>(k)];
        if (!behind) continue;
        ++behind_ticks;
        if (behind_ticks <= 10 && near_with == 1) ++kept_first_second;
        if (behind_ticks <= 10 && without[static_cast<std::size_t>(k)].first == 1) ++kept_first_second_without;
        if (without[static_cast<std::size_t>(k)].first == 0) ++lost;
    }
    REQUIRE(behind_ticks >= 10);
    // Where they really walk, within 0.5 m, for the first second out of view (the tracker's velocity is a
    // little off: 0.96 m/s for 0.8 in this run, so the belief drifts by about 0.16 m a second).
    CHECK(kept_first_second == 10);
    CHECK(kept_first_second_without < 10);  // the tracker's own coasting ends sooner
    CHECK(lost >= behind_ticks / 2);        // without walker memory the track ends
}
