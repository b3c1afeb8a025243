#pragma once
/// \file
/// Exact Euclidean distance transforms of a Costmap2D: the distance from every cell centre to the nearest
/// obstacle cell centre, in linear time (Meijster et al. 2000, integer arithmetic).

#include <cstdint>
#include <limits>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/detail/edt.hpp"

namespace emonav::costmap {

/// Which cells count as obstacles for a distance transform.
struct ObstacleCells {
    std::uint8_t min_cost = cost::lethal;  ///< known cells with cost >= this (and != 255) are obstacles
    bool unknown = false;                  ///< unknown (255) cells are obstacles too

    /// The rule above in the form the transform uses.
    detail::SiteRule rule() const { return {min_cost, unknown}; }
};

/// Marks "no obstacle" in the outputs of squared_distance_transform.
inline constexpr std::uint32_t kNoObstacle = std::numeric_limits<std::uint32_t>::max();

/// A reusable exact Euclidean distance transform (its scratch buffers persist between calls, so repeated
/// calls on maps of the same size do not allocate). One thread per instance.
class DistanceTransform {
public:
    /// Squared distance [cells^2] from each cell of `map` to the nearest obstacle cell (0 on obstacles),
    /// written row-major into `out` (resized to map.cell_count()). Cells with no obstacle on the map, or
    /// none within 65534 cells, get kNoObstacle.
    void squared(const Costmap2D& map, std::vector<std::uint32_t>& out, const ObstacleCells& obstacles = {});

    /// Distance [m] from each cell centre to the nearest obstacle cell centre, row-major into `out`
    /// (resized to map.cell_count()); +infinity where squared() gives kNoObstacle.
    void metres(const Costmap2D& map, std::vector<float>& out, const ObstacleCells& obstacles = {});

private:
    detail::EdtScratch scratch_;
};

/// One-shot DistanceTransform::squared (allocates its scratch).
void squared_distance_transform(const Costmap2D& map, std::vector<std::uint32_t>& out,
                                const ObstacleCells& obstacles = {});
/// One-shot DistanceTransform::metres (allocates its scratch).
void distance_transform(const Costmap2D& map, std::vector<float>& out, const ObstacleCells& obstacles = {});

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/distance_transform.hpp"
#endif
