// Hello, emonav: a pose, a laser scan and a costmap cell, through the public API.
// This file is also the hello-world of docs/index.md and is built and run by ctest.
#include <emonav/emonav.hpp>

#include <cmath>
#include <iostream>

int main() {
    namespace en = emonav;
    // Pepper at (1, 2) facing +y (REP-103: x forward, y left, yaw counter-clockwise).
    const en::core::Pose2 robot(1.0, 2.0, en::core::deg_to_rad(90.0));
    const en::core::Footprint footprint = en::core::Footprint::pepper();

    // A three-beam scan: left, ahead, right; the middle beam has no return (NaN).
    en::core::LaserScan scan;
    scan.angle_min = -en::core::kPi / 2;
    scan.angle_increment = en::core::kPi / 2;
    scan.range_min = 0.1;
    scan.range_max = 10.0;
    scan.ranges = {2.0f, NAN, 3.0f};
    scan.validate();

    // A 10 m x 10 m costmap at 5 cm; mark every beam end point as lethal.
    en::costmap::Costmap2D map(200, 200, 0.05, en::core::Vec2(-5.0, -5.0));
    int marked = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_valid(i)) continue;
        en::costmap::Cell cell;
        if (map.world_to_map(robot.to_parent(scan.point(i)), cell)) {
            map.set_cost(cell.x, cell.y, en::costmap::cost::lethal);
            ++marked;
        }
    }
    std::cout << "robot radius " << footprint.circumscribed_radius() << " m, marked " << marked << " obstacle cells\n";
    return marked == 2 ? 0 : 1;
}
