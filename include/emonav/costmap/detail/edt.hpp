#pragma once
/// \file
/// The exact Euclidean distance transform core (Meijster, Roerdink & Hesselink 2000, "A general algorithm
/// for computing distance transforms in linear time"): a column pass giving each cell its vertical distance
/// to the nearest site in its column, then a row pass taking the lower envelope of the parabolas
/// (x - i)^2 + g(i)^2 with integer separators. Both passes are linear in the number of cells, and all
/// arithmetic is integer, so the squared distances are exact. Internal to emonav::costmap.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "emonav/core/detail/large_page_allocator.hpp"
#include "emonav/costmap/costmap2d.hpp"

namespace emonav::costmap::detail {

/// Which cost values count as sites (obstacles) of the transform: known costs >= min_cost, and unknown
/// (255) when `unknown` is set. Written as a branch-free test so that the column pass vectorises.
struct SiteRule {
    std::uint8_t min_cost = 254;
    bool unknown = false;
    bool operator()(std::uint8_t c) const { return (c >= min_cost) & ((c != 255) | unknown); }
};

/// Scratch buffers of the transform, reused across calls (grown, never shrunk).
struct EdtScratch {
    /// Column distances over the source window, row-major (on huge pages when large).
    std::vector<std::uint16_t, core::detail::LargePageAllocator<std::uint16_t>> g;
    std::vector<std::uint8_t> row_near;   ///< per row: some g < cap
    std::vector<std::int64_t> s, t;       ///< Meijster's envelope: parabola apex and start
    std::vector<std::uint32_t> row;       ///< squared distances of one row
    std::vector<std::int16_t> g2_padded;  ///< small-cap path: g^2 of one row, padded by cap on both sides
    std::vector<std::int16_t> best;       ///< small-cap path: running minimum of one row
};

/// Caps up to this use the windowed row pass (exact, O(cap) per cell, vectorised); larger caps use
/// Meijster's O(1)-per-cell envelope.
inline constexpr unsigned kSmallCap = 32;

/// Computes squared Euclidean distances [cells^2] to the nearest site of `map` inside `source` (clipped),
/// where each column distance is capped at `cap` (1..65535): the result equals the exact squared distance
/// whenever that is < cap^2, and is >= cap^2 otherwise. For each row y in `rows` (clipped to `source`),
/// calls sink(y, d2) where d2[i] belongs to cell (source.min_x + i, y), or sink(y, nullptr) when no cell of
/// the row is closer than cap to a site. Linear in source.cell_count() (times cap for caps up to
/// kSmallCap, where the row pass is a vectorised minimum over the 2 cap - 1 nearest columns, faster than
/// the envelope there); no allocation once warm.
template <typename Sink>
void squared_edt_rows(const Costmap2D& map, const SiteRule& site, CellWindow source, CellWindow rows, unsigned cap,
                      EdtScratch& scratch, Sink&& sink) {
    source = map.clip(source);
    rows =
        CellWindow{source.min_x, std::max(rows.min_y, source.min_y), source.max_x, std::min(rows.max_y, source.max_y)};
    if (source.empty() || rows.empty()) return;
    cap = std::clamp(cap, 1u, 65535u);
    const std::size_t w = static_cast<std::size_t>(source.width());
    const std::size_t h = static_cast<std::size_t>(source.height());
    if (scratch.g.size() < w * h) scratch.g.resize(w * h);
    if (scratch.row_near.size() < h) scratch.row_near.resize(h);
    if (scratch.row.size() < w) scratch.row.resize(w);
    if (scratch.s.size() < w) {
        scratch.s.resize(w);
        scratch.t.resize(w);
    }
    std::uint16_t* g = scratch.g.data();
    const std::uint16_t cap16 = static_cast<std::uint16_t>(cap);
    const std::uint8_t* cells = map.data();
    const std::size_t stride = map.size_x();

    // Column pass, top-down then bottom-up, row by row so that the inner loops run over contiguous memory.
    for (std::size_t y = 0; y < h; ++y) {
        const std::uint8_t* in = cells + (static_cast<std::size_t>(source.min_y) + y) * stride + source.min_x;
        std::uint16_t* out = g + y * w;
        if (y == 0) {
            for (std::size_t x = 0; x < w; ++x) out[x] = site(in[x]) ? 0 : cap16;
        } else {
            const std::uint16_t* above = out - w;
            for (std::size_t x = 0; x < w; ++x) {
                const unsigned next = std::min<unsigned>(above[x] + 1u, cap);
                out[x] = site(in[x]) ? 0 : static_cast<std::uint16_t>(next);
            }
        }
    }
    for (std::size_t y = h; y-- > 0;) {
        std::uint16_t* out = g + y * w;
        unsigned row_min = cap;
        if (y + 1 < h) {
            const std::uint16_t* below = out + w;
            for (std::size_t x = 0; x < w; ++x) {
                const unsigned v = std::min<unsigned>(out[x], below[x] + 1u);
                out[x] = static_cast<std::uint16_t>(v);
                row_min = std::min(row_min, v);
            }
        } else {
            for (std::size_t x = 0; x < w; ++x) row_min = std::min<unsigned>(row_min, out[x]);
        }
        scratch.row_near[y] = row_min < cap;
    }

    std::uint32_t* d2 = scratch.row.data();
    if (cap <= kSmallCap) {
        // Exact: a site farther than cap - 1 columns away has (x - i)^2 >= cap^2 and cannot give a
        // distance below cap^2; every nearer column is scanned.
        const std::size_t r = cap - 1;
        if (scratch.g2_padded.size() < w + 2 * r) scratch.g2_padded.resize(w + 2 * r);
        if (scratch.best.size() < w) scratch.best.resize(w);
        std::int16_t* g2 = scratch.g2_padded.data();
        std::int16_t* best = scratch.best.data();
        const auto far = static_cast<std::int16_t>(cap * cap);
        for (std::size_t i = 0; i < r; ++i) g2[i] = g2[w + r + i] = far;
        for (int y = rows.min_y; y < rows.max_y; ++y) {
            const std::size_t ry = static_cast<std::size_t>(y - source.min_y);
            if (!scratch.row_near[ry]) {
                sink(y, static_cast<const std::uint32_t*>(nullptr));
                continue;
            }
            const std::uint16_t* gy = g + ry * w;
            for (std::size_t x = 0; x < w; ++x) g2[r + x] = static_cast<std::int16_t>(gy[x] * gy[x]);
            for (std::size_t x = 0; x < w; ++x) best[x] = g2[r + x];
            for (std::size_t k = 1; k <= r; ++k) {
                const auto kk = static_cast<std::int16_t>(k * k);
                const std::int16_t* left = g2 + r - k;
                const std::int16_t* right = g2 + r + k;
                for (std::size_t x = 0; x < w; ++x) {
                    const std::int16_t a = static_cast<std::int16_t>(left[x] + kk);
                    const std::int16_t b = static_cast<std::int16_t>(right[x] + kk);
                    const std::int16_t m = a < b ? a : b;
                    best[x] = m < best[x] ? m : best[x];
                }
            }
            for (std::size_t x = 0; x < w; ++x) d2[x] = static_cast<std::uint32_t>(best[x]);
            sink(y, static_cast<const std::uint32_t*>(d2));
        }
        return;
    }

    // Row pass (Meijster's phase 2) for the requested rows.
    std::int64_t* s = scratch.s.data();
    std::int64_t* t = scratch.t.data();
    const std::int64_t m = static_cast<std::int64_t>(w);
    for (int y = rows.min_y; y < rows.max_y; ++y) {
        const std::size_t ry = static_cast<std::size_t>(y - source.min_y);
        if (!scratch.row_near[ry]) {
            sink(y, static_cast<const std::uint32_t*>(nullptr));
            continue;
        }
        const std::uint16_t* gy = g + ry * w;
        const auto f = [gy](std::int64_t x, std::int64_t i) {
            const std::int64_t dx = x - i;
            const std::int64_t gi = gy[i];
            return dx * dx + gi * gi;
        };
        std::int64_t q = 0;
        s[0] = 0;
        t[0] = 0;
        for (std::int64_t u = 1; u < m; ++u) {
            while (q >= 0 && f(t[q], s[q]) > f(t[q], u)) --q;
            if (q < 0) {
                q = 0;
                s[0] = u;
            } else {
                const std::int64_t i = s[q];
                const std::int64_t gu = gy[u], gi = gy[i];
                const std::int64_t sep = (u * u - i * i + gu * gu - gi * gi) / (2 * (u - i));
                const std::int64_t start = 1 + sep;
                if (start < m) {
                    ++q;
                    s[q] = u;
                    t[q] = start;
                }
            }
        }
        for (std::int64_t u = m - 1; u >= 0; --u) {
            d2[u] = static_cast<std::uint32_t>(std::min<std::int64_t>(f(u, s[q]), 0xFFFFFFFFLL));
            if (u == t[q]) --q;
        }
        sink(y, static_cast<const std::uint32_t*>(d2));
    }
}

}  // namespace emonav::costmap::detail
