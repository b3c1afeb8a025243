#pragma once
/// \file
/// The closed loop: the Box2D world supplies the scan, the robot's pose and odometry, and (optionally) the
/// people as ground truth; nav::SocialNavigator, the library's navigation loop, turns them into Pepper's
/// command; the metrics are taken on ground truth, judging each person against their TRUE zone. The same
/// navigator runs on a robot (docs/navigation.md); the simulator adds only the world and the judging.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/metrics/episode.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/nav/social_navigator.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/sim/scenario.hpp"
#include "emonav/sim/world.hpp"

namespace emonav::sim {

/// Where the loop's people come from.
enum class PeopleSource : std::uint8_t {
    ground_truth,  ///< the world's people within the laser's range and field of view, with Gaussian noise
    detector,      ///< the navigator's LegDetector (a trained forest file) + PeopleTracker on the simulated scan
};
/// "ground_truth" | "detector".
std::string_view to_string(PeopleSource s);
/// Parses "ground_truth" | "detector"; throws emonav::Error naming `where` otherwise.
PeopleSource parse_people_source(std::string_view text, std::string_view where = "people_source");

/// The local controller (the navigator's nav::LocalController): "dwa" | "follower".
using LocalPlanner = nav::LocalController;
/// Parses "dwa" | "follower" (nav::parse_local_controller); throws emonav::Error naming `where` otherwise.
LocalPlanner parse_local_planner(std::string_view text, std::string_view where = "local_planner");

/// How an episode ended.
enum class EpisodeEnd : std::uint8_t {
    goal,        ///< the robot reached its goal
    stuck,       ///< time limit; the robot moved less than 0.5 m in the last 10 s (and was not blocked)
    blocked,     ///< time limit; the navigator ended stopped (blocked, or no path with the obstacles it saw)
    infeasible,  ///< time limit; no path to the goal even on the static map without people
    slow,        ///< time limit while still making progress
};
/// "goal", "stuck", "blocked", "infeasible", "slow".
std::string_view to_string(EpisodeEnd e);

/// The simulator's own parameters, and the navigator's. Scenario `overrides` (e.g. "runner.max_speed",
/// "proxemics.angry_radius", "dwa.sim_time", "manners.keep_side") are applied on top by apply_overrides().
/// The defaults run the paper's whole pipeline through the navigator: leg detector + tracker on the
/// simulated scan, the emotion source, the costmaps, Dijkstra and DWA, with prediction, manners, recovery and
/// the safety check.
struct RunnerParams {
    PeopleSource people_source = PeopleSource::detector;  ///< see PeopleSource
    /// Forest file for PeopleSource::detector; empty = the shipped model, found by
    /// perception::default_leg_model_path() (EMONAV_LEG_MODEL, then the installed and source copies).
    std::string leg_model;
    /// Probability in [0, 1] that the emotion the robot recognises for a person it "knows" (emotion_known)
    /// is the true one; otherwise one of the other two emotions, uniformly. 1 = the true emotion (the
    /// paper's known case). Below 1 a proxemics::NoisyEmotionSource draws per track (sticky: redrawn when
    /// a track is new or was missing the tick before), seeded from the scenario seed, and reports the
    /// recogniser's confidence, which for this matrix equals the accuracy: below the policy's
    /// confidence_threshold (0.5) the planned zone is blended towards the neutral one, so at accuracy 0 it
    /// is always neutral. People the robot does not know are always `unknown` (neutral zone).
    double emotion_accuracy = 1.0;
    double truth_position_std = 0.03;  ///< [m] noise of ground-truth people positions (per axis, per tick)
    /// The navigator. Per scenario the loop sets the footprint (Pepper's radius), the speed limits
    /// (max_linear), the control period and the goal tolerance from the scenario.
    nav::NavigatorParams navigator;
    /// Record the navigator's diagnostics per tick into RunResult (plans, local trajectories, predictions)
    /// for the replay page; the run itself is the same. Off by default (the logs grow with the episode: about
    /// 1 KB a tick, 3 KB with their replay; sim::diagnostic_bytes_per_tick counts them in the memory
    /// estimate); `emonav sim` and the study's replays turn it on.
    bool record_diagnostics = false;
    /// [MiB] an episode whose memory estimate (sim::estimate_episode_memory: costmaps, planner buffers,
    /// trajectory logs) exceeds this is refused before anything is built. 2048 MiB = 2 GiB lets one episode
    /// use a quarter of an 8 GB machine (a 550 m square world at 0.05 m); raise it per scenario with the
    /// override runner.memory_limit_mib or per run with `emonav sim --memory-limit-mib`. Engineering choice.
    double memory_limit_mib = 2048.0;

