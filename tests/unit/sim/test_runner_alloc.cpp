// The closed loop does not allocate per tick once warmed up: allocations are counted between two progress
// reports of Runner::run (the callback runs inside the loop). This file replaces the global allocation
// functions of the test executable with counting ones (Box2D's own block allocator calls malloc
// directly and is not counted).
#include <catch2/catch.hpp>

#include "counting_allocator.hpp"
#include "emonav/sim.hpp"
#include "test_paths.hpp"

namespace {
long allocations() { return emonav::test::allocation_count().load(); }
}  // namespace

using namespace emonav;

namespace {

// Allocations of the loop between 25 % and 55 % of a 20 s duration limit (5 s to 11 s, before any of these
// episodes reaches its goal), after the warm-up in which buffers grow to their working sizes.
long steady_state_allocations(const std::string& relative, const sim::RunnerParams& params) {
    sim::Scenario sc = sim::load_scenario((test::source_dir() / "examples/scenarios" / relative).string());
    sc.duration = 20.0;
    sim::Runner runner(params);
    long at_start = -1, at_end = -1;
    runner.run(sc, [&](double f) {
        if (at_start < 0 && f >= 0.25) at_start = allocations();
        if (at_end < 0 && f >= 0.55 && f < 1.0) at_end = allocations();
    });
    REQUIRE(at_start >= 0);
    REQUIRE(at_end >= 0);
    return at_end - at_start;
}

}  // namespace

TEST_CASE("the default loop does not allocate per tick") {
    CHECK(steady_state_allocations("paper/angry_known.yaml", {}) == 0);
    CHECK(steady_state_allocations("crossing.yaml", {}) == 0);
}

TEST_CASE("the loop with a noisy recogniser does not allocate per tick") {
    sim::RunnerParams p;
    p.emotion_accuracy = 0.85;
    CHECK(steady_state_allocations("paper/angry_known.yaml", p) == 0);
}

TEST_CASE("the ground truth follower loop does not allocate per tick") {
    sim::RunnerParams p;
    p.people_source = sim::PeopleSource::ground_truth;
    p.navigator.local_controller = sim::LocalPlanner::follower;
    CHECK(steady_state_allocations("paper/angry_known.yaml", p) == 0);
}
