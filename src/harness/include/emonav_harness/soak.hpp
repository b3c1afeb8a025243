#pragma once
/// \file
/// The soak run: many random scenarios (random_scenario.hpp) through the closed loop, with the counts
/// that show the loop stays sane (every episode ends, collisions, zone violations by emotion) and the
/// process's resident memory after each episode (flat memory = no growth per episode).

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "emonav/perception/random_forest.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav_harness/random_scenario.hpp"

namespace emonav::sim {

/// What to run.
struct SoakParams {
    int scenarios = 200;             ///< [episodes] >= 1
    std::uint64_t seed = 1;          ///< scenario k uses soak_episode_seed(seed, k)
    int jobs = 1;                    ///< [threads] >= 1, each with its own Runner; results do not depend on it
    RandomScenarioParams generator;  ///< the random scenarios' ranges

    /// Throws emonav::Error naming SoakParams, the field and the value when out of range.
    void validate() const;
};

/// One episode's outcome.
struct SoakEpisode {
    std::uint64_t seed = 0;
    int people = 0;
    bool reached_goal = false;
    double sim_time_s = 0.0;              ///< [s] simulated
    double wall_time_s = 0.0;             ///< [s]
    int world_collisions = 0;             ///< robot contact onsets with anything (Box2D)
    int robot_caused_contacts = 0;        ///< of those, onsets the robot caused (ContactStats)
    int other_contacts = 0;               ///< onsets the other body caused (a walker ignoring the robot)
    int people_collisions = 0;            ///< metrics: surface distance < 0 onsets
    EpisodeEnd end = EpisodeEnd::slow;    ///< goal, or the time limit's reason
    bool feasible_without_people = true;  ///< a path exists on the static map
    long zone_shrink_steps = 0;           ///< the navigator's deliberate zone shrinks
    bool psych_violation = false;         ///< SII above the comfort threshold at some step
    std::size_t rss_bytes = 0;            ///< process resident set after the episode [bytes] (0 if unknown)
};

/// Totals over a soak run.
struct SoakReport {
    std::vector<SoakEpisode> episodes;  ///< in seed order
    int reached_goal = 0;               ///< episodes ending at the goal
    int time_limit = 0;                 ///< episodes ending at the scenario's duration
    int episodes_with_collision = 0;    ///< world or people collisions > 0
    int world_collisions = 0;
    int robot_caused_contacts = 0;  ///< over all episodes
    int other_contacts = 0;
    int people_collisions = 0;
    /// Episodes per end (index: EpisodeEnd goal, stuck, blocked, infeasible, slow).
    std::array<int, 5> ends{};
    int feasible = 0;               ///< episodes feasible without people
    int feasible_reached_goal = 0;  ///< of those, episodes that reached the goal
    int psych_violations = 0;       ///< episodes with psych_violation
    /// Per true emotion (index: happy, neutral, angry): people met, and people whose TRUE zone the robot
    /// entered at least once.
    std::array<int, 3> people_by_emotion{};
    std::array<int, 3> zone_violations_by_emotion{};
    double wall_time_s = 0.0;         ///< whole run [s]
    double max_episode_wall_s = 0.0;  ///< slowest episode [s]
};

/// The seed of episode `k` (0-based) of a soak seeded `seed`: a hash of the pair (splitmix64 twice), below
/// 2^53 so that it is exact in JSON and YAML. Soaks with different seeds share no episodes (seed + k made
/// `--seed 2` repeat 39 of the 40 episodes of `--seed 1`). Thread-safe.
std::uint64_t soak_episode_seed(std::uint64_t seed, int k);

/// The process's resident set size from /proc/self/statm [bytes]; 0 where it is not available.
/// Thread-safe.
std::size_t resident_set_bytes();

/// Runs params.scenarios random scenarios with `runner` params (and `forest` when the people come from
/// the detector; ignored otherwise) on params.jobs threads. `on_episode` (optional) is called after each
/// episode, from the worker thread, serialised by a mutex. Throws emonav::Error on invalid params; an
/// episode that throws stops the run with that error (naming the seed).
/// Thread-safe when called with distinct arguments (no shared state).
SoakReport run_soak(const SoakParams& params, const RunnerParams& runner, const perception::RandomForest& forest,
                    const std::function<void(const SoakEpisode&)>& on_episode = {});

}  // namespace emonav::sim
