#pragma once
/// \file
/// Parameters of the holonomic Dynamic Window Approach local planner (emonav::planning::DwaPlanner).
///
/// Sources of the defaults: Pepper's base limits as in the Pepper simulation (qibullet base_controller:
/// 0.55 m/s, 2.0 rad/s, 0.55 m/s^2, 3.0 rad/s^2), ROS dwa_local_planner / base_local_planner
/// (DWAPlanner.cfg, LocalPlannerLimits) and Nav2 DWB (nav2_params.yaml, humble). See docs/dwa.md.

#include "emonav/core/footprint.hpp"

namespace emonav::planning {

/// Weights of the trajectory critics. A trajectory's score is the weighted sum of the raw critic values
/// (lower is better); a weight of 0 switches a critic off. All weights must be finite and >= 0.
///
/// Distances are scored in metres. ROS DWA scores `bias * resolution * cells`, i.e. bias per metre, so
/// its biases carry over as they are; the biases 32 / 24 are the classic dwa_local_planner values that
/// Nav2's bringup still uses for DWB (PathDist/PathAlign 32, GoalDist/GoalAlign 24).
struct DwaCriticWeights {
    /// Per unit of the highest cell cost (0..252) met along the trajectory [1/cost] (Nav2 bringup
    /// BaseObstacle.scale 0.02; ROS occdist_scale 0.01). The local costmap carries the social layer, so
    /// this term steers the robot away from the decaying ring around a person's zone; the zone itself
    /// (>= 253) is a hard constraint. Kept small on purpose: at 0.02 a whole 252 ring is worth 0.09 m of
    /// path plus goal distance, so that goals inside an inflation gradient are still reached (a heavier
    /// weight, e.g. DWAPlanner.cfg's ratio 0.01 : 0.6, stalls the robot where the gradient's slope
    /// matches the goal critics').
    double obstacle = 0.02;
    /// Per metre from the trajectory's end to the global path (ROS path_distance_bias 32).
    double path_distance = 32.0;
    /// Per metre from the forward point (end + forward_point_distance along the heading) to the path
    /// (ROS alignment, scaled by path_distance_bias 32; DWB PathAlign.scale 32). Off within
    /// forward_point_distance of the goal, as in ROS.
    double path_alignment = 32.0;
    /// Per metre from the trajectory's end to the local goal, along free cells (ROS goal_distance_bias 24).
    double goal_distance = 24.0;
    /// Per metre from the forward point to the local goal pushed forward_point_distance further along the
    /// robot-to-goal direction, along free cells (ROS goal_front, scaled by goal_distance_bias 24; DWB
    /// GoalAlign.scale 24): rewards facing where the robot is going.
    double goal_heading = 24.0;
    /// Per metre (straight line) from the trajectory's end to the carrot, the path point carrot_distance
    /// ahead of the robot's closest path point. Not in ROS DWA; 0 keeps the ROS behaviour.
    double progress = 0.0;
    /// Per velocity axis whose sign flipped recently and is sampled with the forbidden sign (ROS
    /// OscillationCostFunction rejects such samples outright; a large finite penalty instead keeps the
    /// robot from ever freezing on it) [1/axis].
    double oscillation = 100.0;
    /// Per rad/s of |wz| (ROS twirling_scale 0.0; DWB Twirling scale 0 by default).
    double twirling = 0.0;
    /// Per second until a trajectory leaves the high-cost zone the robot starts in (escape mode only; not
    /// in ROS) [1/s]. For a trajectory still inside at the horizon the time is sim_time plus the remaining
    /// distance to the zone's edge at max_vel_trans. 50/s: leaving 0.1 s earlier is worth 0.2 m of goal
    /// distance at goal_distance 24.
    double escape = 50.0;
    /// Per unit of closeness to a person's predicted zone (DwaCriticScores::people, in [0, 1]) [1]. Not in
    /// ROS (which sees people only through the costmap). 8: touching a zone's edge is worth 0.25 m of path
    /// distance at path_distance 32, enough to prefer the wider of two admissible passes without pulling
    /// the robot off its path.
    double people = 8.0;
    /// Per metre-second of depth inside the zones of people the robot starts inside of (a walker came
    /// close, or the recovery ladder shrank the zone) [1/(m s)]. 40: leaving 0.1 m deeper for 1 s costs
    /// as much as 0.125 m of path distance.
    double people_intrusion = 40.0;

