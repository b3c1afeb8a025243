// Inline definitions of emonav/planning/detail/dwa_grids.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/planning/detail/dwa_grids.hpp"

#include <algorithm>

#include "emonav/costmap/cost_values.hpp"

namespace emonav::planning::detail {

inline void ChamferField::reserve(std::size_t cells) {
    // The grid carries a one-cell blocked border: room for (side + 2)^2 cells.
    std::size_t side = 1;
    while (side * side < cells) ++side;
    const std::size_t padded = (side + 2) * (side + 2);
    dist_.reserve(padded);
    for (auto& b : buckets_) b.reserve(cells / 4 + 64);
}

inline void ChamferField::reset(const costmap::Costmap2D& map, const costmap::CellWindow& window, std::uint8_t block_from) {
    window_ = window;
    seeds_ = 0;
    queued_ = 0;
    for (auto& b : buckets_) b.clear();
    const int w = window.width();
    stride_ = w + 2;
    const std::size_t n = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(window.height() + 2);
    dist_.assign(n, kBlocked);  // no reallocation once capacity suffices; the border stays blocked
    for (int my = window.min_y; my < window.max_y; ++my) {
        const std::uint8_t* row = map.data() + map.index(static_cast<unsigned>(window.min_x), static_cast<unsigned>(my));
        std::int32_t* out = dist_.data() + local(window.min_x, my);
        for (int i = 0; i < w; ++i) out[i] = row[i] >= block_from ? kBlocked : kUnreachable;
    }
}

inline bool ChamferField::add_seed(int mx, int my) {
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

inline void ChamferField::propagate() {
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


// One-dimensional squared distance transform of f[0..n) into d[0..n) (Felzenszwalb & Huttenlocher 2012,
// "Distance Transforms of Sampled Functions", algorithm DT(f)). v and z are scratch of size n and n + 1.
inline void transform_1d(const float* f, float* d, int n, int* v, float* z, std::size_t stride) {
    // Only finite samples carry a parabola; kFar samples are "no obstacle".
    int k = -1;
    for (int q = 0; q < n; ++q) {
        const float fq = f[static_cast<std::size_t>(q) * stride];
        if (fq >= ClearanceField::kFar) continue;
        float s = 0.0f;
        while (k >= 0) {
            const int p = v[k];
            const float fp = f[static_cast<std::size_t>(p) * stride];
            s = ((fq + static_cast<float>(q) * static_cast<float>(q)) -
                 (fp + static_cast<float>(p) * static_cast<float>(p))) /
                (2.0f * static_cast<float>(q - p));
            if (s > z[k]) break;
            --k;
        }
        if (k < 0) {
            k = 0;
            v[0] = q;
            z[0] = -ClearanceField::kFar;
        } else {
            ++k;
            v[k] = q;
            z[k] = s;
        }
        z[k + 1] = ClearanceField::kFar;
    }
    if (k < 0) {
        for (int q = 0; q < n; ++q) d[static_cast<std::size_t>(q) * stride] = ClearanceField::kFar;
        return;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < static_cast<float>(q)) ++k;
        const float dq = static_cast<float>(q - v[k]);
        d[static_cast<std::size_t>(q) * stride] = dq * dq + f[static_cast<std::size_t>(v[k]) * stride];
    }
}


inline void ClearanceField::reserve(std::size_t cells, std::size_t side) {
    d2_.reserve(cells);
    f_.reserve(cells);
    v_.reserve(side);
    z_.reserve(side + 1);
}

inline void ClearanceField::compute(const costmap::Costmap2D& map, const costmap::CellWindow& window, bool unknown_is_obstacle) {
    window_ = window;
    const int w = window.width();
    const int h = window.height();
    const std::size_t n = window.cell_count();
    d2_.resize(n);
    f_.resize(n);
    const std::size_t longest = static_cast<std::size_t>(std::max(w, h));
    v_.resize(longest);
    z_.resize(longest + 1);
    if (n == 0) return;
    bool any = false;
    for (int my = window.min_y; my < window.max_y; ++my) {
        const std::uint8_t* row = map.data() + map.index(static_cast<unsigned>(window.min_x), static_cast<unsigned>(my));
        float* out = f_.data() + static_cast<std::size_t>(my - window.min_y) * static_cast<std::size_t>(w);
        for (int i = 0; i < w; ++i) {
            const bool obstacle = row[i] == costmap::cost::lethal || (unknown_is_obstacle && row[i] == costmap::cost::unknown);
            out[i] = obstacle ? 0.0f : kFar;
            any = any || obstacle;
        }
    }
    if (!any) {
        std::fill(d2_.begin(), d2_.end(), kFar);
        return;
    }
    // Columns (stride w) from f_ into d2_, then rows (stride 1) from d2_ back into f_, then swap.
    for (int x = 0; x < w; ++x) transform_1d(f_.data() + x, d2_.data() + x, h, v_.data(), z_.data(), static_cast<std::size_t>(w));
    for (int y = 0; y < h; ++y) {
        const std::size_t o = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        transform_1d(d2_.data() + o, f_.data() + o, w, v_.data(), z_.data(), 1);
    }
    d2_.swap(f_);
}

}  // namespace emonav::planning::detail
