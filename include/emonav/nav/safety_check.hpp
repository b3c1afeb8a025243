#pragma once
/// \file
/// The last-line safety check on every command: the robot must never drive into anyone or anything. See
/// SafetyParams and docs/navigation.md ("Never hit").

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "emonav/core/footprint.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/planning/moving_zone.hpp"

namespace emonav::nav {

/// The robot's motion limits the check simulates with.
struct SafetyLimits {
    double acc_x = 0.55;                        ///< [m/s^2] braking / acceleration along x (Pepper)
    double acc_y = 0.55;                        ///< [m/s^2] along y
    double acc_theta = 3.0;                     ///< [rad/s^2]
    double control_period = 0.1;                ///< [s] a command is held this long before the robot could brake
    double max_speed = 0.55;                    ///< [m/s] the robot's top planar speed (bounds what can be reached)
    double robot_radius = core::kPepperRadius;  ///< [m] circumscribed radius of the footprint (Pepper, 0.30)
    /// [m] robot radius + person body radius + person_margin: closer to a person's centre is a contact.
    double person_distance = 0.6;
};

/// Result of SafetyCheck::filter.
struct SafetyVerdict {
    core::Twist2 cmd;        ///< the command to send
    bool cut = false;        ///< the planner's command failed the check and was replaced
    double clearance = 0.0;  ///< [m] the sent command's least clearance over the horizon (obstacles and people)
};

/// Checks a command against the latest scan's points, the lethal cells of a costmap and people's
/// predicted motion. For a command u the robot is simulated from its current velocity: u (reached within the
/// acceleration limits) for one control period, then braking at the limits to rest, then standing for
/// look_ahead, every 0.05 s. A command fails when, at some step, the robot comes closer to a scan point or
/// a lethal cell (its centre, less half the cell's diagonal) than robot_radius + obstacle_margin (+ unmapped_margin
/// for a scan point the static map does not explain), or closer
/// to a person's predicted centre than person_distance, AND that least clearance is below what braking at once keeps
/// (motions that gain clearance are always allowed; the robot may be walked into, never drive into
/// anyone). Before that, a command loses its velocity component towards any person who comes within
/// person_distance + 0.3 m of the robot even if it brakes at once (a threat). A failing command is replaced by
/// the candidate with the most clearance among braking and up to sixteen steps away (towards each of eight
/// directions at top speed or at 0.2 m/s; only directions the scan covers, each without its component
/// towards a threat, none nearer an obstacle than the footprint allows or than braking gets);
/// the command sent is that candidate's target velocity, which the base reaches within its acceleration
/// limits. A command that fails even though braking would fail too (someone walks into the robot) is
/// replaced the same way when a candidate keeps more clearance. Not thread-safe;
/// buffers are reserved once and reused.
class SafetyCheck {
public:
    /// Throws emonav::Error on invalid params or limits.
    SafetyCheck(const SafetyParams& params, const SafetyLimits& limits);

    /// The map whose lethal cells explain scan points (they keep obstacle_margin; any other point keeps
    /// obstacle_margin + unmapped_margin). Non-owning: `map` must outlive the check; null (the default)
    /// treats every point as unmapped.
    void set_static_map(const costmap::Costmap2D* map) { static_map_ = map; }

    /// Takes this tick's obstacles within reach of the robot at `robot`: the points of `scan` (null keeps the
    /// previous scan's points) and the lethal cells of `obstacles` (e.g. the global costmap, which holds the
    /// static map; may be empty). Beams flagged non-zero in `person_beams` (one per beam, or null) hit a
    /// tracked person, whom the people given to filter() cover: they are not obstacle points. No allocation
    /// once the buffers have grown.
    void set_obstacles(const core::LaserScan* scan, const core::Pose2& sensor, const core::Pose2& robot,
                       const costmap::Costmap2D& obstacles, const std::vector<std::uint8_t>* person_beams = nullptr);

    /// The verdict on `cmd` for the robot at `robot` moving at `velocity` (body frame), with `people` (their
    /// predicted motion; radius fields are not used) and the obstacles of the last set_obstacles().
    SafetyVerdict filter(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& cmd,
                         const std::vector<planning::MovingZone>& people);

    /// The candidate that keeps the most clearance: braking, or a step towards one of eight directions (at
    /// top speed or 0.2 m/s, kept up over the horizon; see the class comment; braking wins ties), whatever
    /// the planner wanted; `cut` is false.
    SafetyVerdict safest(const core::Pose2& robot, const core::Twist2& velocity,
                         const std::vector<planning::MovingZone>& people) const;

    /// Whether motion along `body_direction` (robot frame, any length > 0) stays in what the last scan covers:
    /// within its field of view less 20 degrees on either side (a 270 degree scanner is blind behind). True
    /// when no scan has been given or the scan covers the full circle.
    bool visible(const core::Vec2& body_direction) const;
    /// `body_direction` turned to the nearest visible direction (itself when visible); a unit vector.
    core::Vec2 nearest_visible(const core::Vec2& body_direction) const;

    const SafetyParams& params() const { return params_; }

private:
    /// Least clearances [m] of a simulated command, to obstacles and to people apart.
    struct Clearance {
        double obstacles = std::numeric_limits<double>::infinity();
        double people = std::numeric_limits<double>::infinity();
        double least() const { return std::min(obstacles, people); }
    };
    /// Least clearance [m] of command `u` over the horizon: min over steps of (distance to the nearest
    /// obstacle point - robot_radius - obstacle_margin [- unmapped_margin for an unmapped point]) and
    /// (distance to a person - person_distance).
    Clearance clearance_of(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& u,
                           const std::vector<planning::MovingZone>& people, bool hold) const;
    /// [m] how far from the robot an obstacle can matter.
    double reach() const;
    /// Simulates command `u` as described in the class comment (with `hold`: `u` kept up instead of braking,
    /// for a step away), calling visit(t, position) at every step.
    template <typename Visit>
    void simulate(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& u, bool hold,
                  Visit&& visit) const;
    /// Least clearance [m] of command `u` to one person (distance to their predicted centre - person_distance).
    double person_clearance(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& u,
                            const planning::MovingZone& person) const;
    /// `cmd` without its velocity component towards any threat (a person who comes near even if the robot
    /// brakes at once).
    core::Twist2 not_towards_threats(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& cmd,
                                     const std::vector<planning::MovingZone>& people) const;

    SafetyParams params_;
    SafetyLimits limits_;
    /// Whether the static map has a lethal cell within one cell of `p`.
    bool mapped(const core::Vec2& p) const;

    const costmap::Costmap2D* static_map_ = nullptr;
    // The last scan's covered bearings in the robot frame: [view_min_, view_max_] (full_view_: all around).
    bool full_view_ = true;
    double view_min_ = 0.0, view_max_ = 0.0;
    std::vector<core::Vec2> scan_points_;      // scan points near the robot on the static map, map frame
    std::vector<core::Vec2> unmapped_points_;  // the other scan points near the robot, map frame
    std::vector<core::Vec2> cell_points_;      // lethal cell centres near the robot, map frame
    double cell_slack_ = 0.0;                  // [m] half a cell's diagonal of the last obstacles costmap
};

}  // namespace emonav::nav

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/safety_check.hpp"
#endif
