#pragma once
/// \file
/// Umbrella header of emonav::costmap.
#include "emonav/costmap/combine.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/distance_transform.hpp"
#include "emonav/costmap/inflation.hpp"
#include "emonav/costmap/inflation_layer.hpp"
#include "emonav/costmap/layer.hpp"
#include "emonav/costmap/layered_costmap.hpp"
#include "emonav/costmap/map_io.hpp"
#include "emonav/costmap/navigation_costmaps.hpp"
#include "emonav/costmap/obstacle_layer.hpp"
#include "emonav/costmap/occupancy_grid.hpp"
#include "emonav/costmap/social_layer.hpp"
#include "emonav/costmap/static_layer.hpp"