    /// Throws emonav::Error naming "DwaCriticWeights", the field and its value when a weight is negative
    /// or not finite.
    void validate() const;
};

/// Parameters of DwaPlanner. Defaults: Pepper as in its simulation (qibullet caps), ROS DWA/DWB
/// elsewhere. Velocities are body-frame (x forward, y left), SI units.
struct DwaParams {
    // ---------------------------------------------------------------- velocity and acceleration limits
    /// Largest forward velocity [m/s] (qibullet MAX_LINEAR_VELOCITY 0.55).
    double max_vel_x = 0.55;
    /// Smallest forward velocity [m/s]; 0 forbids reversing (ROS min_vel_x 0.0; Pepper has no rear laser).
    double min_vel_x = 0.0;
    /// Largest leftward velocity [m/s] (holonomic base; qibullet caps the planar speed at 0.55).
    double max_vel_y = 0.55;
    /// Smallest (most rightward) lateral velocity [m/s].
    double min_vel_y = -0.55;
    /// Cap on the planar speed hypot(vx, vy) [m/s] (ROS max_vel_trans; qibullet 0.55).
    double max_vel_trans = 0.55;
    /// Samples slower than this in translation AND slower than min_vel_theta in rotation are dropped, so
    /// that standing still is never chosen silently (ROS min_vel_trans 0.1 / min_vel_theta 0.4; lowered
    /// to stay below one control period of acceleration, acc_lim * control_period = 0.055 m/s and
    /// 0.3 rad/s, otherwise the planner could not start from rest) [m/s].
    double min_vel_trans = 0.05;
    /// See min_vel_trans [rad/s].
    double min_vel_theta = 0.2;
    /// Largest |wz| [rad/s] (qibullet MAX_ANGULAR_VELOCITY 2.0).
    double max_vel_theta = 2.0;
    /// Acceleration limit along x [m/s^2] (qibullet MAX_LINEAR_ACCELERATION 0.55).
    double acc_lim_x = 0.55;
    /// Acceleration limit along y [m/s^2] (qibullet MAX_LINEAR_ACCELERATION 0.55).
    double acc_lim_y = 0.55;
    /// Angular acceleration limit [rad/s^2] (qibullet MAX_ANGULAR_ACCELERATION 3.0).
    double acc_lim_theta = 3.0;

    // ---------------------------------------------------------------- sampling and simulation
    /// Velocity samples along x (DWB vx_samples 20).
    int vx_samples = 20;
    /// Velocity samples along y (ROS DWA vy_samples 10).
    int vy_samples = 10;
    /// Velocity samples of wz (ROS vth_samples 20, DWB vtheta_samples 20).
    int vth_samples = 20;
    /// Forward-simulation horizon [s] (ROS DWA and DWB sim_time 1.7).
    double sim_time = 1.7;
    /// Time step of the forward simulation [s]. ROS DWA steps by distance (sim_granularity 0.025 m) and
    /// DWB's bringup by 0.05 m; a 0.05 s step moves at most 0.0275 m at 0.55 m/s, below one 0.05 m cell.
    double sim_granularity = 0.05;
    /// Control period [s]: the dynamic window spans acc_lim * control_period around the current velocity
    /// (ROS sim_period = 1 / controller_frequency; 10 Hz is the emonav control loop's default).
    double control_period = 0.1;

