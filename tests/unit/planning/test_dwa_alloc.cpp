// Counts heap allocations made by DwaPlanner::compute in steady state. The replaced global operator new
// below only counts (and only while counting is switched on); it allocates through malloc as usual.
// AddressSanitizer replaces operator new itself, so under it this file compiles to nothing.
#include <catch2/catch.hpp>
#ifndef __SANITIZE_ADDRESS__

#include <atomic>
#include <cstdlib>
#include <new>

#include "dwa_test_world.hpp"

namespace {
std::atomic<long>& allocation_count() {
    static std::atomic<long> count{0};  // test instrumentation only
    return count;
}
std::atomic<bool>& counting() {
    static std::atomic<bool> on{false};  // test instrumentation only
    return on;
}
}  // namespace

void* operator new(std::size_t size) {
    if (counting().load(std::memory_order_relaxed)) allocation_count().fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace dwa_test;

TEST_CASE("DWA compute does not allocate in steady state") {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    paint_zone(map, Vec2(0.5, 0.6), 1.0);
    paint_disc(map, Vec2(2.0, -0.8), 0.2, 254);
    inflate(map, 0.3, 0.6);
    emonav::planning::Path path;
    for (int i = 0; i <= 140; ++i) path.poses.emplace_back(-3.5 + 0.05 * i, 0.0, 0.0);
    emonav::planning::DwaPlanner planner;
    emonav::planning::DwaResult r;
    Pose2 pose(-3.5, 0.0, 0.0);
    Twist2 v;
    long during = 0;
    int ok_cycles = 0;
    for (int i = 0; i < 300; ++i) {
        const bool measure = i >= 5;  // warm-up cycles may grow the buffers
        if (measure) {
            allocation_count() = 0;
            counting() = true;
        }
        planner.compute({pose, v}, path, map, r);
        if (measure) {
            counting() = false;
            during += allocation_count();
            if (allocation_count() > 0)
                WARN("cycle " << i << " allocs " << allocation_count() << " window " << r.window.width() << "x"
                              << r.window.height() << " status " << int(r.status));
        }
        if (r.status == emonav::planning::DwaStatus::ok) ++ok_cycles;
        if (r.status == emonav::planning::DwaStatus::goal_reached) break;
        pose = emonav::core::integrate(pose, r.cmd, 0.1);
        v = r.cmd;
    }
    CHECK(ok_cycles > 50);
    CHECK(during == 0);
}

#endif  // __SANITIZE_ADDRESS__
