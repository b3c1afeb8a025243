#pragma once
/// \file
/// Bodies that overlap at t = 0. Box2D resolves an overlap by pushing the bodies apart in the first step
/// (a robot placed inside a wall or under a person is thrown out at metres per second and a collision is
/// counted), so a scenario whose solids overlap at their start poses is refused before it runs.
///
/// The bodies are the robot (a circle of robot.radius at robot.start) and every person (a circle of their
/// body radius at their start); each is checked against the others, the walls around world.bounds (when
/// world.walls), the obstacles, the furniture footprints and the occupied cells of world.map.

#include <string>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/sim/scenario.hpp"

namespace emonav::sim {

/// Two bodies that overlap at t = 0.
struct BodyOverlap {
    std::string first;     ///< e.g. "robot", "people[0] (id 1)"
    std::string second;    ///< e.g. "people[2] (id 3)", "world.obstacles[0]", "the wall along world.bounds"
    double depth_m = 0.0;  ///< how far the first body reaches into the second [m], > 0
};

/// Overlaps deeper than this are refused [m]; shallower contacts (e.g. a person placed exactly against a
/// wall) are within Box2D's own contact slop (linearSlop 5 mm) and do not push anything.
inline constexpr double kInitialOverlapTolerance = 0.001;

/// Every pair of bodies of `scenario` that overlaps by more than kInitialOverlapTolerance at t = 0.
/// `map` is the scenario's map (world.map) when it has one, or nullptr (then the map is not checked).
std::vector<BodyOverlap> initial_overlaps(const Scenario& scenario, const costmap::Costmap2D* map);

/// Throws emonav::Error naming the scenario's file, both bodies and the overlap depth when
/// initial_overlaps() finds any; loads world.map itself when the scenario has one.
void require_no_initial_overlap(const Scenario& scenario);

}  // namespace emonav::sim
