#pragma once
/// \file
/// Umbrella header of emonav::metrics.
#include "emonav/metrics/statistics.hpp"
