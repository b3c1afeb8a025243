// The memory estimate of one episode (see memory_estimate.hpp).
#include "emonav/sim/memory_estimate.hpp"

#include <cmath>
#include <cstdio>

#include "emonav/core/error.hpp"
#include "emonav/report/replay.hpp"
#include "emonav/sim/replay.hpp"

namespace emonav::sim {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;
/// [bytes] the figures' text per logged point (paths.svg and sii.svg: about 25-40 characters each).
constexpr double kFigureBytesPerPoint = 64.0;

/// Cells of a square or rectangle of `w` x `h` metres at `res`, as doubles (no overflow for any input).
double cells(double w, double h, double res) { return std::ceil(w / res) * std::ceil(h / res); }

/// [bytes] of replay.html's text per number (3 decimals, a sign, a separator).
constexpr double kPageBytesPerNumber = 8.0;

}  // namespace

double diagnostic_bytes_per_tick(const Scenario& sc, const RunnerParams& rp) {
    if (!rp.record_diagnostics) return 0.0;
    const planning::DwaParams& dwa = rp.navigator.dwa;
    const double poses = std::ceil(dwa.sim_time / dwa.sim_granularity - 1e-9) + 1.0;
    const double predicted = std::ceil(dwa.sim_time / kReplayPredictionStep - 1e-9);
    const double zones = static_cast<double>(sc.people.size()) + kExtraTracksEstimate;
    const double pose = sizeof(core::Pose2), point = sizeof(core::Vec2);
    const double trajectory = poses * (2.0 * pose + 3.0 * kPageBytesPerNumber);
    const double zone = sizeof(planning::MovingZone) + sizeof(report::ReplayTrack) +
                        predicted * (point + 2.0 * kPageBytesPerNumber) + 3.0 * kPageBytesPerNumber;
    const double plan = sizeof(planning::Path) + kPlanVerticesEstimate * (pose + point + 2.0 * kPageBytesPerNumber);
    return static_cast<double>(sizeof(NavTickLog)) + trajectory + zones * zone + plan;
}

MemoryEstimate estimate_episode_memory(const Scenario& sc, const RunnerParams& rp) {
    MemoryEstimate e;
    const double res = sc.map_resolution;
    const double pad = 0.2;  // sim::World::static_map pads the bounds by 0.2 m on each side
    e.global_cells =
        cells(sc.bounds_max.x() - sc.bounds_min.x() + 2 * pad, sc.bounds_max.y() - sc.bounds_min.y() + 2 * pad, res);
    e.local_cells = cells(rp.navigator.local_size, rp.navigator.local_size, res);
    e.grid_bytes = (e.global_cells + e.local_cells) * kBytesPerGlobalCell;

    e.ticks = std::ceil(sc.duration * sc.control_rate) + 1.0;
    const double people = static_cast<double>(sc.people.size());
    const double per_tick = static_cast<double>(sizeof(TickSample)) +
                            2.0 * static_cast<double>(sizeof(metrics::SiiSample)) +
                            people * static_cast<double>(sizeof(proxemics::Person) + sizeof(double)) +
                            (people + 2.0) * kFigureBytesPerPoint;
    e.diagnostic_bytes = e.ticks * diagnostic_bytes_per_tick(sc, rp);
    e.log_bytes = e.ticks * per_tick + e.diagnostic_bytes;
    return e;
}

void require_memory_within_limit(const Scenario& sc, const RunnerParams& rp) {
    const MemoryEstimate e = estimate_episode_memory(sc, rp);
    if (e.total_mib() <= rp.memory_limit_mib) return;
    char detail[512];
    std::snprintf(detail, sizeof detail,
                  "needs about %.0f MiB (grids %.0f MiB for %.3g cells at world.resolution %g m, logs %.0f MiB for "
                  "%.3g ticks of %zu people), above the limit of %.0f MiB; use a coarser world.resolution, "
                  "smaller world.bounds or a shorter duration, or raise the limit (overrides: "
                  "runner.memory_limit_mib, or emonav sim --memory-limit-mib)",
                  e.total_mib(), e.grid_bytes / kMiB, e.global_cells + e.local_cells, sc.map_resolution,
                  e.log_bytes / kMiB, e.ticks, sc.people.size(), rp.memory_limit_mib);
    throw Error((sc.source.empty() ? sc.name : sc.source) + ": memory estimate: " + detail);
}

}  // namespace emonav::sim
