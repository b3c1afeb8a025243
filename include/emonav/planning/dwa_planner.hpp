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
        DwaCriticScores scores;      // end-point critics, total = partial
        float partial = 0.0f;        // partial score, for the heap
        double partial_total = 0.0;  // the same in double precision
        bool scored = false;         // the end-point critics found it reachable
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
        bool inside = false;         // the robot starts inside it
        std::size_t rejections = 0;  // samples it rejected this cycle
    };
    /// What the path walk found (see seed_path_field).
    struct PathWalk {
        bool have_local_goal = false;
        core::Vec2 local_goal = core::Vec2::Zero();
        bool blocked_exit = false;  // the path left the window inside a blocked stretch
        bool have_beyond = false;   // ... and `beyond` is its first free point after it
        core::Vec2 beyond = core::Vec2::Zero();
    };

    // The stages of compute(), in order (impl/dwa_planner.hpp, impl/dwa_sampling.hpp, impl/dwa_fields.hpp).
    /// Throws on invalid input (see compute()); reads only its arguments.
    void validate_inputs(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                         const std::vector<MovingZone>& zones) const;
    /// Clears `out` for this cycle (local goal and carrot at the robot).
    static void begin_result(const DwaState& state, DwaResult& out);
    /// Reserves the grids when the map's resolution or size changed, and writes inscribed_d2_ and
    /// circumscribed_d2_ in squared cells of `local`.
    void prepare_grids(const costmap::Costmap2D& local);
    /// True while goal mode holds (ROS latch_xy_goal_tolerance); reads and writes xy_latched_, latched_goal_.
    bool latch_goal(const core::Vec2& robot, const core::Pose2& goal);
    /// Goal mode: the clearance around the robot, then an in-place turn to the goal heading (or a brake
    /// when the turn would collide) into `out`.
    bool goal_mode(const DwaState& state, const core::Pose2& goal, const costmap::Cell& robot_cell,
                   const costmap::Costmap2D& local, DwaResult& out);
    /// The dynamic window's samples into samples_ (through vx_values_, vy_values_, wz_values_) and
    /// out.samples; returns the fastest planar speed sampled.
    double sample_window(const DwaState& state, double goal_dist, DwaResult& out);
    /// Clearance, escape mode and the path, goal, front (and escape) fields; writes the window, the closest
    /// path index, the carrot and the local goal of `out`. False when no free path cell is in the window.
    bool prepare_fields(const DwaState& state, const costmap::Cell& robot_cell, double fastest, const Path& global_path,
                        const costmap::Costmap2D& local, DwaResult& out);
    /// The zones that can come within reach this cycle, into zones_.
    void select_zones(const DwaState& state, const std::vector<MovingZone>& zones, double fastest);
    /// The end-point critics and partial score of every sample (reads the fields and lock_); counts the
    /// unreachable ends in out.rejected.
    void score_end_points(const DwaState& state, double goal_dist, const costmap::Costmap2D& local, DwaResult& out);
    /// select_by_rollout, and again with walkers' zones soft (soft_walkers_) when a walker rejected every
    /// sample; returns the chosen sample's index, or -1.
    std::int64_t choose_sample(const DwaState& state, const costmap::Costmap2D& local, DwaResult& out);
    /// Writes the chosen sample, the command, the status and the trajectory into `out`; updates the
    /// oscillation locks.
    void finish(const DwaState& state, std::size_t best, double best_total, DwaResult& out);

    // Helpers of the stages.
    /// Forward simulation of the samples in order of partial score (heap_), until none can beat the best
    /// total; writes the counts and best_rejected of `out` and the winner's scores. The index, or -1.
    std::int64_t select_by_rollout(const DwaState& state, const costmap::Costmap2D& local, DwaResult& out);
    /// heap_ from the scored samples (resetting their totals to the partial score).
    void fill_heap();
    /// The index of the path pose nearest `robot` (the first of equals).
    std::size_t closest_path_index(const Path& global_path, const core::Vec2& robot) const;
    /// Seeds path_field_ with the free path cells inside `window` from `closest` on; the local goal and
    /// what lies beyond a blocked exit (see the definition).
    PathWalk seed_path_field(const Path& global_path, std::size_t closest, const costmap::Cell& robot_cell,
                             int field_half, const costmap::CellWindow& window, const costmap::Costmap2D& local);
    /// The point `distance` along the path from pose `closest` (its last pose when the path is shorter).
    static core::Vec2 carrot_point(const Path& global_path, std::size_t closest, double distance);
    /// Sizes the sample, heap and trajectory buffers and steps_, dt_ for params_.
    void prepare_buffers();
    /// Reserves the fields and the clearance grid for the largest windows on maps like `local`.
    void reserve_for(const costmap::Costmap2D& local);
    /// Writes into `out` the braking command within the acceleration limits, with `status`.
    void brake(const DwaState& state, DwaStatus status, DwaResult& out) const;
    /// Updates last_sign_, lock_ and lock_pose_ after command `cmd` at `pose` (oscillation suppression).
    void update_oscillation(const core::Pose2& pose, const core::Twist2& cmd);
    // One sample's forward simulation and checks (impl/dwa_rollout.hpp).
    /// The sample's poses into traj_x_, traj_y_, traj_yaw_, then the grid and people checks.
    Rollout rollout(const core::Pose2& start, const core::Twist2& twist, const costmap::Costmap2D& local);
    /// Admissibility and highest cost of the trajectory, checked from its end.
    void check_grid(const costmap::Costmap2D& local, Rollout& r) const;
    /// Escape mode: the trajectory must leave the high-cost zone and stay out; writes the escape time.
    void check_grid_escaping(const costmap::Costmap2D& local, Rollout& r) const;
    /// The trajectory against zones_ in time: rejection, people cost and intrusion.
    void check_people(Rollout& r) const;
    /// The cell, cost, clearance and collision of one pose (reads clearance_).
    PoseCheck check_pose(const costmap::Costmap2D& local, double x, double y, double yaw) const;
    /// One pose through the map's world_to_map: writes the flags, its clearance and centre cost; true when
    /// off the map, colliding or inscribed.
    bool pose_bad(const costmap::Costmap2D& local, const core::Pose2& pose, bool& off_map, bool& collision,
                  float& clearance_d2, std::uint8_t& centre_cost) const;
    /// True when the footprint at `pose` covers an obstacle cell (`d2`: the clearance there, squared cells).
    bool footprint_collides(const costmap::Costmap2D& local, const core::Pose2& pose, float d2) const;
    /// The chosen twist's poses over the horizon into `out`.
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

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/planning/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/planning/impl/dwa_fields.hpp"
#include "emonav/planning/impl/dwa_planner.hpp"
#include "emonav/planning/impl/dwa_rollout.hpp"
#include "emonav/planning/impl/dwa_sampling.hpp"
#endif
