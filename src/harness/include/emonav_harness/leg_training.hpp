#pragma once
/// \file
/// Labelled scans from scenarios (the robot driving straight at its goal), and a leg forest trained on
/// them in-process: the simulator's own leg model when no trained model file is at hand.

#include <functional>
#include <vector>

#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/sim/scenario.hpp"
#include "emonav/sim/world.hpp"
#include "emonav_harness/scan_recording.hpp"

namespace emonav::sim {

/// Records every scenario's scans (one recording each) and trains a forest with the perception training
/// recipe (perception::LegTrainingParams defaults: the `emonav legs train` defaults, threshold calibrated
/// on held-out scenarios) with `trees` trees and `seed`. Deterministic.
perception::RandomForest train_leg_forest(const std::vector<Scenario>& scenarios, int trees = 30,
                                          std::uint64_t seed = 42);

}  // namespace emonav::sim
