#pragma once
/// \file
/// costmap_2d's cost values (costmap_2d/cost_values.h, nav2_costmap_2d/cost_values.hpp).

#include <cstdint>

namespace emonav::costmap {

/// Cell costs, exactly costmap_2d's: 0 free, 1..252 graded, 253 inscribed, 254 lethal, 255 unknown.
namespace cost {
inline constexpr std::uint8_t free_space = 0;
inline constexpr std::uint8_t inscribed = 253;  ///< the robot's centre here means the footprint touches an obstacle
inline constexpr std::uint8_t lethal = 254;     ///< an obstacle
inline constexpr std::uint8_t unknown = 255;    ///< never observed (NO_INFORMATION)
}  // namespace cost

}  // namespace emonav::costmap
