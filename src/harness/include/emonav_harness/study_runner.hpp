#pragma once
/// \file
/// The parallel executor of a study: work items (episode, condition), one sim::Runner per thread, results
/// stored by index so that they do not depend on the number of threads.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/perception/random_forest.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav_harness/study_config.hpp"

namespace emonav::sim {

/// The outcome of one episode under one condition (one row of episodes.csv).
struct StudyRow {
    int episode = 0;
    StudyFamily family = StudyFamily::passing_standing;
    std::uint64_t seed = 0;
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< true emotion of every person
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;      ///< first person's age group
    int people = 1;
    double walker_speed = 0.0;  ///< [m/s]
    double laser_noise = 0.0;   ///< [m]
    StudyConditionKind condition = StudyConditionKind::aware;
    double accuracy = 1.0;  ///< [-]
    bool reached_goal = false;
    int collisions = 0;                   ///< Box2D contact onsets robot vs anything
    int person_collisions = 0;            ///< surface contacts with people (metrics)
    double max_sii = 0.0;                 ///< max SII with each person's TRUE zone
    bool violation = false;               ///< max_sii > 0.14 (EpisodeMetrics::psych_violation)
    bool phys_violation = false;          ///< SII > 0.54 or a surface contact (EpisodeMetrics::phys_violation)
    double path_length_m = 0.0;           ///< [m]
    double straight_m = 0.0;              ///< [m] straight-line start-to-goal distance (detour = path - straight)
    double time_s = 0.0;                  ///< [s] episode time (to the goal when reached, else the limit)
    double min_center_distance_m = 0.0;   ///< [m] minimum robot-person centre distance
    double min_surface_distance_m = 0.0;  ///< [m] minimum robot-person surface distance (negative: overlap)
    double time_above_threshold_s = 0.0;  ///< [s] time with SII_true > 0.14
    int true_zone_entries = 0;            ///< entries into a person's true zone
    int plan_failures = 0;                ///< global planner failures
    double wall_time_s = 0.0;             ///< [s] wall-clock time of the run (not written to the CSV)
};

/// How the study's loop is set up: every RunnerParams field the study relies on is set explicitly from
/// `config` (people source, local planner, leg model, emotion accuracy of `condition`); the rest are the
/// RunnerParams defaults.
RunnerParams study_runner_params(const StudyConfig& config, const StudyCondition& condition);

/// Shard `index` of `count`: the episodes e with e % count == index (round-robin, so every shard gets a
/// similar mix of families and lengths).
struct StudyShard {
    int index = 0;  ///< K, in [0, count)
    int count = 1;  ///< N, >= 1
    /// Whether episode `episode` (>= 0) belongs to this shard.
    bool contains(int episode) const { return episode % count == index; }
    /// "K/N".
    std::string label() const;
    /// Throws emonav::Error naming "--shard" and the value unless 0 <= index < count.
    void validate() const;
};

/// Parses "K/N" (two decimal integers, 0 <= K < N <= 100000). Throws emonav::Error naming `where` and
/// the text otherwise.
StudyShard parse_study_shard(std::string_view text, std::string_view where = "--shard");

/// Options of run_study().
struct StudyRunOptions {
    int jobs = 0;  ///< worker threads; <= 0: std::thread::hardware_concurrency() (at least 1)
    /// Called after each finished work item with (done, total), from worker threads but never
    /// concurrently (under a lock). Optional.
    std::function<void(std::size_t done, std::size_t total)> progress;
    /// The part of the study to run (default 0/1: all of it); see study_shard.hpp.
    StudyShard shard;
};

/// Runs every episode of `config` (of options.shard) under every condition (config.conditions()), in
/// parallel. The result holds episodes x conditions rows, row e * conditions + c for the e-th episode of
/// the shard (the episode itself for the default shard 0/1) and condition c, identical for
/// any number of jobs. With PeopleSource::detector `forest` is used when given, else config.leg_model is
/// loaded once (empty: the shipped model, perception::default_leg_model_path()). Throws emonav::Error (the first one a
/// worker hit, after every worker has stopped) when the config is invalid or an episode fails.
std::vector<StudyRow> run_study(const StudyConfig& config, const StudyRunOptions& options = {},
                                const perception::RandomForest* forest = nullptr);

}  // namespace emonav::sim
