#pragma once
/// \file
/// The closed loop: world -> laser -> people (leg detector + tracker, or noisy ground truth) -> emotion
/// source (known, unknown or a noisy recogniser per person, from the scenario and emotion_accuracy) ->
/// local costmap (static + obstacle + inflation + social) and global costmap (static + obstacle +
/// inflation) -> Dijkstra (replanned on a period or when blocked) -> DWA or follower -> Pepper. Metrics
/// are taken on ground truth, judging each person against their TRUE zone.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "emonav/costmap/social_layer.hpp"
#include "emonav/metrics/episode.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/planning/dijkstra_planner.hpp"
#include "emonav/planning/dwa_params.hpp"
#include "emonav/proxemics/policy.hpp"
#include "emonav/sim/scenario.hpp"

namespace emonav::sim {

/// Where the loop's people come from.
enum class PeopleSource : std::uint8_t {
    ground_truth,  ///< the world's people within the laser's range and field of view, with Gaussian noise
    detector,      ///< LegDetector (a trained forest file) + PeopleTracker on the simulated scan
};
/// "ground_truth" | "detector".
std::string_view to_string(PeopleSource s);
/// Parses "ground_truth" | "detector"; throws emonav::Error naming `where` otherwise.
PeopleSource parse_people_source(std::string_view text, std::string_view where = "people_source");

/// The local controller.
enum class LocalPlanner : std::uint8_t {
    follower,  ///< holonomic carrot follower on the global path (the social detour comes from the plan)
    dwa,       ///< planning::DwaPlanner on the 4-layer costmap, following the global path
};
/// "follower" | "dwa".
std::string_view to_string(LocalPlanner p);
/// Parses "follower" | "dwa"; throws emonav::Error naming `where` otherwise.
LocalPlanner parse_local_planner(std::string_view text, std::string_view where = "local_planner");

/// Everything the loop needs besides the scenario. Scenario `overrides` (e.g. "runner.max_speed",
/// "proxemics.angry_radius", "dijkstra.neutral_cost") are applied on top by apply_overrides(). The defaults
/// run the paper's whole pipeline: leg detector + tracker on the simulated scan, the emotion source, the
/// 3-layer global and 4-layer local costmaps, Dijkstra and DWA.
struct RunnerParams {
    PeopleSource people_source = PeopleSource::detector;  ///< see PeopleSource
    /// Forest file for PeopleSource::detector; empty = the shipped model, found by
    /// perception::default_leg_model_path() (EMONAV_LEG_MODEL, then the installed and source copies).
    std::string leg_model;
    LocalPlanner local_planner = LocalPlanner::dwa;  ///< see LocalPlanner
    planning::DwaParams dwa = default_dwa();  ///< for LocalPlanner::dwa
    /// DwaParams defaults with 8 x 5 x 8 velocity samples (the ROS 20 x 10 x 20 costs 10x more per tick).
    /// field_radius 1.0 m: the critics' fields then cover only what the horizon can reach (the planner
    /// enlarges the window to reach + forward point + 2 cells: 0.55 m/s x 1.7 s + 0.325 m + 0.1 m = 1.36 m),
    /// about half the cells of the 2 m default.
    static planning::DwaParams default_dwa() {
        planning::DwaParams p;
        p.field_radius = 1.0;
        p.vx_samples = 8;
        p.vy_samples = 5;
        p.vth_samples = 8;
        return p;
    }
    /// Probability in [0, 1] that the emotion the robot recognises for a person it "knows" (emotion_known)
    /// is the true one; otherwise one of the other two emotions, uniformly. 1 = the true emotion (the
    /// paper's known case). Below 1 a proxemics::NoisyEmotionSource draws per track (sticky: redrawn when
    /// a track is new or was missing the tick before), seeded from the scenario seed, and reports the
    /// recogniser's confidence, which for this matrix equals the accuracy: below the policy's
    /// confidence_threshold (0.5) the planned zone is blended towards the neutral one, so at accuracy 0 it
    /// is always neutral. People the robot does not know are always `unknown` (neutral zone).
    double emotion_accuracy = 1.0;
    double truth_position_std = 0.03;      ///< [m] noise of ground-truth people positions (per axis, per tick)
    double replan_period = 0.5;            ///< [s] global replanning period (also replans when the path is blocked); 2 Hz, twice nav2 planner_server's 1 Hz, for the walkers
    double local_update_period = 0.2;      ///< [s] local costmap update period: costmap_2d's local update_frequency 5 Hz; the controller runs every tick on the latest map
    double lookahead = 0.6;                ///< [m] carrot distance of the path follower
    double max_speed = 0.5;                ///< [m/s] follower cruise speed (Pepper's limit is 0.55)
    double max_yaw_rate = 1.0;             ///< [rad/s] follower yaw-rate limit
    double slow_radius = 0.8;              ///< [m] linear slow-down towards the goal within this distance
    double block_check_distance = 2.0;     ///< [m] path length ahead checked for new obstacles every tick
    double inflation_radius = 0.55;        ///< [m] costmap_2d InflationLayer default
    double cost_scaling_factor = 10.0;     ///< [1/m] costmap_2d InflationLayer default
    double obstacle_range = 2.5;           ///< [m] scan hits farther away are not marked (costmap_2d obstacle_range 2.5); free space is ray-traced 0.5 m farther (raytrace_range 3.0)
    double local_size = 6.0;               ///< [m] side of the rolling local costmap (make_local_costmap default; covers the DWA's 1.36 m field window)
    /// The global planner also sees the social layer (plans on global + social). The paper's global
    /// costmap has 3 layers and leaves people to the local planner; with false the global path runs
    /// through a zone and only the DWA's local costmap keeps the robot out of it (the follower then
    /// ignores zones). Default true: see docs/simulation.md ("Global plan and the social layer").
    bool social_in_global_plan = true;
    double zone_margin = 0.0;              ///< [m] added to every planned zone radius (e.g. for tracking error); the Gaussian tail already keeps the robot beyond the zone
    proxemics::ProxemicsParams proxemics;  ///< the robot's policy (paper radii 0.5 / 1.0 / 1.5 m)
    /// Social layer. Runner default: covariance 0.05 m^2 instead of the ROS 0.25, so that the Gaussian
    /// tail beyond the zone reaches 0.45 m (not 1.01 m) and the clearance the robot keeps follows the zone
    /// radius, as in the paper (planned zone = the distance kept).
    costmap::SocialLayerParams social = default_social();
    static costmap::SocialLayerParams default_social() {
        costmap::SocialLayerParams p;
        p.covariance = 0.05;
        return p;
    }
    planning::DijkstraParams dijkstra;     ///< global planner

