// Inline definitions of emonav/planning/detail/dwa_grids.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/planning/detail/dwa_grids.hpp"

#include <algorithm>

#include "emonav/costmap/cost_values.hpp"

namespace emonav::planning::detail {

EMONAV_INLINE void ChamferField::reserve(std::size_t cells) {
    // The grid carries a one-cell blocked border: room for (side + 2)^2 cells.
    std::size_t side = 1;
    while (side * side < cells) ++side;
    const std::size_t padded = (side + 2) * (side + 2);
    dist_.reserve(padded);
    for (auto& b : buckets_) b.reserve(cells / 4 + 64);
}

EMONAV_INLINE void ChamferField::reset(const costmap::Costmap2D& map, const costmap::CellWindow& window,
                                       std::uint8_t block_from) {
    window_ = window;
    seeds_ = 0;
    queued_ = 0;
    for (auto& b : buckets_) b.clear();
    const int w = window.width();
    stride_ = w + 2;
    const std::size_t n = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(window.height() + 2);
    dist_.assign(n, kBlocked);  // no reallocation once capacity suffices; the border stays blocked
    for (int my = window.min_y; my < window.max_y; ++my) {
        const std::uint8_t* row =
            map.data() + map.index(static_cast<unsigned>(window.min_x), static_cast<unsigned>(my));
        std::int32_t* out = dist_.data() + local(window.min_x, my);
        for (int i = 0; i < w; ++i) out[i] = row[i] >= block_from ? kBlocked : kUnreachable;
    }
}

EMONAV_INLINE bool ChamferField::add_seed(int mx, int my) {
    if (!window_.contains(mx, my)) return false;
    const std::size_t i = local(mx, my);
    if (dist_[i] == kBlocked) return false;
    if (dist_[i] != 0) {
        dist_[i] = 0;
        buckets_[0].push_back(static_cast<std::int32_t>(i));
        ++queued_;
        ++seeds_;
    }
    return true;
}

EMONAV_INLINE void ChamferField::propagate() {
    // Dial's algorithm with lazy deletion: a cell may sit in several buckets; only the entry whose
    // distance still matches is expanded. Edge weights 5 and 7 are below the 8 buckets, so relaxations
    // from bucket `current` never land in it, and the one-cell blocked border removes bounds checks.
    // Blocked cells hold kBlocked (-1), below every distance, so `d < dist[j]` also rejects them.
    const std::int32_t s = stride_;
    std::int32_t* dist = dist_.data();
    for (std::int32_t current = 0; queued_ > 0; ++current) {
        std::vector<std::int32_t>& bucket = buckets_[static_cast<std::size_t>(current) & 7u];
        for (std::size_t k = 0; k < bucket.size(); ++k) {
            const std::int32_t i = bucket[k];
            --queued_;
            if (dist[i] != current) continue;  // stale: settled earlier with a smaller distance
            auto relax = [&](std::int32_t j, std::int32_t step) {
                const std::int32_t d = current + step;
                if (d >= dist[j]) return;
                dist[j] = d;
                buckets_[static_cast<std::size_t>(d) & 7u].push_back(j);
                ++queued_;
            };
            const bool l = dist[i - 1] != kBlocked, r = dist[i + 1] != kBlocked;
            const bool dn = dist[i - s] != kBlocked, up = dist[i + s] != kBlocked;
            relax(i - 1, 5);
            relax(i + 1, 5);
            relax(i - s, 5);
            relax(i + s, 5);
            // Diagonals only when both orthogonal neighbours are free (no corner cutting).
            if (l && dn) relax(i - s - 1, 7);
            if (r && dn) relax(i - s + 1, 7);
            if (l && up) relax(i + s - 1, 7);
            if (r && up) relax(i + s + 1, 7);
        }
        bucket.clear();
    }
}

EMONAV_INLINE void ClearanceField::reserve(std::size_t cells, std::size_t side) {
    d2_.reserve(cells);
    scratch_.g.reserve(cells);
    scratch_.row_near.reserve(side);
    scratch_.row.reserve(side);
    scratch_.s.reserve(side);
    scratch_.t.reserve(side);
}

EMONAV_INLINE void ClearanceField::compute(const costmap::Costmap2D& map, const costmap::CellWindow& window,
                                           bool unknown_is_obstacle) {
    window_ = window;
    const std::size_t w = static_cast<std::size_t>(window.width());
    d2_.resize(window.cell_count());
    if (d2_.empty()) return;
    const costmap::detail::SiteRule obstacle{costmap::cost::lethal, unknown_is_obstacle};
    // With the largest cap, a window with any obstacle has every row near one (its column distance is below
    // the window's height): rows come back exact, or all without an obstacle (kFar).
    costmap::detail::squared_edt_rows(map, obstacle, window, window, kColumnCap, scratch_,
                                      [&](int y, const std::uint32_t* d2) {
                                          float* out = d2_.data() + static_cast<std::size_t>(y - window.min_y) * w;
                                          if (!d2) {
                                              std::fill(out, out + w, kFar);
                                              return;
                                          }
                                          for (std::size_t i = 0; i < w; ++i) out[i] = static_cast<float>(d2[i]);
                                      });
}

}  // namespace emonav::planning::detail
