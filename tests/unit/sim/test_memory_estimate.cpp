// The memory estimate of an episode: the arithmetic on known numbers, the limit and its override, and the
// Runner refusing before it builds anything. (The estimate against a measured peak is a CLI test.)
#include <catch2/catch.hpp>

#include <chrono>
#include <string>

#include "emonav/report/replay.hpp"
#include "emonav/sim/memory_estimate.hpp"
#include "emonav/sim/replay.hpp"
#include "emonav/sim/runner.hpp"
#include "test_paths.hpp"

using namespace emonav;

namespace {

sim::Scenario world(double size_x, double size_y, double resolution) {
    sim::Scenario s;
    s.name = "big";
    s.source = "big.yaml";
    s.bounds_min = core::Vec2(0, 0);
    s.bounds_max = core::Vec2(size_x, size_y);
    s.map_resolution = resolution;
    s.robot_start = core::Pose2(1, 1, 0);
    s.goal = core::Pose2(size_x - 1, size_y - 1, 0);
    return s;
}

}  // namespace

TEST_CASE("memory estimate: cells, logs and base add up") {
    sim::Scenario s = world(100.0, 50.0, 0.5);
    s.duration = 60.0;
    s.control_rate = 10.0;
    s.people.resize(2);
    const sim::RunnerParams rp;  // local_size 6 m
    const sim::MemoryEstimate e = sim::estimate_episode_memory(s, rp);
    CHECK(e.global_cells == 201.0 * 101.0);  // (100 + 0.4) / 0.5 rounded up, times (50 + 0.4) / 0.5
    CHECK(e.local_cells == 12.0 * 12.0);
    CHECK(e.grid_bytes == (201.0 * 101.0 + 144.0) * sim::kBytesPerGlobalCell);
    CHECK(e.ticks == 601.0);
    const double per_tick = double(sizeof(sim::TickSample)) + 2.0 * double(sizeof(metrics::SiiSample)) +
                            2.0 * double(sizeof(proxemics::Person) + sizeof(double)) + 4.0 * 64.0;
    CHECK(e.log_bytes == Approx(601.0 * per_tick));
    CHECK(e.total_bytes() == Approx(e.grid_bytes + e.log_bytes + sim::kBaseEpisodeBytes));
}

TEST_CASE("memory estimate: the issue's 1000 m world is refused; the limit can be raised") {
    const sim::Scenario huge = world(1000.0, 1000.0, 0.05);
    const sim::RunnerParams rp;
    const double mib = sim::estimate_episode_memory(huge, rp).total_mib();
    CHECK(mib > 6000.0);  // 4.0e8 cells: measured 6.6 GB in the issue
    CHECK(mib < 7000.0);
    CHECK_THROWS_WITH(sim::require_memory_within_limit(huge, rp),
                      Catch::StartsWith("big.yaml: memory estimate: needs about 6") &&
                          Catch::Contains("above the limit of 2048 MiB") && Catch::Contains("runner.memory_limit_mib"));
    sim::RunnerParams raised = rp;
    raised.apply_overrides({{"runner.memory_limit_mib", "8192"}}, "big.yaml");
    CHECK(raised.memory_limit_mib == 8192.0);
    CHECK_NOTHROW(sim::require_memory_within_limit(huge, raised));
    CHECK_THROWS_WITH(raised.apply_overrides({{"runner.memory_limit_mib", "0"}}, "big.yaml"),
                      Catch::Contains("memory_limit_mib"));
    // Logs count too: a day at 1 kHz with 50 people.
    sim::Scenario long_run = world(10.0, 10.0, 0.05);
    long_run.duration = 86400.0;
    long_run.control_rate = 1000.0;
    long_run.people.resize(50);
    CHECK_THROWS_WITH(sim::require_memory_within_limit(long_run, rp), Catch::Contains("logs"));
    CHECK_NOTHROW(sim::require_memory_within_limit(world(10.0, 10.0, 0.05), rp));
}

TEST_CASE("memory estimate: the Runner refuses before building anything") {
    sim::RunnerParams rp;
    rp.people_source = sim::PeopleSource::ground_truth;
    rp.navigator.local_controller = sim::LocalPlanner::follower;
    sim::Runner runner(rp);
    const auto t0 = std::chrono::steady_clock::now();
    CHECK_THROWS_WITH(runner.run(world(1000.0, 1000.0, 0.025)), Catch::Contains("memory estimate"));
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 1.0);
}

namespace {

/// [bytes] what a run's diagnostics take: the logs, their copy in the replay data and in the page's text.
double measured_diagnostic_bytes(const sim::RunResult& r) {
    double bytes = double(r.nav_log.size() * sizeof(sim::NavTickLog)) +
                   double(r.trajectory_poses.size() * sizeof(core::Pose2)) +
                   double(r.zone_log.size() * sizeof(planning::MovingZone));
    for (const planning::Path& p : r.plans) bytes += double(sizeof(planning::Path) + p.size() * sizeof(core::Pose2));
    report::ReplayData d = sim::replay_data(r);
    for (const report::ReplayTick& t : d.ticks) {
        bytes += double(t.global_plan.size() * sizeof(core::Vec2) + t.local_trajectory.size() * sizeof(core::Pose2));
        for (const report::ReplayTrack& tr : t.tracks)
            bytes += double(sizeof(report::ReplayTrack) + tr.predicted.size() * sizeof(core::Vec2));
    }
    const double page = double(report::replay_html(d).size());
    for (report::ReplayTick& t : d.ticks) {
        t.global_plan.clear();
        t.local_trajectory.clear();
        t.tracks.clear();
    }
    return bytes + page - double(report::replay_html(d).size());
}

}  // namespace

TEST_CASE("memory estimate: the navigator's diagnostics count when recorded, and bound a real run's") {
    const sim::Scenario sc = sim::load_scenario((test::source_dir() / "tests/data/replay_scene.yaml").string());
    sim::RunnerParams rp;
    rp.people_source = sim::PeopleSource::ground_truth;
    const sim::MemoryEstimate off = sim::estimate_episode_memory(sc, rp);
    CHECK(off.diagnostic_bytes == 0.0);
    CHECK(sim::diagnostic_bytes_per_tick(sc, rp) == 0.0);
    rp.record_diagnostics = true;
    const sim::MemoryEstimate on = sim::estimate_episode_memory(sc, rp);
    CHECK(on.diagnostic_bytes == Approx(on.ticks * sim::diagnostic_bytes_per_tick(sc, rp)));
    CHECK(on.log_bytes == Approx(off.log_bytes + on.diagnostic_bytes));
    CHECK(sim::diagnostic_bytes_per_tick(sc, rp) > 2000.0);  // 35 trajectory poses alone take 1.7 KB
    const sim::RunResult r = sim::Runner(rp).run(sc);
    const double measured = measured_diagnostic_bytes(r);
    INFO("measured " << measured << " bytes over " << r.ticks.size() << " ticks, estimate " << on.diagnostic_bytes
                     << " over " << on.ticks);
    CHECK(measured > 0.0);
    CHECK(measured <= on.diagnostic_bytes);
    CHECK(measured / double(r.ticks.size()) <= sim::diagnostic_bytes_per_tick(sc, rp));  // per tick, too
}
