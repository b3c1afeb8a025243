#pragma once
/// \file
/// Inputs and outputs of the DWA local planner: robot state, status codes, critic scores, trajectories.

#include <cstddef>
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
};

/// What a control cycle concluded. Every status comes with a command within the acceleration limits.
enum class DwaStatus {
    ok,                   ///< a trajectory was chosen; cmd is its velocity
    escaping,             ///< the robot started inside a high-cost zone; cmd leads out of it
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
    double total = 0.0;           ///< weighted sum; for a rejected trajectory, the sum of the critics scored
};

/// One sampled velocity with its scores.
struct DwaCandidate {
    bool present = false;                            ///< false when there is no such trajectory
    core::Twist2 twist;                              ///< the sampled velocity
    DwaCriticScores scores;                          ///< raw values and total
    DwaRejection rejection = DwaRejection::none;     ///< why it was rejected (none for the chosen one)
};

/// A forward-simulated trajectory: constant body velocity `twist`, poses every `dt` from the start.
struct DwaTrajectory {
    core::Twist2 twist;               ///< [m/s, rad/s]
    double dt = 0.0;                  ///< [s] between poses
    std::vector<core::Pose2> poses;   ///< start pose first; empty when nothing was chosen
};

/// The outcome of one control cycle. Reused across cycles: its buffers keep their capacity.
struct DwaResult {
    DwaStatus status = DwaStatus::no_valid_trajectory;
    core::Twist2 cmd;             ///< the command to send [m/s, rad/s]
    DwaTrajectory trajectory;     ///< the chosen trajectory (empty unless status is ok or escaping)
    DwaCandidate chosen;          ///< scores of the chosen trajectory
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
};

}  // namespace emonav::planning
