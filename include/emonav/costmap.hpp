#pragma once
/// \file
/// Umbrella header of emonav::costmap.
#include "emonav/costmap/cost_values.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/distance_transform.hpp"
#include "emonav/costmap/inflation.hpp"
#include "emonav/costmap/inflation_layer.hpp"
#include "emonav/costmap/layer.hpp"
#include "emonav/costmap/occupancy_grid.hpp"
#include "emonav/costmap/map_io.hpp"
#include "emonav/costmap/social_layer.hpp"
