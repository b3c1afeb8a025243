#pragma once
/// \file
/// Episode metrics: an accumulator fed one step at a time with ground truth (time, robot pose, people with
/// their TRUE personal distance, body radius and velocity), and the summary it produces. Every metric is
/// defined with its formula and source in docs/metrics.md.
/// Compiled (it measures physical safety with FCL): link emonav::emonav.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/metrics/human_state.hpp"
#include "emonav/metrics/physical_safety.hpp"
#include "emonav/metrics/social_indices.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::metrics {

/// [m] The goal radius, the one home of this default: a scenario's robot.goal_tolerance, EpisodeParams and
/// `emonav metrics --goal-tolerance` all start from it, so that the same trajectory reaches or misses its
/// goal everywhere alike. nav2's goal checker xy_goal_tolerance 0.25 (Humble bringup nav2_params.yaml).
inline constexpr double kDefaultGoalTolerance = 0.25;

/// Parameters of an episode evaluation.
struct EpisodeParams {
    std::string name = "episode";          ///< label carried into the metrics (e.g. scenario and condition)
    bool has_goal = false;                 ///< whether `goal` is set; without a goal, goal metrics are NaN/false
    core::Vec2 goal = core::Vec2::Zero();  ///< [m] map frame
    double goal_tolerance = kDefaultGoalTolerance;  ///< [m] reached when |robot - goal| <= it
    SiiParams sii;                                  ///< thresholds 0.14 / 0.54 and the fixed d_c 1.2 m
    RmiParams rmi;                                  ///< distance floor of the RMI
    RobotBodyParams robot;  ///< robot base for surface distances (Pepper cylinder r 0.30 by default)
    ClearanceBackend clearance_backend = ClearanceBackend::fcl;  ///< FCL (reference) or exact closed forms
    PersonalDistanceTable personal_distances;  ///< true d_c by emotion/age for record(..., Person) and CSV logs
    BodyRadiusTable body_radii;       ///< [m] body radius by age for people given as proxemics::Person (CSV logs)
    double intimate_radius = 0.45;    ///< [m] Hall's intimate zone (centre distance), HuNav
    double personal_radius = 1.20;    ///< [m] Hall's personal zone, HuNav
    double social_radius = 3.60;      ///< [m] Hall's social zone, HuNav
    double collision_margin = 0.0;    ///< [m] collision when surface distance < margin (CrowdNav: < 0)
    double still_speed = 0.01;        ///< [m/s] "not moving" below this speed (HuNav time_not_moving) ...
    double still_yaw_rate = 0.02;     ///< [rad/s] ... and below this yaw rate (HuNav)
    std::size_t reserve_people = 32;  ///< distinct people reserved up front (more allocate once each)
    std::size_t reserve_steps = 0;    ///< SII series samples reserved up front (more grow the series)
    bool keep_sii_series = true;      ///< keep (t, SII) per step for the SII-over-time figure

    /// Throws emonav::Error naming "EpisodeParams" and the field: goal not finite, non-positive
    /// tolerance/radii, zones not nested (intimate < personal < social), negative still thresholds,
    /// non-finite margin, and the nested params' own checks.
    void validate() const;
};

/// Entries into a zone (outside -> inside transitions, the first step inside counts) and time inside [s].
struct ZoneStats {
    int entries = 0;
    double time_s = 0.0;
};

/// What record() returns for one step: the instantaneous values.
struct StepMetrics {
    double sii_true = 0.0;                                                  ///< SII with each person's true d_c
    double sii_fixed = 0.0;                                                 ///< SII with the fixed d_c
    double rmi = 0.0;                                                       ///< RMI (0 without people)
    double min_center_distance = std::numeric_limits<double>::infinity();   ///< [m]; inf without people
    double min_surface_distance = std::numeric_limits<double>::infinity();  ///< [m]; inf without people
    bool collision = false;  ///< some surface distance < collision_margin
};

/// One sample of the SII series.
struct SiiSample {
    double t = 0.0;          ///< [s]
    double sii_true = 0.0;   ///< SII with the true d_c
    double sii_fixed = 0.0;  ///< SII with the fixed d_c
};

