#pragma once
/// \file
/// JSON output of episode metrics (the simulator's and `emonav metrics --json`'s format). Compiled: link
/// emonav::io.

#include <string>
#include <vector>

#include "emonav/metrics/episode.hpp"

namespace emonav::metrics {

/// One JSON object for `m`, `indent` spaces per level (-1: one line). Summary fields first: name,
/// reached_goal, collisions, time_s (episode duration), time_to_goal_s, path_length_m,
/// min_center_distance_m (minimum robot-person centre distance), min_surface_distance_m (minimum
/// body-to-body surface distance; both with the same meaning as in `emonav sim`'s metrics.json), max_sii
/// (true d_c), max_sii_fixed,
/// sii_threshold (comfort, 0.14), sii_safety_threshold (0.54), time_above_sii_threshold_s (true d_c above
/// the comfort threshold), psych_violation, phys_violation; then every other EpisodeMetrics field and a
/// `people` array. NaN and infinity are written as null. Allocates; not for the per-tick path.
std::string to_json(const EpisodeMetrics& m, int indent = 2);

/// A JSON array of episode objects.
std::string to_json(const std::vector<EpisodeMetrics>& episodes, int indent = 2);

}  // namespace emonav::metrics
