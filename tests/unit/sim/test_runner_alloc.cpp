// The closed loop does not allocate per tick once warmed up: allocations are counted between two progress
// reports of Runner::run (the callback runs inside the loop). This file replaces the global allocation
// functions of the test executable with counting ones (Box2D's own block allocator calls malloc
// directly and is not counted).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "emonav/sim.hpp"
#include "test_paths.hpp"

namespace {
std::atomic<long> g_allocations{0};  // test instrumentation only
}

// The replacements pair malloc with free; GCC cannot see that through the replaced operators.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
    ++g_allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    ++g_allocations;
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void* operator new(std::size_t size, std::align_val_t align) {
    ++g_allocations;
    const std::size_t a = static_cast<std::size_t>(align);
    if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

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
        if (at_start < 0 && f >= 0.25) at_start = g_allocations.load();
        if (at_end < 0 && f >= 0.55 && f < 1.0) at_end = g_allocations.load();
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
    p.local_planner = sim::LocalPlanner::follower;
    CHECK(steady_state_allocations("paper/angry_known.yaml", p) == 0);
}