/// Per-person results over an episode.
struct PersonMetrics {
    int id = -1;
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< last seen true emotion
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;
    double personal_distance = 0.0;                                         ///< last seen true d_c [m]
    double body_radius = 0.0;                                               ///< last seen body radius [m]
    double min_center_distance = std::numeric_limits<double>::infinity();   ///< [m]
    double min_surface_distance = std::numeric_limits<double>::infinity();  ///< [m], FCL
    double max_sii_true = 0.0;
    double max_sii_fixed = 0.0;
    int collisions = 0;   ///< rising edges of surface distance < collision_margin
    ZoneStats intimate;   ///< robot centre within intimate_radius of this person
    ZoneStats personal;   ///< within personal_radius (includes intimate)
    ZoneStats social;     ///< within social_radius (includes personal)
    ZoneStats true_zone;  ///< within this person's true d_c
};

/// The summary of an episode. Distances in m, times in s, angles in rad. NaN marks "not defined"
/// (e.g. time_to_goal_s when the goal was not reached), infinity "no people seen".
struct EpisodeMetrics {
    std::string name;
    std::size_t steps = 0;
    double duration_s = 0.0;  ///< t_last - t_first
    bool has_goal = false;
    bool reached_goal = false;
    double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();  ///< first t within tolerance - t_first
    double final_goal_distance_m = std::numeric_limits<double>::quiet_NaN();
    double path_length_m = 0.0;  ///< sum of |p_k - p_{k-1}|
    double min_center_distance_m = std::numeric_limits<double>::infinity();
    double min_surface_distance_m = std::numeric_limits<double>::infinity();
    int collisions = 0;  ///< sum over people of collision rising edges
    double time_in_collision_s = 0.0;
    double max_sii_true = 0.0;
    double max_sii_fixed = 0.0;
    double max_rmi = 0.0;
    double sii_comfort_threshold = 0.14;
    double sii_safety_threshold = 0.54;
    double fixed_personal_distance = 1.2;
    double time_above_comfort_true_s = 0.0;   ///< time with SII_true > comfort threshold
    double time_above_safety_true_s = 0.0;    ///< time with SII_true > safety threshold
    double time_above_comfort_fixed_s = 0.0;  ///< same with SII_fixed
    double time_above_safety_fixed_s = 0.0;
    ZoneStats intimate;  ///< entries summed over people; time with ANY person's zone entered
    ZoneStats personal;
    ZoneStats social;
    ZoneStats true_zone;
    double path_irregularity_rad = std::numeric_limits<double>::quiet_NaN();  ///< mean |heading - bearing to goal|
    double heading_change_rad = 0.0;                                          ///< sum |yaw_k - yaw_{k-1}| (wrapped)
    double mean_speed = 0.0, max_speed = 0.0;                                 ///< [m/s]
    double mean_acceleration = 0.0, max_acceleration = 0.0;                   ///< [m/s^2]
    double mean_jerk = 0.0, max_jerk = 0.0;                                   ///< [m/s^3]
    double time_not_moving_s = 0.0;
    bool psych_violation = false;       ///< SII_true exceeded the comfort threshold at some step
    bool phys_violation = false;        ///< SII_true exceeded the safety threshold, or a surface distance < 0
    std::vector<PersonMetrics> people;  ///< in order of first appearance
};

/// Accumulates EpisodeMetrics step by step. record() allocates nothing of its own once `reserve_people`
/// distinct people and `reserve_steps` SII samples are within the reserve; with the FCL backend, FCL's
/// narrowphase allocates a few small blocks per person and step internally (use the analytic backend for a
/// strictly allocation-free step). Steps must come with strictly increasing
/// t. Each interval [t_{k-1}, t_k] is credited to the state at its start (sample and hold), so time in a
/// zone is the sum of the intervals that start inside it. Not thread-safe.
class EpisodeRecorder {
public:
    /// Throws emonav::Error when `params` is invalid.
    explicit EpisodeRecorder(const EpisodeParams& params = {});

