#pragma once
/// \file
/// Parameters of emonav::nav::SocialNavigator, one validated struct: the people pipeline, the costmaps, the
/// global and local planners, and the navigator's own parts (prediction, social manners, the recovery ladder,
/// the last-line safety check). Sources of every default are given field by field; docs/navigation.md
/// explains each part.

#include <cstdint>
#include <limits>
#include <string_view>

#include "emonav/core/footprint.hpp"
#include "emonav/costmap/navigation_costmaps.hpp"
#include "emonav/costmap/social_layer.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "emonav/planning/dijkstra_planner.hpp"
#include "emonav/planning/dwa_params.hpp"
#include "emonav/proxemics/policy.hpp"

namespace emonav::nav {

/// The local controller.
enum class LocalController : std::uint8_t {
    dwa,       ///< planning::DwaPlanner on the local costmap with people checked in time (the default)
    follower,  ///< a holonomic carrot follower on the global path: no local avoidance (fast studies)
};
/// "dwa" | "follower".
std::string_view to_string(LocalController c);
/// Parses "dwa" | "follower"; throws emonav::Error naming `where` otherwise.
LocalController parse_local_controller(std::string_view text, std::string_view where = "local_controller");

/// Which side the robot keeps to when a walker comes towards it.
enum class Side : std::uint8_t {
    right,  ///< pass the oncoming person left shoulder to left shoulder (right-hand traffic)
    left,   ///< the mirror image
    none,   ///< no preference
};
/// "right" | "left" | "none".
std::string_view to_string(Side s);
/// Parses "right" | "left" | "none"; throws emonav::Error naming `where` otherwise.
Side parse_side(std::string_view text, std::string_view where = "keep_side");

/// How people's motion is predicted: constant velocity from the tracker, with an uncertainty that grows with
/// the prediction time.
struct PredictionParams {
    /// [m/s] people slower than this are standing: their velocity is taken as zero (tracker jitter) and their
    /// zone is drawn into the costmaps' social layers; faster ones are walkers, planned against where they
    /// will be. emonav 0.3 (nav2_social_costmap_plugin ignores speeds below 0.1 as jitter; a standing
    /// person's tracked speed reaches about 0.25 m/s here).
    double walker_speed = 0.3;
    /// [1] relative error of a walker's predicted speed: at prediction time t they are anywhere between
    /// 1 - speed_error and 1 + speed_error times their constant-velocity displacement, so the predicted zone
    /// grows along their path with time (emonav 0.2: the tracker's speed error at walking speed).
    double speed_error = 0.2;
    /// [m/s] growth of a walker's zone radius per second of prediction, across their path as well (emonav 0:
    /// a heading error is already covered by the zone's size; a few 0.01 m/s make every pass wider).
    double growth = 0.0;
    /// [m] added to a walker's zone for the tracker's error on a moving person (its estimate lags a walker by
    /// about 0.1 s, 0.1 m at walking speed; emonav 0.1).
    double walker_margin = 0.1;
    /// [s] a walker's zone is stretched ahead of them by their velocity times this, so that the robot passes
    /// behind a crossing walker rather than in front (emonav: 0.6 s, 0.5 m ahead at 0.8 m/s).
    double front_time = 0.6;
    /// [s] how far ahead the global plan sees walkers (the local planner sees them over its own horizon,
    /// DwaParams::sim_time): long enough to step aside for an oncoming walker in time (emonav 4 s: at a
    /// closing speed of 1.5 m/s, 6 m ahead).
    double plan_horizon = 4.0;
    /// [s] in the global plan a cell is kept free for a walker from the robot's earliest arrival there minus
    /// this slack on (the robot may pass where the walker has already been): emonav 1.0 s.
    double arrival_slack = 1.0;
    /// Throws emonav::Error naming "PredictionParams", the field and its value when out of range.
    void validate() const;
};

/// Social manners, each switchable. See docs/navigation.md ("Manners").
struct MannersParams {
    /// Slow down near people: the planar speed is capped at
    ///   near_speed + (max_vel_trans - near_speed) * clamp(gap / slow_distance, 0, 1)
    /// where gap is the smallest clearance to a person's zone (now or at their predicted position within
    /// the local horizon). emonav: on.
    bool slow_down = true;
    /// [m/s] speed cap at a zone's edge; emonav 0.25 (Pepper's ALMotion default walking speed is 0.35).
    double near_speed = 0.25;
    /// [m] clearance to a zone from which the full speed is allowed; emonav 1.0 m.
    double slow_distance = 1.0;
    /// Side to keep for oncoming walkers: the global plan writes side_cost on the wrong side of their
    /// predicted lane. emonav: right.
    Side keep_side = Side::right;
    /// [cost] costmap value written on the wrong side (0 = off, at most 252, never blocking); emonav 120: a
    /// cell there costs 146 instead of 50 to cross with navfn's cost model.
    double side_cost = 120.0;
    /// [m] width of the wrong-side band beyond the lane's zone radius; emonav 1.5 m (a corridor's half).
    double side_width = 1.5;
    /// [deg] a walker is oncoming when their heading differs from the robot's direction to its goal by more
    /// than this; emonav 120.
    double oncoming_angle_deg = 120.0;
    /// Throws emonav::Error naming "MannersParams", the field and its value when out of range.
    void validate() const;
};

/// The recovery ladder, climbed when no admissible trajectory or no plan exists: wait, then back off, then
/// shrink the blocking zones step by step towards the physical-safety distance (each step a counted,
/// deliberate violation), then report `blocked` and stop.
struct RecoveryParams {
    /// [s] first rung: stand still this long (a walker may pass); emonav 2.0 s.
    double wait_time = 2.0;
    /// [s] second rung: back away from the nearest blocking person or obstacle this long; 0 skips it.
    /// emonav 1.5 s.
    double backoff_time = 1.5;
    /// [m/s] speed of the back-off; emonav 0.15 m/s.
    double backoff_speed = 0.15;
    /// [m] third rung: each step shrinks the blocking people's zones by this; emonav 0.1 m.
    double shrink_step = 0.1;
    /// [s] time between shrink steps; emonav 0.5 s.
    double shrink_period = 0.5;
    /// [m] physical-safety distance = robot radius + person body radius (ProxemicsParams) + this margin: no
    /// zone is ever shrunk below it; emonav 0.15 m (0.05 m more than the safety check's person_margin, so
    /// that a pass at the shrunk zone's edge never trips the safety check).
    double safety_margin = 0.15;
    /// [s] no progress along the path for this long counts as stuck (the ladder starts), even while the
    /// local planner still finds trajectories (e.g. it turns in place at a zone's edge); emonav 8 s.
    double stall_time = 8.0;
    /// [m] the progress that resets the stall timer: remaining path length or distance to the goal reduced
    /// by this much; emonav 0.25 m.
    double stall_progress = 0.25;
    /// [s] while blocked, the navigator tries to plan again this often; emonav 1.0 s.
    double blocked_retry_period = 1.0;
    /// [s] this long without being stuck drops the ladder back to its bottom rung (a shorter way forward
    /// that closes again resumes the ladder where it was); emonav 2.0 s.
    double clear_time = 2.0;
    /// Throws emonav::Error naming "RecoveryParams", the field and its value when out of range.
    void validate() const;
};

/// The last-line safety check on every command: the commanded motion, held for one control period and then
/// braked at the acceleration limits, must not bring the robot closer to a scan point than the footprint plus
/// obstacle_margin, or closer to a person's predicted centre than the physical-safety distance, unless it
/// gets no closer than braking at once would. A command that fails is replaced by the safe one (braking, or
/// stepping away) that keeps the most clearance.
struct SafetyParams {
    bool enabled = true;  ///< emonav: on
    /// [m] beyond the footprint's circumscribed radius; emonav 0.02 m: a contact begins a centimetre before
    /// the footprint meets a wall (the simulator's collision skin, a real base's bumper), and a wider margin
    /// would cut the local planner's passes through doors.
    double obstacle_margin = 0.02;
    /// [m] more clearance, on top of obstacle_margin, to scan points that the static map does not explain
    /// (SafetyCheck::set_static_map): they may be a person the detector missed, whose body reaches past the
    /// legs the laser sees; emonav 0.1 m.
    double unmapped_margin = 0.1;
    /// [m] the physical-safety distance of the check is robot radius + person body radius (ProxemicsParams)
    /// + this margin; emonav 0.1 m.
    double person_margin = 0.1;
    /// [m] check horizon beyond the robot's own stopping time, for people walking towards it; emonav 0.5 s.
    double look_ahead = 0.5;
    /// Throws emonav::Error naming "SafetyParams", the field and its value when out of range.
    void validate() const;
};

/// The carrot follower (LocalController::follower).
struct FollowerParams {
    double lookahead = 0.6;     ///< [m] carrot distance along the path; emonav
    double max_speed = 0.5;     ///< [m/s] cruise speed (Pepper's limit is 0.55); emonav
    double max_yaw_rate = 1.0;  ///< [rad/s] yaw-rate limit; emonav
    double slow_radius = 0.8;   ///< [m] linear slow-down towards the goal within this distance; emonav
    /// Throws emonav::Error naming "FollowerParams", the field and its value when not finite and > 0.
    void validate() const;
};

/// Everything the navigator needs. Defaults: Pepper, the paper, ROS costmap_2d / navfn / DWA, and emonav's
/// own choices where the navigator adds to them.
struct NavigatorParams {
    /// The robot's outline, used by the costmaps and the local planner (padded by footprint_padding) and the
    /// safety check (dwa.footprint and proxemics.robot_radius are overwritten from it). Pepper's 0.30 m
    /// circle.
    core::Footprint footprint = core::Footprint::pepper();
    /// [m] the costmaps and the local planner plan with the footprint grown by this (costmap_2d's
    /// footprint_padding, default 0.01 m); emonav one 0.05 m cell: a map_server or rasterised map marks a
    /// cell lethal when its centre is inside an obstacle, so the obstacle's outline reaches up to half a
    /// cell's diagonal (0.035 m) beyond the lethal cells. The safety check and the people's
    /// physical-safety distance use the footprint itself.
    double footprint_padding = 0.05;
    /// [m] the goal counts as reached within this distance of the robot's centre; emonav's simulation 0.25.
    double goal_tolerance = 0.25;
    /// [s] a scan older than this stops the robot (status sensor_timeout): never a drive on stale data.
    /// Applies with the detector as the people source, and with the caller's people once any scan has been
    /// given (a caller without a laser, who never gives one, is not stopped). emonav 0.5 s (five 10 Hz scans).
    double scan_timeout = 0.5;

