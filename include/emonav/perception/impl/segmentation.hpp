// Inline definitions of emonav/perception/segmentation.hpp, which includes this file at its end: not for direct use.
// Scan segmentation: Euclidean connected components of the valid points (see segmentation.hpp).
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/perception/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace emonav::perception {

namespace detail {
inline constexpr double kNoPoint = std::numeric_limits<double>::infinity();  // coordinates of an invalid beam's point
}  // namespace detail

EMONAV_INLINE void SegmentationParams::validate() const {
    constexpr std::string_view s = "SegmentationParams";
    require(std::isfinite(cluster_distance) && cluster_distance > 0.0, s, "cluster_distance", cluster_distance,
            "must be finite and > 0 [m]");
    require(min_points >= 1, s, "min_points", min_points, "must be >= 1");
    require(std::isfinite(max_range) && max_range > 0.0, s, "max_range", max_range, "must be finite and > 0 [m]");
}

EMONAV_INLINE Segmenter::Segmenter(const SegmentationParams& params) : params_(params) { params_.validate(); }

EMONAV_INLINE std::uint32_t Segmenter::find(std::uint32_t i) {
    while (parent_[i] != i) {
        parent_[i] = parent_[parent_[i]];
        i = parent_[i];
    }
    return i;
}

EMONAV_INLINE std::uint32_t Segmenter::unite(std::uint32_t a, std::uint32_t b) {
    // a and b are roots; the root of a component is its lowest beam.
    if (a == b) return a;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
    return a;
}

EMONAV_INLINE void Segmenter::link_by_grid(const Segmentation& out, double d2, double cell) {
    // Valid points sorted by square cell of side `cell` (< d / sqrt(2): all points of one cell are
    // linked at once); pairs closer than d lie in cells at most 2 apart per axis, so each pair of cells
    // within that range is checked until one linking pair is found (or none exists).
    grid_.clear();
    cells_.clear();
    if (grid_.capacity() < out.valid.size()) grid_.reserve(out.valid.size());  // once per scan size
    if (cells_.capacity() < out.valid.size() + 1) cells_.reserve(out.valid.size() + 1);
    for (std::size_t i = 0; i < out.valid.size(); ++i) {
        if (!out.valid[i]) continue;
        const core::Vec2& p = out.points[i];
        grid_.push_back({static_cast<std::int64_t>(std::floor(p.x() / cell)),
                         static_cast<std::int64_t>(std::floor(p.y() / cell)), static_cast<std::uint32_t>(i)});
    }
    std::sort(grid_.begin(), grid_.end(), [](const GridPoint& a, const GridPoint& b) {
        return a.cx != b.cx ? a.cx < b.cx : a.cy != b.cy ? a.cy < b.cy : a.beam < b.beam;
    });
    cells_.clear();
    for (std::size_t k = 0; k < grid_.size(); ++k)
        if (k == 0 || grid_[k].cx != grid_[k - 1].cx || grid_[k].cy != grid_[k - 1].cy)
            cells_.push_back(static_cast<std::uint32_t>(k));
    const std::size_t cell_count = cells_.size();
    cells_.push_back(static_cast<std::uint32_t>(grid_.size()));  // end sentinel
    auto cell_end = [&](std::size_t c) { return static_cast<std::size_t>(cells_[c + 1]); };
    for (std::size_t c = 0; c < cell_count; ++c) {
        std::uint32_t a = find(grid_[cells_[c]].beam);
        for (std::size_t k = cells_[c] + 1; k < cell_end(c); ++k) a = unite(a, find(grid_[k].beam));
    }
    auto lookup = [&](std::int64_t cx, std::int64_t cy) -> std::ptrdiff_t {
        std::size_t lo = 0, hi = cell_count;
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            const GridPoint& g = grid_[cells_[mid]];
            if (g.cx < cx || (g.cx == cx && g.cy < cy)) lo = mid + 1;
            else hi = mid;
        }
        if (lo < cell_count && grid_[cells_[lo]].cx == cx && grid_[cells_[lo]].cy == cy)
            return static_cast<std::ptrdiff_t>(lo);
        return -1;
    };
    for (std::size_t c = 0; c < cell_count; ++c) {
        const GridPoint& gc = grid_[cells_[c]];
        for (std::int64_t dx = 0; dx <= 2; ++dx) {
            for (std::int64_t dy = -2; dy <= 2; ++dy) {
                if (dx == 0 && dy <= 0) continue;  // each unordered pair of cells once
                const std::ptrdiff_t o = lookup(gc.cx + dx, gc.cy + dy);
                if (o < 0) continue;
                const auto oc = static_cast<std::size_t>(o);
                if (find(grid_[cells_[c]].beam) == find(grid_[cells_[oc]].beam)) continue;
                bool linked = false;
                for (std::size_t i = cells_[c]; i < cell_end(c) && !linked; ++i) {
                    const core::Vec2& p = out.points[grid_[i].beam];
                    for (std::size_t j = cells_[oc]; j < cell_end(oc); ++j) {
                        if ((out.points[grid_[j].beam] - p).squaredNorm() < d2) {
                            unite(find(grid_[i].beam), find(grid_[j].beam));
                            linked = true;
                            break;
                        }
                    }
                }
            }
        }
    }
}

