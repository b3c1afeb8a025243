// Inline definitions of emonav/costmap/distance_transform.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace emonav::costmap {

EMONAV_INLINE void DistanceTransform::squared(const Costmap2D& map, std::vector<std::uint32_t>& out,
                                              const ObstacleCells& obstacles) {
    out.resize(map.cell_count());
    if (out.empty()) return;
    // A cap above the grid's diagonal keeps every existing distance exact (see detail::squared_edt_rows).
    const unsigned long long span = static_cast<unsigned long long>(map.size_x()) + map.size_y();
    const unsigned cap = static_cast<unsigned>(std::min<unsigned long long>(span, 65535));
    const std::uint64_t limit = static_cast<std::uint64_t>(cap) * cap;
    const std::size_t w = map.size_x();
    detail::squared_edt_rows(map, obstacles.rule(), map.full_window(), map.full_window(), cap, scratch_,
                             [&](int y, const std::uint32_t* d2) {
                                 std::uint32_t* row = out.data() + static_cast<std::size_t>(y) * w;
                                 if (d2 == nullptr) {
                                     std::fill(row, row + w, kNoObstacle);
                                     return;
                                 }
                                 for (std::size_t x = 0; x < w; ++x) row[x] = d2[x] >= limit ? kNoObstacle : d2[x];
                             });
}

EMONAV_INLINE void DistanceTransform::metres(const Costmap2D& map, std::vector<float>& out,
                                             const ObstacleCells& obstacles) {
    out.resize(map.cell_count());
    if (out.empty()) return;
    const unsigned long long span = static_cast<unsigned long long>(map.size_x()) + map.size_y();
    const unsigned cap = static_cast<unsigned>(std::min<unsigned long long>(span, 65535));
    const std::uint64_t limit = static_cast<std::uint64_t>(cap) * cap;
    const std::size_t w = map.size_x();
    const double res = map.resolution();
    constexpr float inf = std::numeric_limits<float>::infinity();
    detail::squared_edt_rows(
        map, obstacles.rule(), map.full_window(), map.full_window(), cap, scratch_,
        [&](int y, const std::uint32_t* d2) {
            float* row = out.data() + static_cast<std::size_t>(y) * w;
            if (d2 == nullptr) {
                std::fill(row, row + w, inf);
                return;
            }
            for (std::size_t x = 0; x < w; ++x)
                row[x] = d2[x] >= limit ? inf : static_cast<float>(std::sqrt(static_cast<double>(d2[x])) * res);
        });
}

EMONAV_INLINE void squared_distance_transform(const Costmap2D& map, std::vector<std::uint32_t>& out,
                                              const ObstacleCells& obstacles) {
    DistanceTransform().squared(map, out, obstacles);
}

EMONAV_INLINE void distance_transform(const Costmap2D& map, std::vector<float>& out, const ObstacleCells& obstacles) {
    DistanceTransform().metres(map, out, obstacles);
}

}  // namespace emonav::costmap