    // ------------------------------------------------------------- people
    perception::LegDetectorParams detector;  ///< leg_tracker's segmentation defaults
    /// See PeopleTrackerParams; with a detector, min_leg_probability is replaced by the detector's threshold
    /// (LegDetectorParams::leg_threshold, else the model's calibrated decision threshold).
    perception::PeopleTrackerParams tracker;
    proxemics::ProxemicsParams proxemics;  ///< paper radii 0.5 / 1.0 / 1.5 m
    /// [m] added to every planned zone radius (e.g. for tracking error); emonav 0.
    double zone_margin = 0.0;
    /// [s] with the detector, a standing person whose track ends (out of the laser's view, occluded, or
    /// missed) is remembered where they stood, zone and all, for up to this long, until a beam of the scan
    /// passes through where they stood or a tracked person appears there: a robot that turns away from
    /// someone must not plan through them. emonav 30 s; 0: off.
    double people_memory = 30.0;
    /// [s] the same for a walker: their track ended (out of view behind a robot that turned, or occluded),
    /// they are believed to walk on at their last velocity, predicted as before, for up to this long.
    /// emonav 2 s (a walker at 1 m/s is 2 m on by then); 0: off.
    double walker_memory = 2.0;
    /// Social layer of both costmaps. emonav: covariance 0.03 m^2 instead of ROS's 0.25, so that the
    /// Gaussian tail beyond the zone reaches about 0.35 m (not 1.01 m) and the clearance the robot keeps
    /// follows the zone radius, as in the paper (docs/simulation.md, docs/navigation.md).
    costmap::SocialLayerParams social = default_social();
    /// The global plan also sees people (standing people's zones, walkers' predicted lanes). The paper's
    /// global costmap has 3 layers and leaves people to the local planner; see docs/navigation.md.
    bool social_in_global_plan = true;
    PredictionParams prediction;
    MannersParams manners;

