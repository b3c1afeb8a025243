#pragma once
/// \file
/// What one episode will take in memory, estimated from the scenario alone before anything is built, so
/// that a valid-looking scenario asking for minutes and gigabytes (a 1000 m square world at 0.05 m: 4e8
/// cells, 6.6 GB) is refused with a clear message instead of running out of memory half-way.
///
/// The estimate has three parts:
/// - grids: the planner map built from world.bounds at world.resolution (padded by 0.2 m on each side,
///   as sim::World::static_map) costs kBytesPerGlobalCell per cell: eight one-byte grids (the world's,
///   the result's and the navigator's static map, the global costmap's master, static and obstacle grids,
///   the map the planner plans on, the planner's padded copy) and the planner's 8-byte potential, 16 bytes,
///   plus about 2 bytes of scratch (measured); the rolling local costmap's cells are counted the same way;
/// - logs: per control tick (duration x control_rate), the trajectory sample, two SII samples, and per
///   person their logged state and planned radius, plus the figures' text; with
///   RunnerParams::record_diagnostics also the navigator's diagnostics and their copy in the replay (see
///   diagnostic_bytes_per_tick);
/// - a fixed base (the program, the leg model, Box2D, the DWA fields).
/// docs/robustness.md gives the measured peak resident memory next to the estimate.

#include <cstddef>
#include <string>

#include "emonav/sim/runner.hpp"
#include "emonav/sim/scenario.hpp"

namespace emonav::sim {

/// [bytes] per cell of the global grid: the 17 measured (16.7-16.9, Release, 1e6-1.6e7 cells) before the
/// navigator kept its own copy of the static map (SafetyParams::unmapped_margin), plus that byte.
inline constexpr double kBytesPerGlobalCell = 18.0;
/// [bytes] the fixed part; measured 11 MiB peak for a 50 m world without people, rounded up.
inline constexpr double kBaseEpisodeBytes = 16.0 * 1024.0 * 1024.0;

/// Perceived people per tick the diagnostics estimate allows beyond the scenario's people (false tracks of
/// the detector). Engineering choice.
inline constexpr double kExtraTracksEstimate = 2.0;
/// Vertices of a global plan the diagnostics estimate allows (RunResult::plans holds a plan's vertices;
/// the paper and example scenarios' plans have 2 to 6). Engineering choice, generous.
inline constexpr double kPlanVerticesEstimate = 32.0;

/// [bytes] per control tick of the navigator's diagnostics when params.record_diagnostics (0 otherwise):
/// the NavTickLog, the chosen local trajectory (ceil(dwa.sim_time / dwa.sim_granularity) + 1 poses),
/// (people + kExtraTracksEstimate) predicted zones, and one new plan of kPlanVerticesEstimate vertices
/// (at most one replan per tick); each also as it is copied into report::ReplayData (the predicted
/// positions every kReplayPredictionStep) and written into replay.html (8 characters a number).
double diagnostic_bytes_per_tick(const Scenario& scenario, const RunnerParams& params);

/// The parts of an episode's estimated memory.
struct MemoryEstimate {
    double global_cells = 0.0;              ///< cells of the global grid
    double local_cells = 0.0;               ///< cells of the rolling local costmap
    double ticks = 0.0;                     ///< control ticks at most (duration x control_rate)
    double grid_bytes = 0.0;                ///< [bytes] (global + local cells) x kBytesPerGlobalCell
    double log_bytes = 0.0;                 ///< [bytes] the per-tick logs and figures, diagnostic_bytes included
    double diagnostic_bytes = 0.0;          ///< [bytes] of log_bytes: ticks x diagnostic_bytes_per_tick
    double base_bytes = kBaseEpisodeBytes;  ///< [bytes]
    /// [bytes] the whole estimate.
    double total_bytes() const { return grid_bytes + log_bytes + base_bytes; }
    /// [MiB] the whole estimate.
    double total_mib() const { return total_bytes() / (1024.0 * 1024.0); }
};

/// Estimates the memory of running `scenario` with `params` (the scenario's overrides already applied).
/// Pure arithmetic on the scenario's numbers; never allocates in proportion to them. Thread-safe.
MemoryEstimate estimate_episode_memory(const Scenario& scenario, const RunnerParams& params);

/// Throws emonav::Error naming the scenario's file, the estimate and its largest part, the limit
/// params.memory_limit_mib and how to raise it, when the estimate exceeds the limit.
void require_memory_within_limit(const Scenario& scenario, const RunnerParams& params);

}  // namespace emonav::sim
