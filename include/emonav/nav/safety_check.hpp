#pragma once
/// \file
/// The last-line safety check on every command: the robot must never drive into anyone or anything. See
/// SafetyParams and docs/navigation.md ("Never hit").

#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/planning/moving_zone.hpp"

namespace emonav::nav {

/// The robot's motion limits the check simulates with.
struct SafetyLimits {
    double acc_x = 0.55;           ///< [m/s^2] braking / acceleration along x (Pepper)
    double acc_y = 0.55;           ///< [m/s^2] along y
    double acc_theta = 3.0;        ///< [rad/s^2]
    double control_period = 0.1;   ///< [s] a command is held this long before the robot could brake
    double robot_radius = 0.30;    ///< [m] circumscribed radius of the footprint
    /// [m] robot radius + person body radius + person_margin: closer to a person's centre is a contact.
    double person_distance = 0.6;
};

/// Result of SafetyCheck::filter.
struct SafetyVerdict {
    core::Twist2 cmd;          ///< the command to send
    bool cut = false;          ///< the planner's command failed the check and was replaced
    double clearance = 0.0;    ///< [m] the sent command's least clearance over the horizon (obstacles and people)
};

/// Checks a command against the latest scan's points, the static obstacles of a costmap and people's
/// predicted motion. For a command u the robot is simulated from its current velocity: u (reached within the
/// acceleration limits) for one control period, then braking at the limits to rest, then standing for
/// look_ahead, every 0.05 s. A command fails when, at some step, the robot comes closer to a scan point than
/// robot_radius + obstacle_margin, onto a lethal or inscribed cell of `obstacles`, or closer to a person's
/// predicted centre than person_distance, AND that least clearance is below what braking at once keeps
/// (motions that gain clearance are always allowed; the robot may be walked into, never drive into
/// anyone). A failing command is replaced by the candidate with the most clearance among braking and eight
/// steps away (one period of acceleration in each of eight directions, then braking). Not thread-safe;
/// buffers are reserved once and reused.
class SafetyCheck {
public:
    /// Throws emonav::Error on invalid params or limits.
    SafetyCheck(const SafetyParams& params, const SafetyLimits& limits);

    /// Takes this tick's scan (map-frame points are kept only within reach of the robot at `robot`). A null
    /// scan keeps the previous points.
    void set_scan(const core::LaserScan* scan, const core::Pose2& sensor, const core::Pose2& robot);

    /// The verdict on `cmd` for the robot at `robot` moving at `velocity` (body frame), with `people` (their
    /// predicted motion; radius fields are not used) and the static obstacles of `obstacles` (cells >= 253
    /// of a costmap without people, e.g. the global costmap; may be empty).
    SafetyVerdict filter(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& cmd,
                         const std::vector<planning::MovingZone>& people, const costmap::Costmap2D& obstacles);

    const SafetyParams& params() const { return params_; }

private:
    /// Least clearance [m] of command `u` over the horizon: min over steps of (distance to the nearest scan
    /// point - robot_radius - obstacle_margin), (distance to a person - person_distance), and -1 on an
    /// obstacle cell.
    double clearance_of(const core::Pose2& robot, const core::Twist2& velocity, const core::Twist2& u,
                        const std::vector<planning::MovingZone>& people, const costmap::Costmap2D& obstacles) const;

    SafetyParams params_;
    SafetyLimits limits_;
    std::vector<core::Vec2> points_;  // scan points near the robot, map frame
};

}  // namespace emonav::nav
