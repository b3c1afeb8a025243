#pragma once
/// \file
/// Umbrella header of emonav::metrics.
#include "emonav/metrics/episode.hpp"
#include "emonav/metrics/human_state.hpp"
#include "emonav/metrics/metrics_json.hpp"
#include "emonav/metrics/physical_safety.hpp"
#include "emonav/metrics/social_indices.hpp"
#include "emonav/metrics/statistics.hpp"
#include "emonav/metrics/trajectory_csv.hpp"
