#pragma once
/// \file
/// Umbrella header of emonav::core: geometry, laser scans, footprints, errors.
#include "emonav/core/error.hpp"
#include "emonav/core/footprint.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
