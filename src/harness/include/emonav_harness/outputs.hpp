#pragma once
/// \file
/// What an episode leaves behind: metrics.json, trajectory.csv (the `emonav metrics` log format),
/// paths.svg (paper Fig. 2: paths, people, their true zones and the zones the robot planned with),
/// sii.svg (paper Fig. 3: SII over time against the 0.14 / 0.54 thresholds) and a summary table.

#include <string>
#include <vector>

#include "emonav/report/figures.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim {

/// The metrics object of one episode as JSON text: name, reached_goal, collisions, time_s, time_to_goal_s,
/// path_length_m, min_center_distance_m, min_surface_distance_m (the same names and meanings as
/// `emonav metrics --json`; null when there are no people or the goal was not reached), max_sii,
/// sii_threshold, time_above_sii_threshold_s, psych_violation, phys_violation and more
/// (docs/simulation.md lists every field).
std::string metrics_json(const RunResult& result, int indent = 2);

/// Writes DIR/{metrics.json, trajectory.csv, paths.svg, sii.svg, replay.html}, creating DIR. Throws
/// emonav::Error naming the file when one cannot be written, or naming the field when the result's tick
/// logs do not hold ticks.size() * people_count entries.
void write_episode_outputs(const RunResult& result, const std::string& dir);

/// Paper Fig. 2 of an episode (what paths.svg draws): the static map, the robot's path, each walker's path,
/// and each person's true zone and the largest zone the robot planned with, drawn where the person was at
/// the moment of closest approach to the robot, with the robot's footprint and the time of that moment.
/// The result points at result.static_map (keep `result` alive while using it).
report::PathsFigureInput paths_figure(const RunResult& result);

/// The columns of the summary table: scenario, goal, collisions, time [s], path [m], min dist [m], max
/// SII, time SII>0.14 [s], psych, phys, RTF.
std::vector<std::string> summary_header();
/// One episode's summary row, formatted as in summary.md (one cell per summary_header() column).
std::vector<std::string> summary_cells(const RunResult& result);

/// The Markdown summary table of several episodes (one row each).
std::string summary_markdown(const std::vector<RunResult>& results);

/// Writes DIR/index.html: `title`, `intro` and the summary row of every episode with links to its replay,
/// figures and metrics (DIR/<name>/..., relative). Throws emonav::Error naming the file when it cannot be
/// written.
void write_episode_index(const std::vector<RunResult>& results, const std::string& dir,
                         const std::string& title = "emonav episodes", const std::string& intro = "");

}  // namespace emonav::sim
