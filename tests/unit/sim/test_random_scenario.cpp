// The soak generator: deterministic per seed, valid, within its ranges, and varied.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iterator>
#include <set>
#include <vector>

#include "emonav/sim.hpp"
#include "emonav_harness/random_scenario.hpp"
#include "emonav_harness/soak.hpp"

using namespace emonav;

TEST_CASE("random scenarios are deterministic per seed and valid") {
    sim::RandomScenarioParams p;
    std::set<std::size_t> people_counts;
    std::set<int> emotions, behaviours;
    int with_furniture = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const sim::Scenario a = sim::random_scenario(seed, p);
        const sim::Scenario b = sim::random_scenario(seed, p);
        REQUIRE_NOTHROW(a.validate());
        CHECK(a.name == "random_" + std::to_string(seed));
        REQUIRE(a.people.size() == b.people.size());
        for (std::size_t i = 0; i < a.people.size(); ++i) {
            CHECK(a.people[i].start.position == b.people[i].start.position);
            CHECK(a.people[i].emotion == b.people[i].emotion);
        }
        const double w = a.bounds_max.x() - a.bounds_min.x(), h = a.bounds_max.y() - a.bounds_min.y();
        CHECK(w >= p.min_room_size);
        CHECK(w <= p.max_room_size);
        CHECK(h >= p.min_room_size);
        CHECK(h <= p.max_room_size);
        CHECK(static_cast<int>(a.people.size()) >= p.min_people);
        CHECK(static_cast<int>(a.people.size()) <= p.max_people);
        for (const auto& person : a.people) {
            // Nobody starts within the clearance of the robot's start or goal.
            CHECK((person.start.position - a.robot_start.position).norm() >= p.clearance);
            CHECK((person.start.position - a.goal.position).norm() >= p.clearance);
            CHECK(person.emotion != proxemics::Emotion::unknown);
            emotions.insert(static_cast<int>(person.emotion));
            behaviours.insert(static_cast<int>(person.behaviour));
        }
        for (const auto& f : a.furniture) CHECK((f.center - a.robot_start.position).norm() >= p.clearance);
        people_counts.insert(a.people.size());
        if (!a.furniture.empty()) ++with_furniture;
    }
    CHECK(people_counts.size() >= 10);  // varied, not one family
    CHECK(emotions.size() == 3);
    CHECK(behaviours.size() == 3);
    CHECK(with_furniture > 20);
    const bool differ = sim::random_scenario(1, p).bounds_max != sim::random_scenario(2, p).bounds_max;
    CHECK(differ);
}

TEST_CASE("a room too full for min_people gives up furniture or boxes until they fit") {
    // Soak seed 2's episode 124: its boxes and furniture left no free spot for the one person it needs.
    sim::SoakParams soak;
    const std::uint64_t seed = sim::soak_episode_seed(2, 123);
    REQUIRE(seed == 554505383012072ull);
    sim::RandomScenarioParams p = soak.generator;
    p.min_people = 1;
    sim::Scenario sc;
    REQUIRE_NOTHROW(sc = sim::random_scenario(seed, p));
    REQUIRE_NOTHROW(sc.validate());
    CHECK(sc.people.size() >= 1);
    // Without people wanted, nothing is given up: the same room with more clutter.
    p.min_people = 0;
    p.max_people = 0;
    const sim::Scenario cluttered = sim::random_scenario(seed, p);
    CHECK(cluttered.obstacles.size() + cluttered.furniture.size() > sc.obstacles.size() + sc.furniture.size());
}

TEST_CASE("random scenario params validate") {
    sim::RandomScenarioParams p;
    p.max_people = 0;
    CHECK_THROWS_WITH(sim::random_scenario(1, p),
                      Catch::Contains("RandomScenarioParams") && Catch::Contains("max_people"));
    p = {};
    p.min_room_size = 2.0;
    CHECK_THROWS_WITH(p.validate(), Catch::Contains("min_room_size"));
    sim::SoakParams s;
    s.jobs = 0;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("SoakParams") && Catch::Contains("jobs"));
}

TEST_CASE("soak seeds: a hash of (seed, k), so different soak seeds share no episodes") {
    std::set<std::uint64_t> one, two;
    for (int k = 0; k < 40; ++k) {
        one.insert(sim::soak_episode_seed(1, k));
        two.insert(sim::soak_episode_seed(2, k));
        CHECK(sim::soak_episode_seed(1, k) < (std::uint64_t(1) << 53));  // exact in JSON and YAML
        CHECK(sim::soak_episode_seed(1, k) == sim::soak_episode_seed(1, k));
    }
    CHECK(one.size() == 40);
    CHECK(two.size() == 40);
    std::vector<std::uint64_t> common;
    std::set_intersection(one.begin(), one.end(), two.begin(), two.end(), std::back_inserter(common));
    CHECK(common.empty());  // seed + k shared 39 of 40
    // The soak runs exactly these seeds, in order.
    sim::SoakParams sp;
    sp.scenarios = 2;
    sp.seed = 5;
    sp.generator.duration = 1.0;
    sp.generator.max_people = 1;
    sim::RunnerParams rp;
    rp.people_source = sim::PeopleSource::ground_truth;
    rp.navigator.local_controller = sim::LocalPlanner::follower;
    const sim::SoakReport r = sim::run_soak(sp, rp, perception::RandomForest());
    CHECK(r.episodes[0].seed == sim::soak_episode_seed(5, 0));
    CHECK(r.episodes[1].seed == sim::soak_episode_seed(5, 1));
}

TEST_CASE("a soak of three episodes ends every episode and counts consistently") {
    sim::SoakParams sp;
    sp.scenarios = 3;
    sp.seed = 11;
    sp.generator.duration = 10.0;
    sp.generator.max_people = 6;
    sim::RunnerParams rp;
    rp.people_source = sim::PeopleSource::ground_truth;
    rp.navigator.local_controller = sim::LocalPlanner::follower;
    const sim::SoakReport r = sim::run_soak(sp, rp, perception::RandomForest());
    REQUIRE(r.episodes.size() == 3);
    CHECK(r.reached_goal + r.time_limit == 3);
    int people = 0;
    for (const auto& e : r.episodes) {
        CHECK(e.sim_time_s <= sp.generator.duration + 1e-6);
        CHECK((e.reached_goal || e.sim_time_s >= sp.generator.duration - 0.2));
        people += e.people;
    }
    CHECK(r.people_by_emotion[0] + r.people_by_emotion[1] + r.people_by_emotion[2] <= people);
    for (int i = 0; i < 3; ++i) CHECK(r.zone_violations_by_emotion[i] <= r.people_by_emotion[i]);
    // Two jobs give the same episodes.
    sp.jobs = 2;
    const sim::SoakReport r2 = sim::run_soak(sp, rp, perception::RandomForest());
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(r2.episodes[k].reached_goal == r.episodes[k].reached_goal);
        CHECK(r2.episodes[k].sim_time_s == r.episodes[k].sim_time_s);
        CHECK(r2.episodes[k].people_collisions == r.episodes[k].people_collisions);
    }
}
