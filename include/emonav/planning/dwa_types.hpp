#pragma once
/// \file
/// Inputs and outputs of the DWA local planner: robot state, status codes, critic scores, trajectories.

#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"

namespace emonav::planning {

/// The robot's state for one control cycle: pose in the local costmap's frame and the current body-frame
/// velocity (odometry).
struct DwaState {
    core::Pose2 pose;       ///< [m, rad]
    core::Twist2 velocity;  ///< [m/s, rad/s], body frame
    /// [m/s] cap for this cycle on top of max_vel_trans (e.g. the navigator's "slow down near people"): on
    /// the planar speed hypot(vx, vy), or, when speed_limit_axis is not zero, on the velocity's component
    /// along that axis only (sideways motion stays free: the robot may step aside quickly). Never applied
    /// below the slowest speed the dynamic window can reach. Must be > 0; infinity (the default) leaves the
    /// parameters' limits alone.
    double speed_limit = std::numeric_limits<double>::infinity();
    /// Unit vector in the local costmap's frame (e.g. the path's direction) the speed_limit applies along;
    /// zero (the default): the limit applies to the planar speed.
    core::Vec2 speed_limit_axis = core::Vec2::Zero();
};

/// What a control cycle concluded. Every status comes with a command within the acceleration limits.
enum class DwaStatus {
    ok,        ///< a trajectory was chosen; cmd is its velocity
    escaping,  ///< the robot started inside a high-cost zone; cmd leads out of it
    /// no trajectory keeps out of every walker's predicted zone (one is coming towards the robot); cmd is the
    /// trajectory that intrudes least, never within a contact radius (standing people's zones stay hard)
    yielding,
    rotating_to_goal,     ///< within xy tolerance: braking and turning to the goal heading
    goal_reached,         ///< within xy and yaw tolerance and stopped; cmd is zero
    no_valid_trajectory,  ///< every sample was rejected; cmd brakes (the caller may rotate or replan)
    path_blocked,         ///< no free path cell near the robot to steer to; cmd brakes (replan)
    off_map,              ///< the robot is not on the local costmap; cmd brakes
    empty_path,           ///< the global path has no poses; cmd brakes
};

/// A short name of `status` ("ok", "no_valid_trajectory", ...).
std::string_view to_string(DwaStatus status);

/// Why a sampled trajectory was not admissible.
enum class DwaRejection {
    none,           ///< admissible
    off_map,        ///< a pose left the local costmap
    collision,      ///< the footprint touches an obstacle (lethal, or unknown when configured) cell
    inscribed,      ///< the centre enters a cell of cost >= 253 (inscribed, or a person's zone)
    unreachable,    ///< the end point is cut off from the path or the local goal
    escape_failed,  ///< escape mode: heads deeper into the zone, gets no closer to its edge, or re-enters it
    person,         ///< enters a person's predicted zone (MovingZone), or their contact radius when inside it
};

/// A short name of `rejection`.
std::string_view to_string(DwaRejection rejection);

/// Raw critic values of one trajectory (see DwaCriticWeights for units) and the weighted total.
struct DwaCriticScores {
    double obstacle = 0.0;        ///< highest cell cost met (0..252) [cost]
    double path_distance = 0.0;   ///< end point to the path [m]
    double path_alignment = 0.0;  ///< forward point to the path [m]
    double goal_distance = 0.0;   ///< end point to the local goal [m]
    double goal_heading = 0.0;    ///< forward point to the pushed-forward local goal [m]
    double progress = 0.0;        ///< end point to the carrot, straight line [m]
    double oscillation = 0.0;     ///< axes sampled with a locked-out sign [count]
    double twirling = 0.0;        ///< |wz| [rad/s]
    /// Escape mode only: time until the trajectory leaves the zone [s]; for one still inside at the
    /// horizon, sim_time + remaining distance to the zone's edge / max_vel_trans.
    double escape = 0.0;
    /// Closeness to the people's predicted zones, in [0, 1]: max over the trajectory's steps and the zones
    /// the robot starts outside of, exp(-g^2 / (2 people_cost_distance^2)) of the clearance g >= 0 [1].
    double people = 0.0;
    /// Time integral of the depth inside the zones the robot starts inside of [m s] (0 when it starts
    /// outside every zone).
    double people_intrusion = 0.0;
    double total = 0.0;  ///< weighted sum; for a rejected trajectory, the sum of the critics scored
};

/// One sampled velocity with its scores.
struct DwaCandidate {
    bool present = false;                         ///< false when there is no such trajectory
    core::Twist2 twist;                           ///< the sampled velocity
    DwaCriticScores scores;                       ///< raw values and total
    DwaRejection rejection = DwaRejection::none;  ///< why it was rejected (none for the chosen one)
};

/// A forward-simulated trajectory: constant body velocity `twist`, poses every `dt` from the start.
struct DwaTrajectory {
    core::Twist2 twist;              ///< [m/s, rad/s]
    double dt = 0.0;                 ///< [s] between poses
    std::vector<core::Pose2> poses;  ///< start pose first; empty when nothing was chosen
};

/// The outcome of one control cycle. Reused across cycles: its buffers keep their capacity.
struct DwaResult {
    DwaStatus status = DwaStatus::no_valid_trajectory;
    core::Twist2 cmd;          ///< the command to send [m/s, rad/s]
    DwaTrajectory trajectory;  ///< the chosen trajectory (empty unless status is ok or escaping)
    DwaCandidate chosen;       ///< scores of the chosen trajectory
    /// The best-scored rejected trajectory among those that competed with the chosen one (scored before
    /// the rejection was found; its total lacks the obstacle term). Absent when none was rejected.
    DwaCandidate best_rejected;
    core::Vec2 local_goal = core::Vec2::Zero();  ///< the goal of the goal critics [m]
    core::Vec2 carrot = core::Vec2::Zero();      ///< the progress critic's point [m]
    costmap::CellWindow window;                  ///< cells the critics' fields cover
    std::size_t closest_path_index = 0;          ///< path pose nearest the robot
    std::size_t samples = 0;                     ///< velocity samples inside the window and speed limits
    std::size_t rolled_out = 0;                  ///< samples forward-simulated for collision
    std::size_t rejected = 0;                    ///< samples found inadmissible
    std::size_t person_rejections = 0;           ///< of those, rejected for a person's zone (DwaRejection::person)
    /// Id of the zone that rejected the most samples this cycle, or -1 (none rejected any): the person who
    /// blocks the way when status is no_valid_trajectory.
    int blocking_zone_id = -1;
    std::size_t zones_considered = 0;  ///< zones close enough to matter this cycle
};

}  // namespace emonav::planning
