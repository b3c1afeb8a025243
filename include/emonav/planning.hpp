#pragma once
/// \file
/// Umbrella header of emonav::planning.
#include "emonav/planning/dijkstra_planner.hpp"
#include "emonav/planning/dwa_params.hpp"
#include "emonav/planning/dwa_planner.hpp"
#include "emonav/planning/dwa_types.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/planning/path.hpp"
