#pragma once
/// \file
/// emonav::planning::DwaPlanner: a holonomic (vx, vy, wz) Dynamic Window Approach local planner after
/// ROS dwa_local_planner / base_local_planner, scoring trajectories on a local costmap that carries the
/// social layer. See docs/dwa.md.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/planning/detail/dwa_grids.hpp"
#include "emonav/planning/dwa_params.hpp"
#include "emonav/planning/dwa_types.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/planning/path.hpp"

namespace emonav::planning {

/// Writes the velocity samples of [lo, hi] into `out` (capacity >= n + 1) and returns how many: one
/// sample when lo == hi, otherwise max(2, n) evenly spaced values from lo to hi, with 0 inserted in order
/// when the range strictly crosses it (base_local_planner's VelocityIterator). Requires lo <= hi.
std::size_t dwa_velocity_samples(double lo, double hi, int n, double* out);

/// The holonomic DWA local planner. One object per robot; compute() once per control period.
///
/// Per cycle: the dynamic window is the current velocity +- acc_lim * control_period, clipped to the
/// velocity limits; it is sampled vx_samples x vy_samples x vth_samples (0 inserted where a range
/// crosses it), samples faster than max_vel_trans in hypot(vx, vy) or slower than both minimum speeds are
/// dropped. Each sample is held for sim_time and integrated with core::integrate every sim_granularity.
/// Critics (DwaCriticWeights) score the end and forward points first; only samples whose partial score
/// can still win are forward-simulated, in order of partial score, and rejected on the first pose whose
/// centre cell costs >= 253 or whose footprint touches an obstacle cell. When the robot starts in such a
/// cell (a walker came close), trajectories that leave it and stay out are admissible, scored by how
/// quickly they leave. Near the goal the speed is capped so the robot can stop on it; within the xy
/// tolerance it brakes and turns to the goal heading, then reports goal_reached.
///
/// People given as MovingZones are checked in time: a trajectory is inadmissible when one of its poses
/// at time t enters a zone at t (zone_tolerance slack); for a zone the robot starts inside, only poses
/// closer than its contact_radius are, and the time integral of the depth inside is scored instead
/// (people_intrusion). The people critic scores the closeness to the zones the robot starts outside of.
/// When no sample is admissible because of a walker's zone (one comes towards the robot faster than it can
/// step aside), the samples are scored again with the walkers' zones soft as above, and the least intrusive
/// is chosen with status yielding: the robot gets out of the way as well as it can instead of freezing in
/// it. DwaState::speed_limit caps the planar speed of the samples.
///
/// Thread-safety: not thread-safe (one caller at a time). Memory: scratch buffers grow on the first
/// cycles (and when the costmap's resolution or the parameters change) and are then reused: steady-state
/// cycles do not allocate.
class DwaPlanner {
public:
    /// A planner with DwaParams{} (Pepper's limits).
    DwaPlanner();
    /// Throws emonav::Error (from DwaParams::validate) when `params` is invalid.
    explicit DwaPlanner(const DwaParams& params);

    /// The parameters in use.
    const DwaParams& params() const { return params_; }
    /// Replaces the parameters (validated first; on error nothing changes) and resets the planner state.
    void set_params(const DwaParams& params);

    /// Forgets the oscillation locks and the latched goal (call when a new goal is given).
    void reset();

    /// One control cycle. `state.pose` is in the frame of `local` (and of `global_path`). The result is
    /// written into `out`, whose buffers are reused. Throws emonav::Error when the pose, velocity or a path
    /// pose is not finite, or `local` is empty (0 cells); then `out` and the planner state are unchanged.
    void compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local, DwaResult& out);

    /// As above, with people checked in time (`zones`, in the frame of `local`; see the class comment).
    /// Also throws emonav::Error (MovingZone::validate) on an invalid zone or a speed_limit that is not > 0,
    /// before changing anything.
    void compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                 const std::vector<MovingZone>& zones, DwaResult& out);

    /// As compute(state, global_path, local, out), into a result owned by the planner; the reference stays
    /// valid until the next call.
    const DwaResult& compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local);

