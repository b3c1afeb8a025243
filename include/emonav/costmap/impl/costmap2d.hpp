// Inline definitions of emonav/costmap/costmap2d.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/costmap2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "emonav/core/error.hpp"

namespace emonav::costmap {
namespace detail {

EMONAV_INLINE void check_geometry(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin) {
    require(std::isfinite(resolution) && resolution > 0.0, "Costmap2D", "resolution", resolution,
            "must be finite and > 0");
    require(std::isfinite(origin.x()), "Costmap2D", "origin.x", origin.x(), "must be finite");
    require(std::isfinite(origin.y()), "Costmap2D", "origin.y", origin.y(), "must be finite");
    const auto cells = static_cast<unsigned long long>(size_x) * size_y;
    require(cells <= static_cast<unsigned long long>(std::numeric_limits<int>::max()), "Costmap2D", "size_x * size_y",
            cells, "exceeds 2^31 - 1 cells");
}

}  // namespace detail

EMONAV_INLINE Costmap2D::Costmap2D(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin,
                                   std::uint8_t fill) {
    resize(size_x, size_y, resolution, origin, fill);
}

EMONAV_INLINE void Costmap2D::resize(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin,
                                     std::uint8_t fill) {
    detail::check_geometry(size_x, size_y, resolution, origin);
    size_x_ = size_x;
    size_y_ = size_y;
    resolution_ = resolution;
    origin_ = origin;
    data_.assign(static_cast<std::size_t>(size_x) * size_y, fill);
}

EMONAV_INLINE bool Costmap2D::world_to_map(const core::Vec2& w, Cell& out) const {
    if (!w.allFinite()) return false;
    const double fx = std::floor((w.x() - origin_.x()) / resolution_);
    const double fy = std::floor((w.y() - origin_.y()) / resolution_);
    if (fx < 0.0 || fy < 0.0 || fx >= static_cast<double>(size_x_) || fy >= static_cast<double>(size_y_)) return false;
    out.x = static_cast<unsigned>(fx);
    out.y = static_cast<unsigned>(fy);
    return true;
}

EMONAV_INLINE void Costmap2D::world_to_map_unbounded(const core::Vec2& w, long& mx, long& my) const {
    constexpr double limit = 1e15;  // keeps the conversion defined for absurd inputs
    mx = static_cast<long>(std::clamp(std::floor((w.x() - origin_.x()) / resolution_), -limit, limit));
    my = static_cast<long>(std::clamp(std::floor((w.y() - origin_.y()) / resolution_), -limit, limit));
}

EMONAV_INLINE CellWindow Costmap2D::clip(const CellWindow& w) const {
    CellWindow c{std::max(w.min_x, 0), std::max(w.min_y, 0), std::min(w.max_x, static_cast<int>(size_x_)),
                 std::min(w.max_y, static_cast<int>(size_y_))};
    if (c.empty()) return {};
    return c;
}

EMONAV_INLINE CellWindow Costmap2D::window_of(const core::Vec2& min, const core::Vec2& max) const {
    if (!min.allFinite() || !max.allFinite() || min.x() > max.x() || min.y() > max.y()) return {};
    long x0, y0, x1, y1;
    world_to_map_unbounded(min, x0, y0);
    world_to_map_unbounded(max, x1, y1);
    const auto to_int = [](long v) {
        return static_cast<int>(std::clamp<long>(v, -1, std::numeric_limits<int>::max() - 1));
    };
    return clip({to_int(x0), to_int(y0), to_int(x1) + 1, to_int(y1) + 1});
}

EMONAV_INLINE void Costmap2D::fill(std::uint8_t value) { std::fill(data_.begin(), data_.end(), value); }

EMONAV_INLINE void Costmap2D::fill(const CellWindow& window, std::uint8_t value) {
    const CellWindow w = clip(window);
    for (int y = w.min_y; y < w.max_y; ++y)
        std::memset(data_.data() + index(static_cast<unsigned>(w.min_x), static_cast<unsigned>(y)), value,
                    static_cast<std::size_t>(w.width()));
}

EMONAV_INLINE Costmap2D Costmap2D::copy_window(const CellWindow& window) const {
    const CellWindow w = clip(window);
    Costmap2D out(static_cast<unsigned>(w.width()), static_cast<unsigned>(w.height()), resolution_,
                  origin_ + core::Vec2(w.min_x * resolution_, w.min_y * resolution_));
    for (int y = 0; y < w.height(); ++y)
        std::memcpy(out.data_.data() + out.index(0, static_cast<unsigned>(y)),
                    data_.data() + index(static_cast<unsigned>(w.min_x), static_cast<unsigned>(w.min_y + y)),
                    static_cast<std::size_t>(w.width()));
    return out;
}

EMONAV_INLINE std::pair<long, long> Costmap2D::shift_origin(const core::Vec2& new_origin, std::uint8_t fill_value) {
    require(new_origin.allFinite(), "Costmap2D::shift_origin", "new_origin", new_origin.transpose(), "must be finite");
    const long dx = std::lround(std::floor((new_origin.x() - origin_.x()) / resolution_ + 0.5));
    const long dy = std::lround(std::floor((new_origin.y() - origin_.y()) / resolution_ + 0.5));
    if (dx == 0 && dy == 0) return {0, 0};
    origin_ += core::Vec2(dx * resolution_, dy * resolution_);
    const long sx = size_x_, sy = size_y_;
    if (std::abs(dx) >= sx || std::abs(dy) >= sy) {
        fill(fill_value);
        return {dx, dy};
    }
    // New cell (x, y) holds old cell (x + dx, y + dy). Copy rows in an order that never reads a row that
    // was already overwritten; memmove handles the overlap within a row.
    const long width = sx - std::abs(dx);
    const long src_x = std::max(dx, 0L), dst_x = std::max(-dx, 0L);
    const auto move_row = [&](long y) {
        std::uint8_t* row = data_.data() + y * sx;
        const std::uint8_t* src = data_.data() + (y + dy) * sx;
        std::memmove(row + dst_x, src + src_x, static_cast<std::size_t>(width));
        if (dx > 0) std::memset(row + width, fill_value, static_cast<std::size_t>(dx));
        if (dx < 0) std::memset(row, fill_value, static_cast<std::size_t>(-dx));
    };
    if (dy >= 0) {
        for (long y = 0; y < sy - dy; ++y) move_row(y);
        for (long y = sy - dy; y < sy; ++y)
            std::memset(data_.data() + y * sx, fill_value, static_cast<std::size_t>(sx));
    } else {
        for (long y = sy - 1; y >= -dy; --y) move_row(y);
        for (long y = 0; y < -dy; ++y) std::memset(data_.data() + y * sx, fill_value, static_cast<std::size_t>(sx));
    }
    return {dx, dy};
}

}  // namespace emonav::costmap
