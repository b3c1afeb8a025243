// Downstream use of the header-only core alone: built with nothing but -I<prefix>/include and Eigen's
// include folder, no emonav library linked (and, through find_package, with emonav::core only).
// A 6 m x 3 m corridor with walls, an angry person standing in the middle: the layered costmap (static,
// inflation, social), then Dijkstra from one end to the other. The path must go around the person's 1.5 m
// zone, and a happy person's 0.5 m zone must let it pass closer.
#include <emonav/costmap/inflation_layer.hpp>
#include <emonav/costmap/layered_costmap.hpp>
#include <emonav/costmap/social_layer.hpp>
#include <emonav/costmap/static_layer.hpp>
#include <emonav/planning/dijkstra_planner.hpp>
#include <emonav/proxemics/policy.hpp>

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>

namespace {

namespace en = emonav;
using en::core::Vec2;

constexpr double kResolution = 0.05;  // [m/cell]
constexpr unsigned kCellsX = 120, kCellsY = 60;
const Vec2 kPerson(3.0, 0.9);  // below the corridor's centre line (y = 1.5)

/// The closest distance [m] of the planned path to the person, or -1 when no path was found.
double closest_pass(en::proxemics::Emotion emotion) {
    en::costmap::Costmap2D walls(kCellsX, kCellsY, kResolution, Vec2(0.0, 0.0), en::costmap::cost::free_space);
    walls.fill(walls.window_of(Vec2(0.0, 0.0), Vec2(6.0, 0.05)), en::costmap::cost::lethal);
    walls.fill(walls.window_of(Vec2(0.0, 2.95), Vec2(6.0, 3.0)), en::costmap::cost::lethal);

    en::costmap::LayeredCostmap layered(kCellsX, kCellsY, kResolution, Vec2(0.0, 0.0));
    layered.add_layer(std::make_shared<en::costmap::StaticLayer>(walls));
    layered.add_layer(std::make_shared<en::costmap::InflationLayer>());
    auto social = std::make_shared<en::costmap::SocialLayer>();
    layered.add_layer(social);

    en::proxemics::Person person;
    person.id = 1;
    person.position = kPerson;
    person.emotion = emotion;
    social->set_people({person}, en::proxemics::ProxemicsPolicy(), 0.0);
    const en::core::Pose2 start(Vec2(0.5, 1.5), 0.0), goal(Vec2(5.5, 1.5), 0.0);
    layered.update(start, 0.0);

    en::planning::DijkstraPlanner planner;
    const en::planning::PlanResult result = planner.plan(layered.costmap(), start, goal);
    if (result.status != en::planning::PlanStatus::ok) return -1.0;
    double closest = std::numeric_limits<double>::infinity();
    for (const en::core::Pose2& pose : result.path.poses) closest = std::min(closest, (pose.position - kPerson).norm());
    return closest;
}

}  // namespace

int main() {
    const double angry = closest_pass(en::proxemics::Emotion::angry);
    const double happy = closest_pass(en::proxemics::Emotion::happy);
    std::cout << "closest pass: angry " << angry << " m, happy " << happy << " m\n";
    // The angry zone (1.5 m) does not fit below the person's side of the corridor: the path keeps at least
    // its radius; the happy one (0.5 m) lets the path come closer.
    return (angry >= 1.5 - kResolution && happy > 0.0 && happy < angry) ? 0 : 1;
}
