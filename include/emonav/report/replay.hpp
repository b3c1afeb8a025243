#pragma once
/// \file
/// An episode in time: the plain data of a replay (the static world, then per control tick the robot, the
/// people's true state and the zones the robot planned with, SII, and optionally what the navigator
/// planned), the events worth jumping to (contacts, zone entries, collisions), and the self-contained
/// replay page (one HTML file with the data, script and style embedded: no network request).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "emonav/core/footprint.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/metrics/human_state.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::report {

/// A person's fixed attributes.
struct ReplayPerson {
    int id = 0;                                                ///< the scenario's person id
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< TRUE emotion
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;
    /// [m] TRUE personal zone (what SII and zone entries are judged against), >= 0
    double true_radius = proxemics::kNeutralZoneRadius;
    double body_radius = metrics::BodyRadiusTable{}.adult;  ///< [m] body circle (contacts), > 0; an adult's
};

/// A person's ground truth at one tick.
struct ReplayPersonState {
    core::Vec2 position = core::Vec2::Zero();  ///< [m] map frame
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s] map frame
    /// [m] zone radius the robot planned with for this person at this tick; 0 = not perceived.
    double planned_radius = 0.0;
};

/// A person as the robot perceived it at one tick (the navigator's diagnostics; optional).
struct ReplayTrack {
    core::Vec2 position = core::Vec2::Zero();  ///< [m] estimated position, map frame
    double planned_radius = 0.0;               ///< [m] zone the robot planned around it, >= 0
    /// [m] predicted positions over the local planner's horizon, in time order (may be empty).
    std::vector<core::Vec2> predicted;
};

/// One control tick.
struct ReplayTick {
    double t = 0.0;     ///< [s] strictly increasing over the ticks
    core::Pose2 robot;  ///< [m, rad] ground truth, map frame
    double sii = 0.0;   ///< SII with the true zones, in [0, 1]
    /// Contact onsets of the robot with anything so far (the physics engine's count; non-decreasing).
    int collisions = 0;
    std::vector<ReplayPersonState> people;      ///< one per ReplayData::people, same order
    std::vector<core::Vec2> global_plan;        ///< [m] the global plan followed at this tick (optional)
    std::vector<core::Pose2> local_trajectory;  ///< [m, rad] the chosen local trajectory (optional)
    /// The perceived people (optional). When a tick has tracks, the page draws the planned zones around
    /// them; otherwise around each true person with its planned_radius.
    std::vector<ReplayTrack> tracks;
};

/// Everything a replay shows. Plain data; ReplayData::validate() checks it.
struct ReplayData {
    std::string name;                               ///< episode name (page title)
    std::string summary;                            ///< one line under the title (optional)
    core::Vec2 bounds_min = core::Vec2::Zero();     ///< [m] lower-left corner of the world
    core::Vec2 bounds_max = core::Vec2::Zero();     ///< [m] upper-right corner, > bounds_min on both axes
    std::vector<std::vector<core::Vec2>> outlines;  ///< [m] closed polygons: walls, obstacles, furniture
    bool has_goal = false;
    core::Vec2 goal = core::Vec2::Zero();       ///< [m]
    double goal_tolerance = 0.2;                ///< [m] drawn around the goal, >= 0
    double robot_radius = core::kPepperRadius;  ///< [m] the robot's circular footprint, > 0 (Pepper, 0.30)
    double comfort_threshold = 0.14;            ///< SII comfort threshold Tc (paper)
    double safety_threshold = 0.54;             ///< SII safety threshold Tp (paper)
    std::vector<ReplayPerson> people;
    std::vector<ReplayTick> ticks;

    /// Throws emonav::Error naming "ReplayData", the field (with the tick and person index) and the value:
    /// non-finite numbers, bounds not ordered, negative radii, non-increasing times, SII outside [0, 1],
    /// decreasing collision counts, a tick whose people do not match `people`, or duplicate person ids.
    void validate() const;
};

/// What can be jumped to on the timeline.
enum class ReplayEventKind : std::uint8_t {
    zone_entry,  ///< the robot's centre entered a person's TRUE zone (outside -> inside, the first tick counts)
    contact,     ///< the robot's and a person's bodies touch (surface distance < 0; rising edge)
    collision,   ///< the physics engine counted a new contact onset of the robot with anything
};
/// "zone_entry" | "contact" | "collision".
std::string_view to_string(ReplayEventKind kind);

/// One event at one tick.
struct ReplayEvent {
    std::size_t tick = 0;
    ReplayEventKind kind = ReplayEventKind::zone_entry;
    int person = -1;  ///< index into ReplayData::people; -1 for a collision
};

/// The events of `data` in tick order (zone entries, then contacts, then the collision within a tick), with
/// the same definitions as metrics::EpisodeRecorder (zone: centre distance < true_radius; contact: centre
/// distance - robot_radius - body_radius < 0), so their counts equal the episode's true_zone entries and
/// person collisions. Throws emonav::Error when `data` is invalid.
std::vector<ReplayEvent> replay_events(const ReplayData& data);

/// [m] centre distance from the robot to the nearest person at `tick`; +infinity without people. Throws
/// emonav::Error when `tick` is out of range.
double nearest_person_distance(const ReplayData& data, std::size_t tick);

/// The replay page: one HTML5 file holding the data (JSON), script and style; it makes no network request
/// (a Content-Security-Policy forbids any) and needs no other file. The map with walls and furniture, the
/// robot's footprint and heading, each person with the true zone (filled) and the planned zone (dashed),
/// velocity, emotion and age; the global plan, local trajectory and predicted paths when recorded; a time
/// slider with play/pause and speed; SII and the distance to the nearest person over time with the current
/// time and the thresholds; events as marks to jump to. docs/simulation.md describes it. Lengths are written
/// in mm; a global plan or local trajectory keeps only the points needed to draw it within 1 mm
/// (Douglas-Peucker), each distinct run of identical consecutive paths once. Deterministic.
/// Throws emonav::Error when `data` is invalid.
std::string replay_html(const ReplayData& data);

}  // namespace emonav::report
