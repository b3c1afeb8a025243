#pragma once
/// \file
/// Umbrella header of emonav::sim (link emonav::sim).
#include "emonav/sim/body_params.hpp"
#include "emonav/sim/laser_params.hpp"
#include "emonav/sim/scenario.hpp"
#include "emonav/sim/world.hpp"
#include "emonav/sim/straight_driver.hpp"
#include "emonav/sim/outputs.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav/sim/leg_training.hpp"
#include "emonav/sim/scan_recording.hpp"
#include "emonav/sim/study_config.hpp"
#include "emonav/sim/study_generator.hpp"
#include "emonav/sim/study_runner.hpp"
#include "emonav/sim/study_analysis.hpp"
#include "emonav/sim/random_scenario.hpp"
#include "emonav/sim/soak.hpp"
