#pragma once
/// \file
/// Seeded random scenarios for soak testing: a rectangular room of random size, random boxes and
/// furniture, the robot crossing the room, and 1-20 people with random emotions, ages, emotion
/// knowledge and behaviours. Unlike a study design, nothing is controlled: the point is variety.

#include <cstdint>

#include "emonav/sim/scenario.hpp"

namespace emonav::sim {

/// Ranges of the random scenarios. Every field is a range bound the generator samples uniformly within.
struct RandomScenarioParams {
    double min_room_size = 6.0;   ///< [m] smallest room side; emonav soak default 6 (>= 4)
    double max_room_size = 14.0;  ///< [m] largest room side; emonav soak default 14 (>= min_room_size)
    int min_people = 1;           ///< [people] >= 0
    int max_people = 20;          ///< [people] >= min_people, <= 64
    int max_obstacles = 4;        ///< [boxes] 0 .. this many boxes of 0.3-1.5 m sides; <= 32
    int max_furniture = 6;        ///< [pieces] 0 .. this many tables and chairs; <= 32
    double duration = 45.0;       ///< [s] episode time limit; > 0
    /// [m] free radius kept around the robot's start and goal (no box, furniture or standing person);
    /// emonav 1.0, > 0
    double clearance = 1.0;

    /// Throws emonav::Error naming RandomScenarioParams, the field and the value when out of range.
    void validate() const;
};

/// The scenario of `seed`: the same seed gives the same scenario on every platform (the generator uses
/// its own splitmix64 stream, not the standard library's distributions). Named "random_<seed>"; its own
/// `seed` (laser noise etc.) is `seed` too. Always passes Scenario::validate(). Positions are sampled by
/// rejection against the furniture, boxes and people already placed; when a person finds no free spot
/// in 200 tries the scenario has fewer people; below min_people the room gives up its last piece of
/// furniture, then its last box, and tries again (it throws emonav::Error naming the seed only when even the
/// empty room has no spot). Throws emonav::Error on invalid params.
/// Thread-safe (no shared state).
Scenario random_scenario(std::uint64_t seed, const RandomScenarioParams& params = {});

}  // namespace emonav::sim
