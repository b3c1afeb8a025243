#pragma once
// The navigator's hold on the global path (internal): the tracked index, the part still ahead (what the
// local planner follows), whether something blocks it, how much of it is left, and the carrot follower.

#include <functional>

#include "emonav/core/geometry.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/planning/path.hpp"

namespace emonav::nav::detail {

/// Buffers reserved once (a path of kPathReserve poses; longer ones grow them once). One thread.
class PathTracker {
public:
    PathTracker();

    /// Takes a new path (map frame); the tracked index restarts at its beginning.
    void set_path(const planning::Path& path, const core::Pose2& goal);
    void clear();
    bool has_path() const { return !path_.poses.empty(); }
    const planning::Path& path() const { return path_; }

    /// Moves the tracked index to the path pose nearest the robot (searching a bounded stretch ahead) and
    /// rebuilds remaining() from it, its last pose carrying the goal's yaw.
    void advance(const core::Pose2& robot);
    /// The path from the tracked index on.
    const planning::Path& remaining() const { return remaining_; }
    /// [m] length of remaining() plus the robot's distance to its first pose.
    double remaining_length(const core::Vec2& robot) const;

    /// Whether a pose of the path within `distance` ahead of the tracked index (beyond 0.4 m of the robot) is
    /// blocked according to `blocked`.
    bool ahead_blocked(const core::Pose2& robot, double distance,
                       const std::function<bool(const core::Vec2&)>& blocked) const;
    /// Unit vector from `robot` to the path point `distance` [m] of arc length ahead of the tracked index
    /// (zero without a path, or when that point is the robot's position).
    core::Vec2 direction_ahead(const core::Vec2& robot, double distance) const;
    /// Whether any pose of the path from the tracked index on lies within `radius` of `centre`.
    bool passes_within(const core::Vec2& centre, double radius) const;

    /// The carrot follower's command towards the point `follower.lookahead` ahead along the path, slowing
    /// within slow_radius of `goal`.
    core::Twist2 follow(const core::Pose2& robot, const core::Vec2& goal, const FollowerParams& follower) const;

private:
    planning::Path path_;       // the global path
    planning::Path remaining_;  // its part from the tracked index on
    std::size_t index_ = 0;     // path pose nearest the robot
    double goal_yaw_ = 0.0;
};

}  // namespace emonav::nav::detail

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/path_tracker.hpp"
#endif
