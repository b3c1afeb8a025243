#pragma once
/// \file
/// Social manners that are not a cost: the speed cap near people ("a close pass is a slow pass"). Passing
/// behind crossing walkers comes from the predicted zones' front stretch (PredictionParams::front_time) and
/// keeping to one side from the walkers' lanes in the global plan (walker_lanes.hpp).

#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/planning/moving_zone.hpp"

namespace emonav::nav {

/// The smallest clearance [m] from `robot` to any of `zones` (MovingZone::gap, < 0 inside) at the
/// prediction times 0, 0.25 s, ... up to `horizon` [s] (so that a walker coming closer counts at their
/// closest); +infinity without zones. With a `heading` (the robot's direction of travel, any length; zero:
/// none), a zone whose predicted centre lies behind the robot (a negative component along `heading`) does
/// not count at that time unless the robot is inside it: a person already passed is being left, not
/// approached, but a pass inside someone's zone stays a slow pass.
double least_zone_gap(const core::Vec2& robot, const std::vector<planning::MovingZone>& zones, double horizon,
                      const core::Vec2& heading = core::Vec2::Zero());

/// The planar speed cap of "slow down near people" [m/s]:
///   near_speed + (max_speed - near_speed) * clamp(gap / slow_distance, 0, 1)
/// with gap = least_zone_gap(robot, zones, horizon, heading); +infinity when manners.slow_down is off or there
/// are no zones. At most max(max_speed, near_speed).
double speed_limit_near_people(const core::Vec2& robot, const std::vector<planning::MovingZone>& zones, double horizon,
                               double max_speed, const MannersParams& manners,
                               const core::Vec2& heading = core::Vec2::Zero());

}  // namespace emonav::nav

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/manners.hpp"
#endif
