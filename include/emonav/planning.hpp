#pragma once
/// \file
/// Umbrella header of emonav::planning.
#include "emonav/planning/path.hpp"
#include "emonav/planning/dijkstra_planner.hpp"