    // ------------------------------------------------------------- costmaps
    double local_size = 6.0;            ///< [m] side of the rolling local costmap (make_local_costmap default)
    double local_update_period = 0.2;   ///< [s] costmap_2d's local update_frequency 5 Hz
    double inflation_radius = 0.55;     ///< [m] costmap_2d InflationLayer default
    double cost_scaling_factor = 10.0;  ///< [1/m] costmap_2d InflationLayer default
    double obstacle_range = 2.5;        ///< [m] costmap_2d obstacle_range
    double raytrace_range = 3.0;        ///< [m] costmap_2d raytrace_range
    /// Unobserved cells are unknown (else free); costmap_2d's track_unknown_space, default false here (a
    /// robot with a full static map).
    bool track_unknown_space = false;

    // ------------------------------------------------------------- planners
    planning::DijkstraParams dijkstra;  ///< navfn's cost model
    /// [s] global replanning period (also replans when the path ahead is blocked); 2 Hz, twice nav2
    /// planner_server's 1 Hz, for the walkers.
    double replan_period = 0.5;
    /// [m] path length ahead checked every tick for new obstacles and zones.
    double block_check_distance = 2.0;
    /// [1] a periodic replan keeps the path being followed while it is still traversable and costs at most
    /// (1 + plan_hysteresis) times the new plan (from the robot's position, on the new plan map): with
    /// people moving, two routes of nearly equal cost would otherwise alternate and the robot dither
    /// between them. emonav 0.2; 0 always takes the new plan.
    double plan_hysteresis = 0.2;
    LocalController local_controller = LocalController::dwa;
    planning::DwaParams dwa = default_dwa();  ///< the local planner (footprint overwritten)
    FollowerParams follower;                  ///< the carrot follower

