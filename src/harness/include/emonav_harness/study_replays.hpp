#pragma once
/// \file
/// Replays of a study's most telling episodes: a sample chosen from the rows (every episode-condition with
/// a collision first, then the highest max SII), re-run deterministically and written like `emonav sim
/// --out` writes episodes: DIR/<name>/{replay.html, paths.svg, ...} and DIR/index.html.

#include <cstddef>
#include <string>
#include <vector>

#include "emonav/perception/random_forest.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav_harness/study_config.hpp"
#include "emonav_harness/study_runner.hpp"

namespace emonav::sim {

/// Indices into `rows` of at most `count` rows to replay: first every row with a collision (Box2D contact
/// or person contact), by decreasing max SII, then the others by decreasing max SII; ties keep row order.
/// Deterministic. Throws emonav::Error when count is negative.
std::vector<std::size_t> select_replay_sample(const std::vector<StudyRow>& rows, int count);

/// The output name of a row: "study_<episode>_<condition label>", e.g. "study_12_noisy_0.85".
std::string replay_name(const StudyRow& row);

/// Re-runs the episode-condition of `row` (the same generated scenario, seed and RunnerParams as
/// run_study, so the same result), recording the navigator's diagnostics for the replay page
/// (RunnerParams::record_diagnostics), and names it replay_name(row). With PeopleSource::detector `forest` is
/// used when given, else config.leg_model is loaded. Throws emonav::Error when the row's condition is not
/// one of config.conditions() or the episode index is out of range.
RunResult rerun_study_row(const StudyConfig& config, const StudyRow& row,
                          const perception::RandomForest* forest = nullptr);

/// Re-runs select_replay_sample(rows, count) and writes each one's episode outputs to DIR/<name>/ and
/// DIR/index.html linking them with their summary rows. Returns the names written, in sample order.
/// Throws emonav::Error as rerun_study_row does, or naming a file that cannot be written.
std::vector<std::string> write_study_replays(const StudyConfig& config, const std::vector<StudyRow>& rows, int count,
                                             const std::string& dir, const perception::RandomForest* forest = nullptr);

}  // namespace emonav::sim
