#pragma once
/// \file
/// Conversion between costmap_2d cost values (0..255) and nav_msgs/OccupancyGrid values (-1, 0..100), for
/// publishing an emonav costmap from a ROS node or reading a ROS occupancy grid, without any ROS type.

#include <cstdint>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"

namespace emonav::costmap {

/// The OccupancyGrid value of one cost, with costmap_2d's publisher table (costmap_2d_publisher.cpp):
/// 0 (free) -> 0, 253 (inscribed) -> 99, 254 (lethal) -> 100, 255 (unknown) -> -1, and 1..252 spread
/// linearly over 1..98 as 1 + 97 * (cost - 1) / 251 (integer division).
constexpr std::int8_t cost_to_published_occupancy(std::uint8_t cost) {
    if (cost == cost::free_space) return 0;
    if (cost == cost::inscribed) return 99;
    if (cost == cost::lethal) return 100;
    if (cost == cost::unknown) return -1;
    return static_cast<std::int8_t>(1 + (97 * (cost - 1)) / 251);
}

/// The cost of one OccupancyGrid value, as costmap_2d's static layer reads a map (trinary by default):
/// -1 -> unknown (or free when `track_unknown` is false), >= `lethal_threshold` (default 100) -> lethal,
/// otherwise free when `trinary`, else value / lethal_threshold * 254 (static_layer.cpp interpretValue).
/// Values below -1 or above 100 are treated as unknown.
constexpr std::uint8_t published_occupancy_to_cost(std::int8_t value, bool trinary = true, bool track_unknown = true,
                                                   int lethal_threshold = 100) {
    if (value == -1 || value < -1 || value > 100) return track_unknown ? cost::unknown : cost::free_space;
    if (value >= lethal_threshold) return cost::lethal;
    if (trinary) return cost::free_space;
    return static_cast<std::uint8_t>(static_cast<double>(value) / lethal_threshold * 254.0);
}

/// Writes `map` as OccupancyGrid data (row-major, row 0 at the origin, as nav_msgs expects) into `out`,
/// which is resized to the map's cell count (reuse it between calls to avoid allocation).
inline void to_occupancy_grid(const Costmap2D& map, std::vector<std::int8_t>& out) {
    out.resize(map.cell_count());
    const std::uint8_t* data = map.data();
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = cost_to_published_occupancy(data[i]);
}

}  // namespace emonav::costmap
