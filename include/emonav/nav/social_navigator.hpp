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
#include "emonav/nav/navigator_types.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/planning/dwa_types.hpp"
#include "emonav/planning/moving_zone.hpp"
#include "emonav/planning/path.hpp"
#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::nav {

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

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/social_navigator.hpp"
#endif
