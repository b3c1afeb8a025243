#pragma once
/// \file
/// Everything in emonav::emonav (core through report). The simulator has its own umbrella,
/// emonav/sim.hpp, in the emonav::sim target.
#include "emonav/core.hpp"
#include "emonav/costmap.hpp"
#include "emonav/metrics.hpp"
#include "emonav/nav.hpp"
#include "emonav/perception.hpp"
#include "emonav/planning.hpp"
#include "emonav/proxemics.hpp"
#include "emonav/report.hpp"
