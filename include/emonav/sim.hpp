#pragma once
/// \file
/// Umbrella header of emonav::sim (link emonav::sim): the world, scenarios and the closed loop.
#include "emonav/sim/body_params.hpp"
#include "emonav/sim/initial_overlap.hpp"
#include "emonav/sim/laser_params.hpp"
#include "emonav/sim/memory_estimate.hpp"
#include "emonav/sim/replay.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav/sim/scenario.hpp"
#include "emonav/sim/straight_driver.hpp"
#include "emonav/sim/world.hpp"
