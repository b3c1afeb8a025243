#pragma once
/// \file
/// Random episodes of a study: each one a validated sim::Scenario built in code from one generator seeded
/// by (study seed, episode index) only, and the conditions applied to it.

#include <cstdint>

#include "emonav/sim/scenario.hpp"
#include "emonav_harness/study_config.hpp"

namespace emonav::sim {

/// One drawn episode: the scenario (every person's emotion_known = true) and what was drawn.
struct StudyEpisode {
    int index = 0;  ///< episode index in [0, episodes)
    StudyFamily family = StudyFamily::passing_standing;
    std::uint64_t seed = 0;                                    ///< the episode's seed (also the scenario's world seed)
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< every person's true emotion
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;      ///< the first (or only) person's age group
    int people = 1;                                            ///< number of people
    double walker_speed = 0.0;  ///< [m/s] desired speed of the walker (0 when everyone stands)
    double laser_noise = 0.0;   ///< [m] laser range noise std
    Scenario scenario;          ///< validated
};

/// The seed of episode `index` of a study seeded `study_seed` (a SplitMix64 mix of both): independent of
/// the order and the thread in which episodes are generated.
std::uint64_t study_episode_seed(std::uint64_t study_seed, int index);

/// Draws episode `index` of `config` (family by weight, geometry, emotion, ages, speed, noise), all from
/// one std::mt19937_64 seeded with study_episode_seed(config.seed, index). Deterministic and thread-safe
/// (no shared state). Throws emonav::Error when `config` is invalid or index is negative.
StudyEpisode generate_study_episode(const StudyConfig& config, int index);

/// `episode` under `condition`: blind sets every person's emotion_known = false, aware and noisy set it
/// true (the accuracy is a RunnerParams field, see study_runner.hpp). Geometry and seed are unchanged.
Scenario apply_study_condition(const StudyEpisode& episode, const StudyCondition& condition);

}  // namespace emonav::sim