    // ---------------------------------------------------------------- critics
    /// Critic weights.
    DwaCriticWeights weights;
    /// Distance ahead of the trajectory's end along its heading where alignment critics look [m]
    /// (ROS forward_point_distance 0.325).
    double forward_point_distance = 0.325;
    /// Arc length ahead of the robot's closest path point where the progress carrot sits [m] (emonav).
    double carrot_distance = 1.0;
    /// Half side of the square window around the robot in which the path and goal distance fields are
    /// computed; the local goal is the last path point inside it [m] (ROS uses the whole local costmap;
    /// a window bounds the cost per cycle). Enlarged automatically to cover the reachable area.
    double field_radius = 2.0;
    /// Unknown cells (255) count as obstacles for the footprint (ROS rejects NO_INFORMATION).
    bool unknown_is_obstacle = true;
    /// [m] length scale of the people critic's closeness exp(-g^2 / (2 d^2)) to a predicted zone (emonav;
    /// 0.2 m: closeness 0.61 at 0.2 m outside the zone, 0.01 at 0.6 m; the social layer's Gaussian keeps
    /// the wider berth).
    double people_cost_distance = 0.2;
    /// [m] slack of the zone check: a pose this much inside a predicted zone still passes, half a 0.05 m
    /// cell, so that a path along the social layer's rasterised zone edge stays admissible (emonav).
    double zone_tolerance = 0.025;

    // ---------------------------------------------------------------- oscillation suppression
    /// Distance to travel before a sign lock is lifted [m] (ROS oscillation_reset_dist 0.05).
    double oscillation_reset_dist = 0.05;
    /// Rotation before a sign lock is lifted [rad] (ROS oscillation_reset_angle 0.2).
    double oscillation_reset_angle = 0.2;
    /// vy and wz sign flips count only while |vx| is at most this [m/s] (DWB x_only_threshold 0.05).
    double oscillation_x_only_threshold = 0.05;

    // ---------------------------------------------------------------- goal
    /// Goal position tolerance [m] (ROS xy_goal_tolerance 0.1).
    double xy_goal_tolerance = 0.1;
    /// Goal heading tolerance [rad] (ROS yaw_goal_tolerance 0.1).
    double yaw_goal_tolerance = 0.1;
    /// Cap the planar speed near the goal at sqrt(2 * min(acc_lim_x, acc_lim_y) * distance), the speed
    /// from which the robot can still stop on the goal (emonav; ROS relies on the goal critic alone).
    bool slow_down_near_goal = true;

    // ---------------------------------------------------------------- robot
    /// The robot's outline (default Pepper's 0.30 m circle, core::Footprint::pepper()).
    core::Footprint footprint = core::Footprint::pepper();

    /// Pepper's NAOqi ALMotion move profile, the gentler alternative to the simulation caps: MaxVelXY
    /// 0.35 m/s, MaxVelTheta 1.0 rad/s, MaxAccXY 0.3 m/s^2, MaxAccTheta 0.75 rad/s^2 (ALMotion defaults).
    /// min_vel_trans / min_vel_theta are lowered to 0.025 m/s and 0.05 rad/s to stay below one control
    /// period of acceleration (0.03 m/s, 0.075 rad/s).
    static DwaParams naoqi();

    /// Throws emonav::Error naming "DwaParams", the field and its value on: a non-finite value; max < min
    /// for a velocity range; min_vel_x > 0 or max_vel_x < 0 (and likewise y: zero must be in the range);
    /// max_vel_trans, max_vel_theta, acceleration limits, sim_time, sim_granularity, control_period not
    /// > 0; sim_granularity > sim_time; sample counts < 1 or > 200; negative min speeds, distances or
    /// tolerances; min_vel_trans above the speed reachable in one control period from rest while
    /// min_vel_theta is too (the planner could never start); and invalid weights (DwaCriticWeights).
    void validate() const;
};

}  // namespace emonav::planning

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/planning/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/planning/impl/dwa_params.hpp"
#endif
