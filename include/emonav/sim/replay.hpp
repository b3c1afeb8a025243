#pragma once
/// \file
/// An episode's record as replay data (report::ReplayData): the one place that maps what the closed loop
/// recorded to what the replay page shows.

#include <string>

#include "emonav/report/replay.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim {

/// The replay of `result`: the world's outlines and bounds, the goal and its tolerance, the robot's
/// radius and poses, per person the id, TRUE emotion, age, true zone and body radius, and per tick their
/// position, velocity and planned zone radius, SII with the true zones and the running collision count.
/// The global plan, local trajectory and perceived people stay empty (RunResult does not record them).
/// Throws emonav::Error naming the field when the result's logs do not match its ticks.
report::ReplayData replay_data(const RunResult& result);

/// One line describing the outcome: goal, time, path length, minimum distance, max SII, collisions.
std::string outcome_line(const RunResult& result);

}  // namespace emonav::sim
