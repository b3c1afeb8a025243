// SocialNavigator as a robot codebase uses it: goals, statuses, bad input, the recovery ladder through a
// zone that fills a passage, no path, a silent sensor.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "emonav/core/error.hpp"
#include "emonav/perception/leg_features.hpp"
#include "emonav/perception/random_forest.hpp"
#include "nav_test_world.hpp"

using namespace nav_test;
using emonav::nav::NavigatorParams;
using emonav::nav::NavStatus;
using emonav::nav::SocialNavigator;
using emonav::proxemics::Emotion;

TEST_CASE("navigator: idle without a goal, then drives to it on an empty map") {
    SocialNavigator nav(room(8.0, 5.0), NavigatorParams{});
    emonav::nav::NavigatorInput in;
    in.robot_pose = Pose2(1.0, 2.5, 0.0);
    in.sensor_pose = in.robot_pose;
    const auto& idle = nav.tick(in);
    CHECK(idle.status == NavStatus::idle);
    CHECK(idle.cmd.speed() == 0.0);
    nav.set_goal(Pose2(6.5, 2.5, 0.0));
    const Run run = drive(nav, Pose2(1.0, 2.5, 0.0), {}, 400);
    CHECK(run.reached);
    CHECK(nav.stats().replans >= 1);
    CHECK(nav.output().plan != nullptr);
    CHECK((run.poses.back().position - Vec2(6.5, 2.5)).norm() <= nav.params().goal_tolerance + 1e-9);
}

TEST_CASE("navigator: a known angry person's zone is kept, an unknown one plans as neutral") {
    auto pass = [](Emotion e) {
        SocialNavigator nav(room(8.0, 5.0), NavigatorParams{});
        nav.set_goal(Pose2(6.5, 2.0, 0.0));
        return drive(nav, Pose2(1.0, 2.0, 0.0), {person(1, Vec2(3.75, 2.5), e)}, 600);
    };
    const Run angry = pass(Emotion::angry), unknown = pass(Emotion::unknown);
    CHECK(angry.reached);
    CHECK(unknown.reached);
    CHECK(angry.least_distance >= 1.5);
    CHECK(unknown.least_distance >= 1.0);
    CHECK(unknown.least_distance < 1.5);
}

TEST_CASE("navigator: bad input throws naming the field, and changes nothing") {
    SocialNavigator nav(room(8.0, 5.0), NavigatorParams{});
    nav.set_goal(Pose2(6.5, 2.5, 0.0));
    emonav::nav::NavigatorInput in;
    in.time = 1.0;
    in.robot_pose = Pose2(1.0, 2.5, 0.0);
    in.sensor_pose = in.robot_pose;
    nav.tick(in);
    const long ticks = nav.stats().ticks;
    in.time = 0.5;
    CHECK_THROWS_WITH(nav.tick(in), Catch::Contains("time"));
    in.time = 1.1;
    in.robot_pose = Pose2(NAN, 2.5, 0.0);
    CHECK_THROWS_WITH(nav.tick(in), Catch::Contains("robot_pose"));
    in.robot_pose = Pose2(1.0, 2.5, 0.0);
    std::vector<emonav::proxemics::Person> people{person(1, Vec2(3.0, 2.0), Emotion::happy)};
    people[0].emotion_confidence = 2.0;
    in.people = &people;
    CHECK_THROWS_WITH(nav.tick(in), Catch::Contains("emotion_confidence"));
    CHECK(nav.stats().ticks == ticks);
    CHECK_THROWS_WITH(nav.set_goal(Pose2(NAN, 0.0, 0.0)), Catch::Contains("goal"));
    NavigatorParams bad;
    bad.recovery.shrink_step = -0.1;
    CHECK_THROWS_WITH(SocialNavigator(room(8.0, 5.0), bad), Catch::Contains("shrink_step"));
}

TEST_CASE("navigator: a zone that fills a doorway is shrunk step by step, no further than the geometry needs") {
    // A wall at x = 4 with a 1.2 m doorway at y in [2.4, 3.6]; a known angry person 1 m from its centre.
    auto map = room(8.0, 6.0);
    wall(map, Vec2(3.95, 0.0), Vec2(4.05, 2.4));
    wall(map, Vec2(3.95, 3.6), Vec2(4.05, 6.0));
    SocialNavigator nav(map, NavigatorParams{});
    nav.set_goal(Pose2(7.0, 3.0, 0.0));
    const Vec2 at(3.4, 3.8);
    const Run run = drive(nav, Pose2(1.0, 3.0, 0.0), {person(1, at, Emotion::angry)}, 900);
    CHECK(run.reached);
    CHECK(nav.stats().zone_shrink_steps >= 1);
    CHECK(nav.stats().zone_shrunk_time_s > 0.0);
    CHECK(nav.stats().max_zone_shrink_m <= 1.5 - (0.3 + 0.2 + 0.15) + 1e-9);  // never below the floor
    CHECK(run.least_distance >= 0.3 + 0.2 + 0.15 - 0.05);
    CHECK(run.least_distance < 1.5);  // the deliberate violation the geometry forces
    CHECK(std::count(run.statuses.begin(), run.statuses.end(), NavStatus::shrinking) > 0);
}

TEST_CASE("navigator: a goal behind a closed wall reports no_path and stops") {
    auto map = room(8.0, 5.0);
    wall(map, Vec2(3.95, 0.0), Vec2(4.05, 5.0));
    SocialNavigator nav(map, NavigatorParams{});
    nav.set_goal(Pose2(6.5, 2.5, 0.0));
    const Run run = drive(nav, Pose2(1.0, 2.5, 0.0), {}, 30);
    CHECK_FALSE(run.reached);
    CHECK(run.statuses.back() == NavStatus::no_path);
    CHECK(nav.output().cmd.speed() == 0.0);
    CHECK(nav.stats().no_path_time_s > 0.0);
}

TEST_CASE("navigator: with the leg detector and no scan the robot stops with sensor_timeout") {
    // A two-tree forest on a trivial data set: enough to build a detector.
    emonav::perception::TrainingSet data;
    data.dims = emonav::perception::kLegFeatureCount;
    std::vector<float> row(data.dims, 0.0f);
    for (int i = 0; i < 8; ++i) {
        row[0] = static_cast<float>(i);
        data.add(row.data(), i >= 4 ? 1 : 0);
    }
    emonav::perception::ForestParams fp;
    fp.trees = 2;
    const auto forest = emonav::perception::RandomForest::train(data, fp);
    SocialNavigator nav(room(8.0, 5.0), NavigatorParams{}, forest);
    nav.set_goal(Pose2(6.5, 2.5, 0.0));
    emonav::nav::NavigatorInput in;
    in.robot_pose = Pose2(1.0, 2.5, 0.0);
    in.sensor_pose = in.robot_pose;
    in.velocity = Twist2{0.3, 0.0, 0.0};
    const auto& out = nav.tick(in);
    CHECK(out.status == NavStatus::sensor_timeout);
    CHECK(out.cmd.vx < 0.3);  // braking
}
