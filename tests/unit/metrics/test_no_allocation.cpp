// Counts heap allocations around EpisodeRecorder::record to check the no-allocation-per-step contract.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "emonav/metrics/episode.hpp"

// AddressSanitizer owns operator new/delete (mixing them with a replacement is reported as a mismatch), so
// the counting replacement and these tests are compiled only without it.
#if !defined(__SANITIZE_ADDRESS__)
namespace {
std::atomic<long>& allocation_count() {
    static std::atomic<long> count{0};
    return count;
}
}  // namespace

void* operator new(std::size_t size) {
    allocation_count().fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {
long allocations_over_episode(emonav::metrics::ClearanceBackend backend, emonav::metrics::EpisodeMetrics& result) {
    namespace m = emonav::metrics;
    m::EpisodeParams p;
    p.reserve_people = 8;
    p.reserve_steps = 200;
    p.robot.shape = m::RobotShape::box;
    p.clearance_backend = backend;
    m::EpisodeRecorder rec(p);
    std::vector<m::HumanState> people(5);
    for (int i = 0; i < 5; ++i) {
        people[i].id = i;
        people[i].position = emonav::core::Vec2(1.0 * i, 0.7);
        people[i].personal_distance = 0.5 + 0.25 * i;
        people[i].velocity = emonav::core::Vec2(0.1, 0.0);
    }
    std::vector<emonav::proxemics::Person> persons(3);
    for (int i = 0; i < 3; ++i) {
        persons[i].id = 10 + i;
        persons[i].position = emonav::core::Vec2(0.5 * i, -0.6);
    }
    rec.record(0.0, emonav::core::Pose2(-1.0, 0.0, 0.0), people);  // first sight of everyone
    rec.record(0.05, emonav::core::Pose2(-1.0, 0.0, 0.0), persons);
    const long before = allocation_count().load();
    for (int k = 2; k < 150; ++k) {
        const emonav::core::Pose2 pose(-1.0 + 0.03 * k, 0.01 * k, 0.02 * k);
        if (k % 2) rec.record(0.05 * k, pose, people);
        else rec.record(0.05 * k, pose, persons);
    }
    const long after = allocation_count().load();
    result = rec.metrics();
    return after - before;
}
}  // namespace

TEST_CASE("EpisodeRecorder record allocates nothing within its reserve with the analytic backend") {
    emonav::metrics::EpisodeMetrics analytic, fcl;
    CHECK(allocations_over_episode(emonav::metrics::ClearanceBackend::analytic, analytic) == 0);
    // FCL's narrowphase allocates internally; emonav adds nothing on top (bounded per query).
    const long fcl_allocs = allocations_over_episode(emonav::metrics::ClearanceBackend::fcl, fcl);
    CHECK(fcl_allocs <= 6L * (74 * 5 + 74 * 3));
    CHECK(fcl.min_surface_distance_m == Approx(analytic.min_surface_distance_m).margin(1e-4));
    CHECK(fcl.collisions == analytic.collisions);
    CHECK(fcl.max_sii_true == analytic.max_sii_true);
}

TEST_CASE("Clearance query allocations are bounded for FCL and zero for the analytic backend") {
    namespace m = emonav::metrics;
    m::ClearanceChecker c;
    c.query(emonav::core::Pose2(0, 0, 0), emonav::core::Vec2(1, 0), 0.3);
    long before = allocation_count().load();
    c.query(emonav::core::Pose2(0, 0, 0), emonav::core::Vec2(1, 0), 0.3);
    const long far = allocation_count().load() - before;
    CHECK(far <= 6);
    before = allocation_count().load();
    c.query(emonav::core::Pose2(0, 0, 0), emonav::core::Vec2(0.3, 0), 0.3);
    const long overlap = allocation_count().load() - before;
    CHECK(overlap <= 6);
    m::ClearanceChecker analytic(m::RobotBodyParams{}, m::ClearanceBackend::analytic);
    before = allocation_count().load();
    analytic.query(emonav::core::Pose2(0, 0, 0), emonav::core::Vec2(0.3, 0), 0.3);
    CHECK(allocation_count().load() - before == 0);
}
#endif  // !__SANITIZE_ADDRESS__
