// Downstream use of emonav::emonav through find_package(emonav).
#include <emonav/emonav.hpp>

#include <iostream>

int main() {
    namespace en = emonav;
    const en::core::Pose2 pose(1.0, 2.0, en::core::deg_to_rad(90.0));
    const en::core::Vec2 ahead = pose.to_parent(en::core::Vec2(1.0, 0.0));
    en::costmap::Costmap2D map(10, 10, 0.1, en::core::Vec2(0.0, 0.0));
    en::costmap::Cell cell;
    const bool on_map = map.world_to_map(en::core::Vec2(0.55, 0.25), cell);
    std::cout << "ahead " << ahead.transpose() << " cell " << cell.x << "," << cell.y << "\n";
    return (on_map && cell.x == 5 && cell.y == 2 && std::abs(ahead.x() - 1.0) < 1e-12) ? 0 : 1;
}
