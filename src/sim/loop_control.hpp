#pragma once
// The loop's local control (internal to emonav::sim): follows the current global path with the DWA on the
// local costmap, or with a holonomic carrot follower.

#include <functional>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/planning/dwa_planner.hpp"
#include "emonav/planning/path.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim::detail {

/// Path tracking for one episode. Buffers are reserved once. One thread per instance.
class Controller {
public:
    /// Throws emonav::Error on invalid DWA parameters.
    Controller(const RunnerParams& params, const Scenario& scenario);

    /// Takes a new global path (map frame); the tracked index restarts at its beginning.
    void set_path(const planning::Path& path);
    /// Drops the path (the robot then stops).
    void clear_path();
    bool has_path() const { return !path_.poses.empty(); }

    /// Whether a pose of the path within block_check_distance ahead of the robot (beyond 0.4 m of it) is
    /// blocked according to `blocked`.
    bool path_ahead_blocked(const core::Pose2& robot, const std::function<bool(const core::Vec2&)>& blocked) const;

    /// This tick's command for the robot at `robot` moving at `velocity` (body frame). `replan` is set when
    /// the DWA found no admissible trajectory or no free path cell to steer to.
    core::Twist2 command(const core::Pose2& robot, const core::Twist2& velocity, const costmap::Costmap2D& local,
                         bool& replan);

    /// Control ticks on which the DWA found no admissible trajectory.
    int dwa_no_trajectory() const { return dwa_no_trajectory_; }

private:
    void advance_index(const core::Pose2& robot);
    core::Twist2 follow_carrot(const core::Pose2& robot) const;

    const RunnerParams& params_;
    const Scenario& scenario_;
    bool use_dwa_;
    planning::DwaPlanner dwa_;
    planning::DwaResult dwa_result_;
    planning::Path path_;       // the global path
    planning::Path remaining_;  // its part from the tracked index on, given to the DWA
    std::size_t index_ = 0;     // path pose nearest the robot
    int dwa_no_trajectory_ = 0;
};

}  // namespace emonav::sim::detail