    RecoveryParams recovery;
    SafetyParams safety;

    /// DwaParams defaults with 8 x 5 x 8 velocity samples (the ROS 20 x 10 x 20 costs 10x more per tick) and
    /// field_radius 1.0 m: the critics' fields then cover only what the horizon can reach (the planner
    /// enlarges the window to reach + forward point + 2 cells: 0.55 m/s x 1.7 s + 0.325 m + 0.1 m = 1.36 m).
    static planning::DwaParams default_dwa() {
        planning::DwaParams p;
        p.field_radius = 1.0;
        p.vx_samples = 8;
        p.vy_samples = 5;
        p.vth_samples = 8;
        return p;
    }
    /// SocialLayerParams defaults with covariance 0.03 m^2 (see `social`).
    static costmap::SocialLayerParams default_social() {
        costmap::SocialLayerParams p;
        p.covariance = 0.03;
        return p;
    }
    /// Throws emonav::Error naming "NavigatorParams" (or the nested struct), the field and its value.
    void validate() const;
};

/// The navigator's global costmap parameters (static + obstacle + inflation; one laser source with the
/// obstacle and raytrace ranges; inflation at least the footprint's circumscribed radius).
costmap::GlobalCostmapParams global_costmap_params(const NavigatorParams& params);
/// The navigator's local costmap parameters (the same layers in a local_size window; the social layer is
/// appended by the navigator).
costmap::LocalCostmapParams local_costmap_params(const NavigatorParams& params);

}  // namespace emonav::nav

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/navigator_params.hpp"
#endif
