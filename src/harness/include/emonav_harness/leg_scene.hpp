#pragma once
/// \file
/// Domain-randomised scenes for leg-detector training data: the laser (angular resolution, field of
/// view, range, noise, dropouts, mixed pixels), the people (leg radius, leg separation, gait, skirts and
/// coats that merge the legs, standing and walking) and the room (walls, partitions, boxes, convex
/// polygons, posts from thin poles to pillars, tables and chairs) are all drawn per scene, so that a
/// detector trained on the recordings does not learn one sensor or one room.

#include <cstdint>

#include "emonav/sim/scenario.hpp"

namespace emonav::sim {

/// The ranges the scenes are drawn from (uniformly unless noted). Defaults: emonav, chosen to cover the
/// real sensors and scenes of the leg-detection reference (Hokuyo 0.25-0.35 deg to low-cost 1 deg lidars,
/// 4-30 m) with margin; see docs/perception.md, "Simulated training data".
struct LegSceneParams {
    double min_resolution_deg = 0.25;      ///< [deg] finest beam spacing (Hokuyo UTM-30LX); > 0
    double max_resolution_deg = 1.0;       ///< [deg] coarsest (low-cost 360 deg lidars); >= min, <= 5
    double min_fov_deg = 180.0;            ///< [deg] narrowest field of view; > 0
    double max_fov_deg = 360.0;            ///< [deg] widest; >= min, <= 360
    double min_range_max = 4.0;            ///< [m] shortest maximum range (low-cost lidars); > 0.5
    double max_range_max = 30.0;           ///< [m] longest (UTM-30LX); >= min
    double max_noise_std = 0.03;           ///< [m] range noise std drawn in [0.003, this]; >= 0.003
    double max_dropout = 0.05;             ///< [-] beam dropout drawn in [0, this]; in [0, 0.5]
    double max_mixed_pixels = 0.6;         ///< [-] mixed-pixel probability at depth edges drawn in [0, this]; in [0, 1]
    double min_room_size = 5.0;            ///< [m] room side; >= 4
    double max_room_size = 24.0;           ///< [m]; >= min, <= 100
    int min_people = 1;                    ///< [people] >= 0
    int max_people = 12;                   ///< [people] >= min, <= 64
    double min_leg_radius = 0.035;         ///< [m] (reference 5 gives 0.05-0.07; wider for children, boots, heights)
    double max_leg_radius = 0.09;          ///< [m] >= min, <= 0.2
    double clothing_fraction = 0.2;        ///< [-] share of people in a skirt or a coat (half each); in [0, 1]
    double standing_fraction = 0.3;        ///< [-] share of people standing; in [0, 1]
    int max_boxes = 6;                     ///< [boxes] cabinets, bins, crates; 0..32
    int max_polygons = 3;                  ///< [polygons] convex 3-8-gons; 0..32
    int max_partitions = 3;                ///< [walls] thin walls inside the room; 0..32
    int max_posts = 10;                    ///< [posts] radius log-uniform 0.02-0.4 m (poles to pillars); 0..64
    int max_tables = 4;                    ///< [tables] 0..32
    int max_chairs = 8;                    ///< [chairs] 0..64
    double standing_robot_fraction = 0.3;  ///< [-] scenes where the sensor stands still; in [0, 1]
    double max_robot_speed = 0.8;          ///< [m/s] otherwise drawn in [0.2, this] towards the goal; >= 0.2
    double duration = 20.0;                ///< [s] per scene; > 0
    double rate_hz = 2.0;  ///< [Hz] scans per second (2: 40 scans per scene, few near copies); in (0, 10]

    /// Throws emonav::Error naming LegSceneParams, the field and the value when out of range.
    void validate() const;
};

/// A scene: the scenario and how fast its sensor moves towards the goal (0: standing).
struct LegScene {
    Scenario scenario;
    double robot_speed = 0.0;  ///< [m/s], for record_labelled_scans
};

/// The scene of `seed`, named "legscene_<seed>". The same seed gives the same scene on every platform
/// (splitmix64, no standard-library distributions). Things are placed by rejection so that no two
/// bodies overlap at the start; a thing without a free spot in 200 tries is left out. Always passes
/// Scenario::validate(). Throws emonav::Error on invalid params. Thread-safe.
LegScene random_leg_scene(std::uint64_t seed, const LegSceneParams& params = {});

}  // namespace emonav::sim
