#pragma once
/// \file
/// An episode's record as replay data (report::ReplayData): the one place that maps what the closed loop
/// recorded to what the replay page shows.

#include <string>

#include "emonav/report/replay.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim {

/// [s] the spacing in time of a perceived person's predicted positions on the replay page.
inline constexpr double kReplayPredictionStep = 0.25;

/// The replay of `result`: the world's outlines and bounds, the goal and its tolerance, the robot's
/// radius and poses, per person the id, TRUE emotion, age, true zone and body radius, and per tick their
/// position, velocity and planned zone radius, SII with the true zones and the running collision count.
/// With the navigator's diagnostics (RunResult::nav_log, RunnerParams::record_diagnostics) each tick also
/// has the global plan followed (the vertices of RunResult::plans), the chosen local trajectory (exactly
/// RunResult::trajectory_poses' range) and one track per predicted zone (its position and radius at t = 0
/// and, for a moving zone, its centre every kReplayPredictionStep and at RunResult::local_horizon_s); the
/// last tick, at which the navigator does not run, repeats the one before (as its planned radii do).
/// Without them those parts stay empty. Throws emonav::Error naming the field when the result's logs do
/// not match its ticks, or a diagnostic range lies outside its log.
report::ReplayData replay_data(const RunResult& result);

/// One line describing the outcome: goal, time, path length, minimum distance, max SII, collisions.
std::string outcome_line(const RunResult& result);

}  // namespace emonav::sim
