#pragma once
/// \file
/// A simulation scenario: the world, the robot's task, the laser and the people, as loaded from YAML
/// (format in docs/scenarios.md). Plain data; load_scenario() validates everything it reads.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/metrics/episode.hpp"
#include "emonav/proxemics/person.hpp"
#include "emonav/sim/body_params.hpp"
#include "emonav/sim/laser_params.hpp"

namespace emonav::sim {

/// A wall or obstacle seen by the laser and solid for every body: a box or a convex polygon.
struct Obstacle {
    /// Convex outline in the world frame [m], counter-clockwise, 3 to 8 vertices (Box2D's limit).
    std::vector<core::Vec2> vertices;
    /// Builds the outline of a box of `size` (x, y) [m] centred at `center`, rotated by `yaw` [rad].
    static Obstacle box(const core::Vec2& center, const core::Vec2& size, double yaw = 0.0);
};

/// Furniture: solid over its whole footprint for the bodies (a table top stops a torso) but seen by the
/// laser at leg height only as its thin legs, the classic false positives of a leg detector. A post is
/// one round column (a pole, a bin, a plant pot, a pillar), seen whole.
struct Furniture {
    enum class Kind : std::uint8_t { table, chair, post };
    Kind kind = Kind::table;
    core::Vec2 center = core::Vec2::Zero();  ///< [m]
    double yaw = 0.0;                        ///< [rad]
    core::Vec2 size{1.2, 0.8};               ///< [m] footprint; chair default 0.45 x 0.45; post: 2 leg_radius square
    double leg_radius = 0.025;               ///< [m] table 0.025, chair 0.015; a post's radius
    /// The leg centres in the world frame [m]: four, inset by 1.5 leg radii from the corners; a post's centre.
    std::vector<core::Vec2> leg_centers() const;
    /// A post of `radius` [m] at `center`, its footprint the enclosing square.
    static Furniture post(const core::Vec2& center, double radius);
};

/// How a pedestrian moves.
enum class Behaviour : std::uint8_t {
    standing,      ///< stays at its start pose
    waypoints,     ///< walks straight from waypoint to waypoint at its speed, ignoring others
    social_force,  ///< walks towards its waypoints under social forces from people, the robot and walls
};
/// "standing" | "waypoints" | "social_force".
std::string_view to_string(Behaviour b);

/// One person of the scenario, with the ground truth the metrics judge against.
struct PersonSpec {
    int id = 0;
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< true emotion (never unknown)
    bool emotion_known = true;  ///< whether the robot is told the emotion (paper's known/unknown)
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;
    Behaviour behaviour = Behaviour::standing;
    core::Pose2 start;                  ///< [m, rad] start pose (yaw = facing direction)
    std::vector<core::Vec2> waypoints;  ///< [m] visited in order after the start
    bool loop = false;                  ///< go back to the first waypoint after the last
    double speed = 1.34;                ///< [m/s] desired speed (default per age, LegParams::for_age)
    double start_delay = 0.0;           ///< [s] stands still until this time
    LegParams body;                     ///< body and leg geometry (default per age)
};

/// A whole scenario.
struct Scenario {
    std::string name = "scenario";  ///< output folder name; [A-Za-z0-9_-]+
    std::string source;             ///< the file it was loaded from ("" when built in code)
    std::uint64_t seed = 1;         ///< seeds laser noise, dropouts and odometry noise
    double duration = 60.0;         ///< [s] episode time limit
    double control_rate = 10.0;     ///< [Hz] control loop (laser, perception, planning)
    int physics_substeps = 10;      ///< physics steps per control tick (100 Hz at 10 Hz control)

    // World
    std::string map_file;             ///< map_server YAML (resolved against the scenario's folder), or ""
    double map_resolution = 0.05;     ///< [m] grid resolution of the planner map built from the geometry
    core::Vec2 bounds_min{0.0, 0.0};  ///< [m] world rectangle (required unless map_file is given)
    core::Vec2 bounds_max{10.0, 10.0};
    bool walls = true;  ///< surround the bounds with 0.1 m thick walls
    std::vector<Obstacle> obstacles;
    std::vector<Furniture> furniture;

    // Robot
    core::Pose2 robot_start;  ///< [m, rad]
    core::Pose2 goal;         ///< [m, rad] (the goal's yaw is not required to be reached)
    double goal_tolerance = metrics::kDefaultGoalTolerance;  ///< [m] (nav2 xy_goal_tolerance 0.25)
    PepperParams pepper;
    LaserParams laser;

    std::vector<PersonSpec> people;
    SocialForceParams social_force;

    /// Free-form parameter overrides, "section.field" -> scalar text (e.g. "dwa.sim_time" -> "2.0"; docs/scenarios.md
    /// lists the keys), applied and validated by the loop that owns the section.
    std::map<std::string, std::string> overrides;

    /// Control period 1 / control_rate [s].
    double control_dt() const { return 1.0 / control_rate; }
    /// Throws emonav::Error (naming `source` and the field) on an inconsistent scenario.
    void validate() const;
};

/// Loads and validates a scenario file. Throws emonav::Error naming the file and the key on unreadable
/// files, malformed YAML, unknown keys and bad values. Relative map_file paths are resolved against the
/// file's folder. A top-level `expect:` block (the expected outcomes `emonav sim` checks after a run,
/// docs/scenarios.md) is accepted when it is a mapping of plain names to scalars, and is otherwise
/// ignored: the Scenario does not keep it, and its keys and values are not checked here.
Scenario load_scenario(const std::string& path);
/// Parses scenario YAML text; `source` names it in error messages and resolves relative paths.
Scenario parse_scenario(std::string_view yaml_text, const std::string& source = "<string>");

}  // namespace emonav::sim