private:
    struct Sample {
        core::Twist2 twist;
        DwaCriticScores scores;  // end-point critics, total = partial
        float partial = 0.0f;    // partial score, for the heap
        double partial_total = 0.0;  // the same in double precision
        bool scored = false;     // the end-point critics found it reachable
    };
    struct Rollout {
        DwaRejection rejection = DwaRejection::none;
        double max_cost = 0.0;
        double escape_time = 0.0;
        double people = 0.0;
        double people_intrusion = 0.0;
        std::size_t zone = 0;  // index into zones_ of the zone that rejected it (rejection == person)
    };
    struct PoseCheck {
        bool off_map = false;
        bool collision = false;
        std::uint8_t cost = 0;
        float d2 = 0.0f;
        int mx = 0, my = 0;
    };
    struct HeapEntry {
        float partial;
        std::uint32_t index;
    };
    /// A zone that can matter this cycle.
    struct ActiveZone {
        const MovingZone* zone = nullptr;
        bool inside = false;          // the robot starts inside it
        std::size_t rejections = 0;   // samples it rejected this cycle
    };
    /// What the path walk found (see seed_path_field).
    struct PathWalk {
        bool have_local_goal = false;
        core::Vec2 local_goal = core::Vec2::Zero();
        bool blocked_exit = false;    // the path left the window inside a blocked stretch
        bool have_beyond = false;     // ... and `beyond` is its first free point after it
        core::Vec2 beyond = core::Vec2::Zero();
    };

    // The stages of compute(), in order.
    void validate_inputs(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                         const std::vector<MovingZone>& zones) const;
    static void begin_result(const DwaState& state, DwaResult& out);
    bool latch_goal(const core::Vec2& robot, const core::Pose2& goal);
    double sample_window(const DwaState& state, double goal_dist, DwaResult& out);
    bool prepare_fields(const DwaState& state, const costmap::Cell& robot_cell, double fastest,
                        const Path& global_path, const costmap::Costmap2D& local, DwaResult& out);
    void select_zones(const DwaState& state, const std::vector<MovingZone>& zones, double fastest);
    void score_end_points(const DwaState& state, double goal_dist, const costmap::Costmap2D& local, DwaResult& out);
    std::int64_t select_by_rollout(const DwaState& state, const costmap::Costmap2D& local, DwaResult& out);
    void fill_heap();
    void finish(const DwaState& state, std::size_t best, double best_total, DwaResult& out);

    // Helpers of the stages.
    std::size_t closest_path_index(const Path& global_path, const core::Vec2& robot) const;
    PathWalk seed_path_field(const Path& global_path, std::size_t closest, const costmap::Cell& robot_cell,
                             int field_half, const costmap::CellWindow& window, const costmap::Costmap2D& local);
    static core::Vec2 carrot_point(const Path& global_path, std::size_t closest, double distance);
    void prepare_buffers();
    void reserve_for(const costmap::Costmap2D& local);
    void brake(const DwaState& state, DwaStatus status, DwaResult& out) const;
    bool goal_mode(const DwaState& state, const core::Pose2& goal, const costmap::Costmap2D& local, DwaResult& out);
    Rollout rollout(const core::Pose2& start, const core::Twist2& twist, const costmap::Costmap2D& local);
    void check_grid(const costmap::Costmap2D& local, Rollout& r) const;
    void check_grid_escaping(const costmap::Costmap2D& local, Rollout& r) const;
    void check_people(Rollout& r) const;
    PoseCheck check_pose(const costmap::Costmap2D& local, double x, double y, double yaw) const;
    bool pose_bad(const costmap::Costmap2D& local, const core::Pose2& pose, bool& off_map, bool& collision,
                  float& clearance_d2, std::uint8_t& centre_cost) const;
    bool footprint_collides(const costmap::Costmap2D& local, const core::Pose2& pose, float d2) const;
    void update_oscillation(const core::Pose2& pose, const core::Twist2& cmd);
    void fill_trajectory(const core::Pose2& start, const core::Twist2& twist, DwaTrajectory& out) const;

    DwaParams params_;
    // Footprint thresholds in squared cells, refreshed per cycle for the map's resolution.
    float inscribed_d2_ = 0.0f;
    float circumscribed_d2_ = 0.0f;
    int steps_ = 1;
    double dt_ = 0.0;
    bool escape_mode_ = false;
    bool soft_walkers_ = false;  // second pass: walkers' zones are soft (status yielding)

    // Scratch, reused across cycles.
    std::vector<double> vx_values_, vy_values_, wz_values_;
    std::vector<Sample> samples_;
    std::vector<HeapEntry> heap_;
    std::vector<double> traj_x_, traj_y_, traj_yaw_;
    std::vector<ActiveZone> zones_;
    std::vector<MovingZone> no_zones_;  // stays empty: the zones of compute() without people
    detail::ChamferField path_field_;
    detail::ChamferField goal_field_;
    detail::ChamferField front_field_;
    detail::ChamferField escape_field_;
    detail::ClearanceField clearance_;
    DwaResult own_result_;
    double reserved_resolution_ = 0.0;
    std::size_t reserved_cells_ = 0;

    // Oscillation suppression: per axis (vx, vy, wz) the last non-zero sign and the sign lock.
    int last_sign_[3] = {0, 0, 0};
    int lock_[3] = {0, 0, 0};
    core::Pose2 lock_pose_;
    // Goal latch (ROS latch_xy_goal_tolerance): once inside the xy tolerance, stay in goal mode.
    bool xy_latched_ = false;
    core::Vec2 latched_goal_ = core::Vec2::Zero();
};

}  // namespace emonav::planning
