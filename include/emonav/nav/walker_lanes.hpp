#pragma once
/// \file
/// Walkers in the global plan: each walker's predicted lane, projected from space-time into the plan's grid
/// with the robot's earliest arrival time, plus the keep-side bias for oncoming walkers. See
/// docs/navigation.md ("Walkers in the global plan").

#include <cstdint>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/nav/navigator_params.hpp"

namespace emonav::nav {

/// What a walker's lane needs besides the parameters.
struct WalkerLane {
    core::Vec2 position = core::Vec2::Zero();  ///< [m] the walker now (map frame)
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s] predicted constant velocity
    double radius = 1.0;                       ///< [m] the zone kept around them (> 0)
};

/// The cost the lanes write: passable but dear (navfn's cost of a cell is 50 + 0.8 v: 252 costs 5x a free
/// cell), so that the plan goes around a lane where it can and crosses it where it must (the local planner
/// then waits for the walker, checking them in time).
constexpr std::uint8_t kLaneCost = 252;

/// Writes `walker`'s lane into `map` (max combination, NO_INFORMATION cells untouched). A cell c is in the
/// lane when the walker, at any speed within speed_error of theirs, comes within radius + growth * t_r of it
/// at some time t in [max(0, t_r - arrival_slack), plan_horizon], where t_r = |c - robot| / robot_speed is the robot's
/// earliest arrival at c: cells the walker has left before the robot can reach them stay free (the robot
/// may pass behind), cells the walker is yet to cross are dear (it should not pass in front). With
/// manners.keep_side != none and a walker whose heading differs from `travel` (the robot's direction of
/// travel) by more than oncoming_angle_deg and who is ahead of the robot, cells on the wrong side of the
/// lane (within radius + side_width of its spine) get manners.side_cost. Standing walkers (speed 0) give
/// their zone disc. Does nothing when robot_speed <= 0. No allocation.
void draw_walker_lane(costmap::Costmap2D& map, const WalkerLane& walker, const core::Vec2& robot,
                      const core::Vec2& travel, double robot_speed, const PredictionParams& prediction,
                      const MannersParams& manners);

/// Whether `cell_centre` is in `walker`'s lane by the rule of draw_walker_lane (without the side band).
bool in_walker_lane(const core::Vec2& cell_centre, const WalkerLane& walker, const core::Vec2& robot,
                    double robot_speed, const PredictionParams& prediction);

}  // namespace emonav::nav

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/walker_lanes.hpp"
#endif