    /// Records one step: `t` [s], the robot's ground-truth pose (map frame), and the people present (ids
    /// unique within the step). Returns the instantaneous values. Throws emonav::Error, leaving the recorder
    /// unchanged, on non-finite input, t not above the previous step's, a duplicate id or an invalid
    /// HumanState.
    StepMetrics record(double t, const core::Pose2& robot, const HumanState* people, std::size_t count);
    /// \overload
    StepMetrics record(double t, const core::Pose2& robot, const std::vector<HumanState>& people) {
        return record(t, robot, people.data(), people.size());
    }
    /// \overload People as proxemics::Person whose `emotion` is their TRUE emotion: d_c from
    /// params.personal_distances, body radius params.body_radii by age.
    StepMetrics record(double t, const core::Pose2& robot, const std::vector<proxemics::Person>& people);

    /// The summary so far (a copy; allocates).
    EpisodeMetrics metrics() const;
    /// The SII series (empty unless keep_sii_series).
    const std::vector<SiiSample>& sii_series() const { return series_; }
    const EpisodeParams& params() const { return params_; }
    std::size_t steps() const { return steps_; }
    /// Forgets every step (keeps the reserved capacity).
    void reset();

private:
    struct PersonTrack {
        PersonMetrics metrics;
        std::size_t last_step = 0;  ///< index of the last step the person was seen at
        bool in_intimate = false, in_personal = false, in_social = false, in_true = false, colliding = false;
    };
    /// The track of person `id`, appended (unseen) when new; writes tracks_.
    PersonTrack* find_or_add(int id);

    // The stages of record(), in order; `k` is the index of the step being recorded (steps_). Inline:
    // defined and used in episode.cpp only, so that record() compiles as one function.
    /// Throws on invalid input (see record()); reads steps_ and t_hist_, changes nothing.
    inline void validate_step(double t, const core::Pose2& robot, const HumanState* people, std::size_t count) const;
    /// Credits the interval `dt` before step k > 0 to the previous step's state (prev_* and the tracks seen
    /// at k - 1): writes the time totals of m_ and of those tracks.
    inline void credit_interval(std::size_t k, double dt);
    /// Shifts t_hist_ in `t` and, for k > 0, adds path, speed, heading change, still time, acceleration and
    /// jerk to m_ and the sums; returns the robot velocity of this step (0 at k = 0).
    inline core::Vec2 record_motion(double t, const core::Pose2& robot, std::size_t k, double dt);
    /// Writes the goal distance, the goal reached, its time and the path irregularity sums (has_goal only).
    inline void record_goal(double t, const core::Pose2& robot);
    /// One person of the step: writes their track (zones, collision, extremes), the zone entries and
    /// collisions of m_, the step's extremes in `out`, and in `any` the zones someone is in.
    inline void record_person(const HumanState& h, const core::Pose2& robot, std::size_t k, StepMetrics& out,
                              bool (&any)[4]);
    /// Folds the step's values `out` into the episode's extremes and violation flags of m_.
    inline void fold_step(const StepMetrics& out);
    /// Writes prev_above_, prev_any_zone_ and prev_collision_, credited over the next interval.
    inline void remember_step(const StepMetrics& out, const bool (&any)[4]);

    EpisodeParams params_;
    ClearanceChecker clearance_;
    EpisodeMetrics m_;
    std::vector<PersonTrack> tracks_;
    std::vector<HumanState> scratch_;
    std::vector<SiiSample> series_;
    std::size_t steps_ = 0;
    double t_first_ = 0.0;
    double t_hist_[4] = {0, 0, 0, 0};  ///< t_k, t_{k-1}, t_{k-2}, t_{k-3}
    core::Pose2 last_pose_;
    core::Vec2 last_velocity_ = core::Vec2::Zero();
    core::Vec2 last_acceleration_ = core::Vec2::Zero();
    double accel_sum_ = 0.0, jerk_sum_ = 0.0;
    std::size_t accel_count_ = 0, jerk_count_ = 0;
    double irregularity_sum_ = 0.0;
    std::size_t irregularity_count_ = 0;
    // State at the previous step (credited over the next interval).
    bool prev_above_[4] = {false, false, false, false};     ///< comfort/safety x true/fixed
    bool prev_any_zone_[4] = {false, false, false, false};  ///< intimate, personal, social, true
    bool prev_collision_ = false;
};

}  // namespace emonav::metrics
