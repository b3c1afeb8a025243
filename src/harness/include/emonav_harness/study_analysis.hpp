#pragma once
/// \file
/// The statistics of a study: per emotion and condition the rates and means, and paired comparisons of a
/// condition against blind on the same episodes (bootstrap 95 % intervals, McNemar's exact test for the
/// zone violation, Wilcoxon's signed-rank test for the path length). Pure functions of the rows.

#include <cstdint>
#include <string>
#include <vector>

#include "emonav_harness/study_runner.hpp"

namespace emonav::sim {

/// One cell: one emotion (or all) under one condition.
struct StudyCell {
    StudyCondition condition;
    int episodes = 0;                  ///< rows in the cell
    double violation_rate = 0.0;       ///< fraction with max SII_true > 0.14
    double phys_violation_rate = 0.0;  ///< fraction with a physical-safety violation
    double collision_rate = 0.0;       ///< fraction with at least one collision (Box2D contact)
    double mean_collisions = 0.0;      ///< mean collision count
    double goal_rate = 0.0;            ///< fraction that reached the goal
    double path_length_m = 0.0;        ///< mean path length of the episodes that reached the goal [m] (NaN if none)
    double time_s = 0.0;               ///< mean time to the goal of the same episodes [s] (NaN if none)
    double max_sii = 0.0;              ///< mean of the per-episode max SII_true
};

/// A condition minus blind, paired on the same episodes.
struct StudyComparison {
    StudyCondition condition;                       ///< the condition compared with blind
    int pairs = 0;                                  ///< paired episodes
    double violation_diff = 0.0;                    ///< mean(violation_c - violation_blind) (each 0 or 1)
    double violation_lo = 0.0, violation_hi = 0.0;  ///< bootstrap 95 % interval of it
    long only_condition = 0;                        ///< pairs where only the condition violated
    long only_blind = 0;                            ///< pairs where only blind violated
    double violation_p = 1.0;                       ///< McNemar exact two-sided p
    int path_pairs = 0;                             ///< pairs where both reached the goal
    double path_diff_m = 0.0;                       ///< mean(path_c - path_blind) over path_pairs [m] (NaN if none)
    double path_lo = 0.0, path_hi = 0.0;            ///< bootstrap 95 % interval of it [m]
    double path_p = 1.0;                            ///< Wilcoxon signed-rank two-sided p
};

/// Everything about one emotion (or all emotions together, emotion = unknown stands for "all").
struct StudyGroup {
    proxemics::Emotion emotion = proxemics::Emotion::unknown;
    bool has_family = false;  ///< whether the group is restricted to `family`
    StudyFamily family = StudyFamily::passing_standing;
    int episodes = 0;                          ///< distinct episodes
    std::vector<StudyCell> cells;              ///< one per condition, in StudyConfig::conditions() order
    std::vector<StudyComparison> comparisons;  ///< every non-blind condition minus blind
    /// The cell of `kind` with `accuracy` (nullptr if absent).
    const StudyCell* cell(StudyConditionKind kind, double accuracy = 1.0) const;
    /// The comparison of `kind` with `accuracy` against blind (nullptr if absent).
    const StudyComparison* comparison(StudyConditionKind kind, double accuracy = 1.0) const;
};

/// The analysis of a study.
struct StudySummary {
    int episodes = 0;  ///< distinct episodes
    std::vector<StudyCondition> conditions;
    std::vector<StudyGroup> emotions;  ///< happy, neutral, angry (those present)
    StudyGroup overall;                ///< all emotions
    std::vector<StudyGroup> families;  ///< per family and emotion (those present), family-major
};

/// Analyses `rows` (any order; episodes paired by their `episode` index). Bootstrap intervals use
/// `resamples` draws seeded from `seed`. Throws emonav::Error when a (episode, condition) row appears twice.
StudySummary analyse_study(const std::vector<StudyRow>& rows, int resamples = 2000, std::uint64_t seed = 1);

/// episodes.csv text: a header and one row per StudyRow (numbers with fixed precision; deterministic).
std::string study_csv(const std::vector<StudyRow>& rows);

/// summary.json text: {"study": {...}, "emotions": [...], "overall": {...}} with, per emotion, the
/// contract fields emotion, episodes, violation_rate_aware, violation_rate_blind, path_length_aware_m,
/// path_length_blind_m, violation_diff_ci95 [lo, hi], path_diff_ci95 [lo, hi], then p-values, cells and
/// comparisons (docs/study.md). NaN is written as null.
std::string study_summary_json(const StudySummary& summary, const StudyConfig& config);

/// summary.md text: the tables of docs/study.md.
std::string study_summary_markdown(const StudySummary& summary, const StudyConfig& config);

/// violation_rate.svg: grouped bars of the zone-violation rate per emotion and condition with Wilson 95 %
/// intervals.
std::string study_violation_figure_svg(const StudySummary& summary);

/// path_length.svg: box plots (quartiles, median, whiskers at the extremes) of the path length minus the
/// straight start-to-goal distance of the goal-reaching episodes, per emotion and condition.
std::string study_path_figure_svg(const std::vector<StudyRow>& rows, const StudySummary& summary);

/// Writes DIR/{episodes.csv, summary.json, summary.md, violation_rate.svg, path_length.svg}, creating
/// DIR. Throws emonav::Error naming the file when one cannot be written.
void write_study_outputs(const std::vector<StudyRow>& rows, const StudySummary& summary, const StudyConfig& config,
                         const std::string& dir);

}  // namespace emonav::sim