    /// Throws emonav::Error naming RunnerParams (or the navigator's struct) and the field.
    void validate() const;
    /// Applies "section.field" -> value overrides (sections runner, proxemics, social, dijkstra, dwa,
    /// prediction, manners, recovery, safety; docs/scenarios.md lists the keys). Throws emonav::Error naming
    /// `source` and the key for an unknown key or a bad value; nothing is changed then.
    void apply_overrides(const std::map<std::string, std::string>& overrides, const std::string& source);
};

/// The navigator's parameters for one scenario: `params.navigator` with Pepper's radius, speed limits, the
/// control period and the goal tolerance taken from the scenario.
nav::NavigatorParams navigator_params(const RunnerParams& params, const Scenario& scenario);

/// One control tick of the episode (ground truth). The people of the tick are in RunResult's flat logs.
struct TickSample {
    double t = 0.0;      ///< [s]
    core::Pose2 robot;   ///< [m, rad]
    int collisions = 0;  ///< contact onsets of the robot with anything so far (Box2D)
};

/// The navigator's diagnostics of one tick (RunnerParams::record_diagnostics); ranges index RunResult's flat
/// diagnostic logs.
struct NavTickLog {
    nav::NavStatus status = nav::NavStatus::idle;
    planning::DwaStatus local_status = planning::DwaStatus::empty_path;
    bool safety_cut = false;
    double speed_limit = 0.0;          ///< [m/s] the manners' cap (inf: none)
    std::size_t plan = 0;              ///< index into RunResult::plans of the plan followed (an empty Path: none)
    std::size_t trajectory_begin = 0;  ///< [begin, end) of RunResult::trajectory_poses: the chosen local trajectory
    std::size_t trajectory_end = 0;
    std::size_t zones_begin = 0;  ///< [begin, end) of RunResult::zone_log: the people's predicted zones
    std::size_t zones_end = 0;
};

/// The outcome of one episode.
struct RunResult {
    std::string name;
    metrics::EpisodeMetrics metrics;      ///< ground-truth metrics (true zones)
    std::vector<metrics::SiiSample> sii;  ///< SII over time
    std::vector<TickSample> ticks;        ///< the trajectory
    std::size_t people_count = 0;         ///< people per tick in the logs below (the scenario's people)
    /// Per tick, per person (scenario order): TRUE emotion, position, velocity; ticks.size() * people_count.
    std::vector<proxemics::Person> people_log;
    /// Per tick, per person: the zone radius the robot planned with [m], 0 = not seen that tick.
    std::vector<double> planned_radius_log;
    /// Person `i` (scenario order) at tick `k`; both must be in range.
    const proxemics::Person& person_at(std::size_t k, std::size_t i) const { return people_log[k * people_count + i]; }
    /// Planned zone radius [m] of person `i` at tick `k`; both must be in range.
    double planned_radius_at(std::size_t k, std::size_t i) const { return planned_radius_log[k * people_count + i]; }
    std::vector<double> true_radius;            ///< per person (scenario order): true zone radius [m]
    std::vector<double> body_radius;            ///< per person (scenario order): body circle radius [m]
    double robot_radius = core::kPepperRadius;  ///< [m] the robot's collision circle (the scenario's PepperParams)
    int world_collisions = 0;                   ///< contact onsets robot vs anything (Box2D); = contacts.onsets
    ContactStats contacts;                      ///< the contacts split by fault (robot-caused or other)
    std::vector<ContactEvent> contact_events;   ///< every contact onset, in time order
    bool reached_goal = false;
    EpisodeEnd end = EpisodeEnd::slow;  ///< how it ended (goal, or the time limit's reason)
    /// A path to the goal exists on the static map without people (the robot's start and goal free).
    bool feasible_without_people = true;
    nav::NavigatorStats navigator;  ///< the navigator's counters (recovery, shrinks, safety cuts)
    double sim_time_s = 0.0;        ///< simulated time [s]
    double wall_time_s = 0.0;       ///< wall-clock time of the loop [s]
    double real_time_factor = 0.0;  ///< sim_time / wall_time
    int replans = 0;                ///< = navigator.replans
    int plan_failures = 0;          ///< = navigator.plan_failures
    int dwa_no_trajectory = 0;      ///< control ticks on which the DWA found no valid trajectory
    std::uint64_t state_hash =
        0;  ///< running hash of the world states and the perceived people's positions (determinism)
    /// The static map (walls, obstacles, furniture footprints) for figures.
    costmap::Costmap2D static_map;
    /// The static world for figures: outlines of walls/obstacles/furniture, bounds.
    std::vector<std::vector<core::Vec2>> outlines;
    core::Vec2 bounds_min = core::Vec2::Zero(), bounds_max = core::Vec2::Zero();
    core::Vec2 goal = core::Vec2::Zero();

