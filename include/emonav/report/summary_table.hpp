#pragma once
/// \file
/// A markdown table summarising episodes, one row per episode.

#include <string>
#include <vector>

#include "emonav/metrics/episode.hpp"

namespace emonav::report {

/// A GitHub-flavoured markdown table with columns: episode, goal reached, time [s], path [m], min surface
/// distance [m], collisions, max SII (true d_c), max SII (fixed d_c), time with SII_true above the comfort
/// threshold [s], true-zone entries, psych and phys violation. Numbers with 3 decimals; undefined values
/// as "-"; '|' in names escaped. An empty list gives the header only.
std::string summary_table_markdown(const std::vector<metrics::EpisodeMetrics>& episodes);

}  // namespace emonav::report
