// Small helpers shared by the DWA planner's definitions (impl/dwa_planner, dwa_sampling, dwa_fields,
// dwa_rollout): installed with them, not API.
#pragma once

#include <cmath>
#include <cstdint>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/planning/detail/dwa_grids.hpp"

namespace emonav::planning::dwa {

/// -1, 0 or +1: the sign of `v`, 0 within 1e-6 of zero.
inline int sign_of(double v) { return v > 1e-6 ? 1 : (v < -1e-6 ? -1 : 0); }

/// The cells within `half` of `centre` (a square of 2 half + 1 cells a side), clipped to the map.
inline costmap::CellWindow square_window(const costmap::Costmap2D& map, const costmap::Cell& centre, int half) {
    const int cx = static_cast<int>(centre.x), cy = static_cast<int>(centre.y);
    return map.clip({cx - half, cy - half, cx + half + 1, cy + half + 1});
}

/// A chamfer distance in field units as metres.
inline double field_metres(std::int32_t units, double resolution) {
    return static_cast<double>(units) * resolution / detail::ChamferField::kUnitsPerCell;
}

}  // namespace emonav::planning::dwa