    // Diagnostics (RunnerParams::record_diagnostics; empty otherwise).
    /// Per tick but the last (at which the episode ends and the navigator does not run): ticks.size() - 1
    /// entries, or none when the episode ended at its first tick.
    std::vector<NavTickLog> nav_log;
    /// Every global plan followed, in order, each stored once per run of ticks that followed it, as its
    /// vertices: the poses the planner places along a straight segment (every pose_spacing_cells) are left
    /// out, so the polyline is the same (sim::plan_vertices). An empty Path stands for "no plan".
    std::vector<planning::Path> plans;
    std::vector<core::Pose2> trajectory_poses;   ///< the chosen local trajectories, flat
    std::vector<planning::MovingZone> zone_log;  ///< the predicted zones, flat
    double goal_tolerance = 0.2;                 ///< [m] the scenario's goal tolerance
    /// [s] the local planner's horizon (the navigator's DwaParams::sim_time): zone_log's zones are predicted
    /// over [0, local_horizon_s].
    double local_horizon_s = 0.0;
};

/// `path` without the poses that lie on the straight segment from the last pose kept to the next pose
/// (within 1e-6 m) and share the last kept pose's heading (within 1e-6 rad), as the planner's resampling
/// of a straight segment places them: the same polyline, from the same first to the same last pose, each
/// left-out pose's heading that of the pose kept before it. Empty stays empty.
planning::Path plan_vertices(const planning::Path& path);

/// Runs scenarios. Not thread-safe; one Runner per thread.
class Runner {
public:
    /// Throws emonav::Error on invalid params (and when the detector's model cannot be loaded).
    explicit Runner(const RunnerParams& params = {});
    /// With PeopleSource::detector and this forest (params.leg_model is then not read).
    Runner(const RunnerParams& params, perception::RandomForest forest);
    ~Runner();
    Runner(Runner&&) noexcept;
    Runner& operator=(Runner&&) noexcept;

    /// Runs one episode until the goal is reached or the scenario's duration has elapsed. `progress`
    /// (optional) is called with the fraction of the duration done, at most every 1 % of it. The scenario's
    /// overrides are applied on a copy of the params. Throws emonav::Error on invalid scenarios/overrides.
    RunResult run(const Scenario& scenario, const std::function<void(double)>& progress = {});

    const RunnerParams& params() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace emonav::sim