EMONAV_INLINE void Segmenter::segment(const core::LaserScan& scan, Segmentation& out) {
    scan.validate("Segmenter::segment: scan");
    const std::size_t n = scan.ranges.size();
    out.clusters.clear();
    out.beams.clear();
    // Beams in clusters and clusters never exceed the beam count: reserve that once per scan size, so that
    // a scan with more valid returns than any before does not allocate.
    if (out.beams.capacity() < n) out.beams.reserve(n);
    if (out.clusters.capacity() < n) out.clusters.reserve(n);
    out.points.resize(n);
    out.valid.resize(n);
    parent_.resize(n);
    window_end_.resize(n);
    count_.resize(n);
    cluster_of_root_.resize(n);

    if (n != cos_.size() || scan.angle_min != cached_angle_min_ || scan.angle_increment != cached_increment_) {
        cos_.resize(n);
        sin_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
            cos_[i] = std::cos(a);
            sin_[i] = std::sin(a);
        }
        cached_angle_min_ = scan.angle_min;
        cached_increment_ = scan.angle_increment;
    }
    const double inc = std::abs(scan.angle_increment);
    const double d = params_.cluster_distance;
    const double d2 = d * d;
    const double d_over_inc = d / inc;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = scan.ranges[i];
        const bool ok = std::isfinite(r) && r > scan.range_min && r < scan.range_max;
        out.valid[i] = ok ? 1 : 0;
        // An invalid beam's point lies at infinity: no distance test links it, so the window loop below
        // needs no validity check.
        out.points[i] = ok ? core::Vec2(r * cos_[i], r * sin_[i]) : core::Vec2::Constant(detail::kNoPoint);
        parent_[i] = static_cast<std::uint32_t>(i);
        count_[i] = 0;
        cluster_of_root_[i] = -1;
    }

    // Any point within d of p_i lies within asin(x) <= x / sqrt(1 - x^2) <= x / (1 - x) = d / (r_i - d)
    // (x = d / r_i) of beam i's angle, so the window below is exhaustive: the components are exactly those
    // of the "closer than d" graph (the bound costs one division per beam instead of an asin).
    // The window search costs the sum of the windows; for real scanners that is a few beams each, but
    // a scan with a tiny angle increment (or many points nearer than d) makes it quadratic. Then the
    // grid search below (same components, cost linear in the points for any spread-out scan) is used.
    std::size_t work = 0;
    bool far = false;                                       // a point too far out for integer grid cells
    const double cell = d / std::sqrt(2.0) * (1.0 - 1e-9);  // two points in one cell are closer than d
    for (std::size_t i = 0; i < n; ++i) {
        if (!out.valid[i]) continue;
        const double r = scan.ranges[i];
        std::size_t window = n;
        if (d < 0.99 * r) {
            const double w = d_over_inc / (r - d) + 1.0;
            if (w < static_cast<double>(n)) window = static_cast<std::size_t>(w);
        }
        window_end_[i] = static_cast<std::uint32_t>((window >= n - i) ? n : i + window + 1);
        work += std::min(window, n - i);
        if (!(r / cell < 1e12)) far = true;
    }
    if (work > 64 * n + 4096 && !far) {
        link_by_grid(out, d2, cell);
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            if (!out.valid[i]) continue;
            const std::size_t end = window_end_[i];
            const core::Vec2& p = out.points[i];
            std::uint32_t a = find(static_cast<std::uint32_t>(i));
            for (std::size_t j = i + 1; j < end; ++j) {
                if ((out.points[j] - p).squaredNorm() < d2) {
                    // j > i has only been linked from beams before i, so its root is usually itself or a.
                    a = unite(a, find(static_cast<std::uint32_t>(j)));
                }
            }
        }
    }

    // Every parent is a lower beam (unite keeps the lowest as the root), so one ascending pass points
    // every beam straight at its root. Then sizes and centroids per component.
    for (std::size_t i = 0; i < n; ++i) parent_[i] = parent_[parent_[i]];
    for (std::size_t i = 0; i < n; ++i)
        if (out.valid[i]) ++count_[parent_[i]];
    std::uint32_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!out.valid[i] || parent_[i] != i) continue;
        if (count_[i] < static_cast<std::uint32_t>(params_.min_points)) continue;
        Cluster c;
        c.begin = total;
        c.count = 0;
        c.first_beam = static_cast<std::uint32_t>(i);
        c.last_beam = static_cast<std::uint32_t>(i);
        cluster_of_root_[i] = static_cast<std::int32_t>(out.clusters.size());
        total += count_[i];
        out.clusters.push_back(c);
    }
    out.beams.resize(total);
    for (std::size_t i = 0; i < n; ++i) {
        if (!out.valid[i]) continue;
        const std::int32_t k = cluster_of_root_[parent_[i]];
        if (k < 0) continue;
        Cluster& c = out.clusters[static_cast<std::size_t>(k)];
        out.beams[c.begin + c.count] = static_cast<std::uint32_t>(i);
        ++c.count;
        c.last_beam = static_cast<std::uint32_t>(i);
        c.centroid += out.points[i];
    }
    // Drop clusters beyond max_range (centroid range), compacting in place.
    std::size_t kept = 0;
    std::uint32_t write = 0;
    for (std::size_t k = 0; k < out.clusters.size(); ++k) {
        Cluster c = out.clusters[k];
        c.centroid /= static_cast<double>(c.count);
        if (c.centroid.norm() > params_.max_range) continue;
        for (std::uint32_t m = 0; m < c.count; ++m) out.beams[write + m] = out.beams[c.begin + m];
        c.begin = write;
        write += c.count;
        out.clusters[kept++] = c;
    }
    out.clusters.resize(kept);
    out.beams.resize(write);
}

}  // namespace emonav::perception