    /// Throws emonav::Error naming RunnerParams and the field.
    void validate() const;
    /// Applies "section.field" -> value overrides (sections runner, proxemics, social, dijkstra, dwa).
    /// Throws emonav::Error naming `source` and the key for an unknown key or a bad value; nothing is
    /// changed then.
    void apply_overrides(const std::map<std::string, std::string>& overrides, const std::string& source);
};

/// One control tick of the episode (ground truth). The people of the tick are in RunResult's flat logs.
struct TickSample {
    double t = 0.0;                   ///< [s]
    core::Pose2 robot;                ///< [m, rad]
    int collisions = 0;               ///< contact onsets of the robot with anything so far (Box2D)
};

/// The outcome of one episode.
struct RunResult {
    std::string name;
    metrics::EpisodeMetrics metrics;         ///< ground-truth metrics (true zones)
    std::vector<metrics::SiiSample> sii;     ///< SII over time
    std::vector<TickSample> ticks;           ///< the trajectory
    std::size_t people_count = 0;            ///< people per tick in the logs below (the scenario's people)
    /// Per tick, per person (scenario order): TRUE emotion, position, velocity; ticks.size() * people_count.
    std::vector<proxemics::Person> people_log;
    /// Per tick, per person: the zone radius the robot planned with [m], 0 = not seen that tick.
    std::vector<double> planned_radius_log;
    /// Person `i` (scenario order) at tick `k`; both must be in range.
    const proxemics::Person& person_at(std::size_t k, std::size_t i) const { return people_log[k * people_count + i]; }
    /// Planned zone radius [m] of person `i` at tick `k`; both must be in range.
    double planned_radius_at(std::size_t k, std::size_t i) const { return planned_radius_log[k * people_count + i]; }
    std::vector<double> true_radius;         ///< per person (scenario order): true zone radius [m]
    std::vector<double> body_radius;         ///< per person (scenario order): body circle radius [m]
    double robot_radius = 0.30;              ///< [m] the robot's collision circle (the scenario's PepperParams)
    int world_collisions = 0;                ///< contact onsets robot vs anything (Box2D)
    bool reached_goal = false;
    double sim_time_s = 0.0;                 ///< simulated time [s]
    double wall_time_s = 0.0;                ///< wall-clock time of the loop [s]
    double real_time_factor = 0.0;           ///< sim_time / wall_time
    int replans = 0;
    int plan_failures = 0;
    int dwa_no_trajectory = 0;               ///< control ticks on which the DWA found no valid trajectory
    std::uint64_t state_hash = 0;            ///< running hash of the world states and the perceived people's positions (determinism)
    /// The static map (walls, obstacles, furniture footprints) for figures.
    costmap::Costmap2D static_map;
    /// The static world for figures: outlines of walls/obstacles/furniture, bounds.
    std::vector<std::vector<core::Vec2>> outlines;
    core::Vec2 bounds_min = core::Vec2::Zero(), bounds_max = core::Vec2::Zero();
    core::Vec2 goal = core::Vec2::Zero();
    double goal_tolerance = 0.2;             ///< [m] the scenario's goal tolerance
};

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
