#pragma once
/// \file
/// The values SocialNavigator::tick takes and gives (emonav/nav/social_navigator.hpp): its input, its
/// output with the status, the statistics and each person's planned zone.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/planning/dwa_types.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/planning/path.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::nav {

/// What the navigator is doing.
enum class NavStatus : std::uint8_t {
    idle,            ///< no goal; the command brakes to a stop
    navigating,      ///< following a plan
    waiting,         ///< recovery, first rung: standing still until the way clears
    backing_off,     ///< recovery, second rung: stepping away from what blocks the way
    shrinking,       ///< recovery, third rung: shrinking the blocking zones step by step
    blocked,         ///< even the physical-safety distance blocks the way: stopped, retrying
    no_path,         ///< no path even without people (the map or obstacles block the goal): stopped, retrying
    sensor_timeout,  ///< the detector's scan is older than scan_timeout: stopped
    goal_reached,    ///< within goal_tolerance; the command brakes to a stop
};
/// "idle", "navigating", "waiting", "backing_off", "shrinking", "blocked", "no_path", "sensor_timeout",
/// "goal_reached".
std::string_view to_string(NavStatus s);

/// One control tick's inputs. Pointers are borrowed for the call only.
struct NavigatorInput {
    double time = 0.0;       ///< [s] the caller's clock; must not go backwards
    core::Pose2 robot_pose;  ///< [m, rad] in the map frame (REP-105 map)
    core::Twist2 velocity;   ///< [m/s, rad/s] body-frame odometry velocity
    /// The latest scan, or null when no new scan arrived this tick (the costmaps then keep the last one).
    const core::LaserScan* scan = nullptr;
    core::Pose2 sensor_pose;  ///< [m, rad] map-frame pose of the scan's sensor
    /// People from the caller's own perception (map frame; ids stable across ticks; emotion and age as the
    /// caller knows them), or null to use the navigator's leg detector on the scan (needs a forest).
    const std::vector<proxemics::Person>* people = nullptr;
};

/// A person as the navigator planned with them this tick.
struct PlannedPerson {
    proxemics::Person person;     ///< as perceived and annotated (map frame)
    double planned_radius = 0.0;  ///< [m] the policy's zone for them (+ zone_margin)
    double effective_radius =
        0.0;  ///< [m] the zone kept this tick: planned, less any deliberate shrink, plus walker_margin for a walker
    bool walker = false;  ///< planned against where they will be (speed >= walker_speed)
};

/// Counters over the navigator's life (since construction or reset_stats()).
struct NavigatorStats {
    long ticks = 0;
    long replans = 0;                 ///< global plans computed
    long plan_failures = 0;           ///< plans that found no path with people
    long no_trajectory_ticks = 0;     ///< ticks on which the local planner found no admissible trajectory
    long safety_cuts = 0;             ///< commands replaced by the last-line safety check
    long waits = 0;                   ///< times the recovery ladder started (first rung)
    long backoffs = 0;                ///< times it reached the second rung
    long zone_shrink_steps = 0;       ///< deliberate zone shrink steps
    double zone_shrunk_time_s = 0.0;  ///< [s] time with at least one zone shrunk
    double max_zone_shrink_m = 0.0;   ///< [m] the largest shrink applied to any zone
    double blocked_time_s = 0.0;      ///< [s] time in status blocked
    double no_path_time_s = 0.0;      ///< [s] time in status no_path
};

/// One tick's output. Owned by the navigator; valid until the next tick().
struct NavigatorOutput {
    core::Twist2 cmd;  ///< [m/s, rad/s] the velocity command (body frame)
    NavStatus status = NavStatus::idle;
    planning::DwaStatus local_status = planning::DwaStatus::empty_path;  ///< the DWA's status (dwa controller)
    bool replanned = false;                                              ///< a global plan was computed this tick
    bool safety_cut = false;                              ///< the safety check replaced the planner's command
    double speed_limit = 0.0;                             ///< [m/s] the manners' speed cap this tick (inf: none)
    const planning::Path* plan = nullptr;                 ///< the global path being followed (may be empty)
    const planning::DwaTrajectory* trajectory = nullptr;  ///< the chosen local trajectory (may be empty)
    const std::vector<PlannedPerson>* people = nullptr;   ///< the people of this tick
    /// Each person's zone as predicted over the local horizon (same order as people).
    const std::vector<planning::MovingZone>* predictions = nullptr;
};

}  // namespace emonav::nav
