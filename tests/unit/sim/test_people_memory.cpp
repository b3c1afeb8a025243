// The navigator remembers a standing person whose track ends when the robot turns its 270 degree laser
// away from them (NavigatorParams::people_memory), and sees them as one person again when it turns back.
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
std::vector<std::pair<int, bool>> turn_in_place(double people_memory, int ticks) {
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
    sc.people.push_back(p);

    sim::RunnerParams rp;
    rp.navigator.people_memory = people_memory;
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
    REQUIRE(behind_ticks >= 10);  // the person was behind the laser for at least a second
    CHECK(kept_behind == behind_ticks);      // remembered the whole time
    CHECK(lost_behind >= behind_ticks / 2);  // without memory the track ends (0.8 s unseen)
    CHECK(duplicates == 0);                  // seen again, the memory gives way to the new track
    CHECK(seen_in_front > 30);
}
