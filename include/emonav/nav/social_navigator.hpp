#pragma once
/// \file
/// emonav::nav::SocialNavigator: the whole navigation loop of the paper as one library object, with no
/// simulator and no middleware. Per control tick it takes the time, the robot's pose and odometry velocity,
/// the latest laser scan with its sensor pose, and optionally the people (with emotions) from the caller's
/// own perception, and returns a velocity command with diagnostics. Inside: leg detector + tracker (or the
/// given people), the emotion source, the global costmap (static + obstacle + inflation) and the rolling
/// local costmap (+ social layer), Dijkstra with people's predicted lanes, the DWA with people checked in
/// time, social manners, the recovery ladder and a last-line safety check. See docs/navigation.md.

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/planning/dwa_types.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/planning/path.hpp"
#include "emonav/proxemics/emotion_source.hpp"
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
    double time = 0.0;                       ///< [s] the caller's clock; must not go backwards
    core::Pose2 robot_pose;                  ///< [m, rad] in the map frame (REP-105 map)
    core::Twist2 velocity;                   ///< [m/s, rad/s] body-frame odometry velocity
    /// The latest scan, or null when no new scan arrived this tick (the costmaps then keep the last one).
    const core::LaserScan* scan = nullptr;
    core::Pose2 sensor_pose;                 ///< [m, rad] map-frame pose of the scan's sensor
    /// People from the caller's own perception (map frame; ids stable across ticks; emotion and age as the
    /// caller knows them), or null to use the navigator's leg detector on the scan (needs a forest).
    const std::vector<proxemics::Person>* people = nullptr;
};

/// A person as the navigator planned with them this tick.
struct PlannedPerson {
    proxemics::Person person;        ///< as perceived and annotated (map frame)
    double planned_radius = 0.0;     ///< [m] the policy's zone for them (+ zone_margin)
    double effective_radius = 0.0;   ///< [m] the zone kept this tick: planned, less any deliberate shrink, plus walker_margin for a walker
    bool walker = false;             ///< planned against where they will be (speed >= walker_speed)
};

/// Counters over the navigator's life (since construction or reset_stats()).
struct NavigatorStats {
    long ticks = 0;
    long replans = 0;                ///< global plans computed
    long plan_failures = 0;          ///< plans that found no path with people
    long no_trajectory_ticks = 0;    ///< ticks on which the local planner found no admissible trajectory
    long safety_cuts = 0;            ///< commands replaced by the last-line safety check
    long waits = 0;                  ///< times the recovery ladder started (first rung)
    long backoffs = 0;               ///< times it reached the second rung
    long zone_shrink_steps = 0;      ///< deliberate zone shrink steps
    double zone_shrunk_time_s = 0.0; ///< [s] time with at least one zone shrunk
    double max_zone_shrink_m = 0.0;  ///< [m] the largest shrink applied to any zone
    double blocked_time_s = 0.0;     ///< [s] time in status blocked
    double no_path_time_s = 0.0;     ///< [s] time in status no_path
};

/// One tick's output. Owned by the navigator; valid until the next tick().
struct NavigatorOutput {
    core::Twist2 cmd;                           ///< [m/s, rad/s] the velocity command (body frame)
    NavStatus status = NavStatus::idle;
    planning::DwaStatus local_status = planning::DwaStatus::empty_path;  ///< the DWA's status (dwa controller)
    bool replanned = false;                     ///< a global plan was computed this tick
    bool safety_cut = false;                    ///< the safety check replaced the planner's command
    double speed_limit = 0.0;                   ///< [m/s] the manners' speed cap this tick (inf: none)
    const planning::Path* plan = nullptr;       ///< the global path being followed (may be empty)
    const planning::DwaTrajectory* trajectory = nullptr;  ///< the chosen local trajectory (may be empty)
    const std::vector<PlannedPerson>* people = nullptr;   ///< the people of this tick
    /// Each person's zone as predicted over the local horizon (same order as people).
    const std::vector<planning::MovingZone>* predictions = nullptr;
};

/// The navigation loop. Not thread-safe; one object per robot. No allocation per tick once the buffers have
/// grown to the largest scan, people count and path seen (a test counts them).
class SocialNavigator {
public:
    /// A navigator on `static_map` (map frame; map_server or a simulator's map). With `forest`, people come
    /// from the leg detector on the scan unless the caller passes people; without, only from the caller.
    /// Throws emonav::Error on invalid params or an empty map.
    SocialNavigator(const costmap::Costmap2D& static_map, const NavigatorParams& params,
                    std::optional<perception::RandomForest> forest = std::nullopt);
    ~SocialNavigator();
    SocialNavigator(SocialNavigator&&) noexcept;
    SocialNavigator& operator=(SocialNavigator&&) noexcept;

    /// The emotion source that annotates the people every tick (after the tracker, or the caller's people).
    /// Null (the default) leaves their emotions as they are: unknown for the detector's tracks, which then
    /// get the neutral zone.
    void set_emotion_source(std::unique_ptr<proxemics::EmotionSource> source);

    /// Starts navigating to `goal` (map frame; the goal's yaw is not required). Throws emonav::Error on a
    /// non-finite goal. The next tick plans at once.
    void set_goal(const core::Pose2& goal);
    /// Stops navigating (status idle).
    void cancel_goal();
    /// The current goal, if any.
    std::optional<core::Pose2> goal() const;

    /// One control tick. Throws emonav::Error (naming the field) on a non-finite pose or velocity, a time
    /// earlier than the last tick's, a malformed scan or person; nothing is changed then.
    const NavigatorOutput& tick(const NavigatorInput& input);

    /// The output of the last tick.
    const NavigatorOutput& output() const;
    /// Counters since construction.
    const NavigatorStats& stats() const;
    /// The parameters in use (validated, with the footprint copied into the nested structs).
    const NavigatorParams& params() const;
    /// The global costmap (static + obstacle + inflation) as of the last plan.
    const costmap::Costmap2D& global_costmap() const;
    /// What the global planner planned on last: the global costmap + people, when social_in_global_plan.
    const costmap::Costmap2D& plan_map() const;
    /// The rolling local costmap (static + obstacle + inflation + social) as of the last update.
    const costmap::Costmap2D& local_costmap() const;
    /// The local planner's full result of the last tick (dwa controller).
    const planning::DwaResult& local_result() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace emonav::nav
