#pragma once
/// \file
/// A 2D grid of costmap_2d cost values with its placement in the world.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "emonav/core/detail/large_page_allocator.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/costmap/cost_values.hpp"

namespace emonav::costmap {

/// A rectangle of cells, half-open: x in [min_x, max_x), y in [min_y, max_y). Empty when min >= max.
struct CellWindow {
    int min_x = 0;
    int min_y = 0;
    int max_x = 0;
    int max_y = 0;

    bool empty() const { return min_x >= max_x || min_y >= max_y; }
    int width() const { return empty() ? 0 : max_x - min_x; }
    int height() const { return empty() ? 0 : max_y - min_y; }
    std::size_t cell_count() const { return static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()); }
    bool contains(int x, int y) const { return x >= min_x && x < max_x && y >= min_y && y < max_y; }
    bool operator==(const CellWindow& o) const {
        return min_x == o.min_x && min_y == o.min_y && max_x == o.max_x && max_y == o.max_y;
    }
    bool operator!=(const CellWindow& o) const { return !(*this == o); }
};

/// The cell (mx, my) of a map; mx along x (columns), my along y (rows).
struct Cell {
    unsigned x = 0;
    unsigned y = 0;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
};

/// A grid of uint8 costs (costmap_2d values, see cost_values.hpp), row-major with row 0 at the world
/// origin's y: cell (mx, my) covers world x in [origin.x + mx*res, origin.x + (mx+1)*res) and likewise y.
/// Storage is contiguous (`data()[my * size_x() + mx]`), so planners can index it directly.
/// Not thread-safe; one writer at a time.
class Costmap2D {
public:
    /// An empty 0 x 0 map with resolution 1 m.
    Costmap2D() = default;

    /// A `size_x` x `size_y` grid of `resolution` [m/cell] whose lower-left corner is at `origin` [m],
    /// every cell set to `fill`. Throws emonav::Error when resolution is not finite and > 0, the origin is
    /// not finite, or the grid would exceed 2^31 cells.
    Costmap2D(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin,
              std::uint8_t fill = cost::free_space);

    unsigned size_x() const { return size_x_; }                ///< [cells]
    unsigned size_y() const { return size_y_; }                ///< [cells]
    double resolution() const { return resolution_; }          ///< [m/cell]
    const core::Vec2& origin() const { return origin_; }       ///< lower-left corner [m]
    double size_x_m() const { return size_x_ * resolution_; }  ///< [m]
    double size_y_m() const { return size_y_ * resolution_; }  ///< [m]
    std::size_t cell_count() const { return data_.size(); }
    /// The whole map as a window.
    CellWindow full_window() const { return {0, 0, static_cast<int>(size_x_), static_cast<int>(size_y_)}; }

    /// Cost at (mx, my); the cell must be on the map (unchecked).
    std::uint8_t cost(unsigned mx, unsigned my) const { return data_[index(mx, my)]; }
    /// Sets the cost at (mx, my); the cell must be on the map (unchecked).
    void set_cost(unsigned mx, unsigned my, std::uint8_t value) { data_[index(mx, my)] = value; }
    std::size_t index(unsigned mx, unsigned my) const { return static_cast<std::size_t>(my) * size_x_ + mx; }
    std::uint8_t* data() { return data_.data(); }
    const std::uint8_t* data() const { return data_.data(); }

    /// True when the cell (mx, my) lies on the map.
    bool in_bounds(long mx, long my) const {
        return mx >= 0 && my >= 0 && mx < static_cast<long>(size_x_) && my < static_cast<long>(size_y_);
    }

    /// The cell containing world point `w`. Returns false (and leaves `out` untouched) when the point is
    /// off the map or not finite; never wraps or clamps.
    bool world_to_map(const core::Vec2& w, Cell& out) const;
    /// The (possibly off-map) integer cell coordinates of `w` (floor); for ray tracing and clipping.
    /// `w` must be finite.
    void world_to_map_unbounded(const core::Vec2& w, long& mx, long& my) const;
    /// The world coordinates of the centre of cell (mx, my) [m].
    core::Vec2 map_to_world(long mx, long my) const {
        return {origin_.x() + (static_cast<double>(mx) + 0.5) * resolution_,
                origin_.y() + (static_cast<double>(my) + 0.5) * resolution_};
    }
    /// The window of cells overlapping the world box [min, max], clipped to the map (possibly empty).
    CellWindow window_of(const core::Vec2& min, const core::Vec2& max) const;
    /// `w` intersected with the map.
    CellWindow clip(const CellWindow& w) const;

    /// Sets every cell to `value`.
    void fill(std::uint8_t value);
    /// Sets every cell of `window` (clipped to the map) to `value`.
    void fill(const CellWindow& window, std::uint8_t value);

    /// A new map holding a copy of `window` (clipped) of this one, placed at the same world position.
    Costmap2D copy_window(const CellWindow& window) const;

    /// Reallocates to a new geometry, every cell set to `fill`. Same checks as the constructor.
    void resize(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin,
                std::uint8_t fill = cost::free_space);

    /// Moves the map so that its lower-left corner is at `new_origin`, snapped to a whole number of cells
    /// from the current origin (so that world-fixed content stays world-fixed). Cells that stay in view keep
    /// their value; cells that come into view are set to `fill`. Works in place with no allocation, touching
    /// only the overlap; a move of less than one cell does nothing. `new_origin` must be finite.
    /// Returns the shift that was applied in cells (dx, dy).
    std::pair<long, long> shift_origin(const core::Vec2& new_origin, std::uint8_t fill);

private:
    unsigned size_x_ = 0;
    unsigned size_y_ = 0;
    double resolution_ = 1.0;
    core::Vec2 origin_ = core::Vec2::Zero();
    /// Large maps live on huge pages (core/detail/large_page_allocator.hpp): a first touch of a
    /// 4000 x 4000 map costs a few page faults instead of thousands.
    std::vector<std::uint8_t, core::detail::LargePageAllocator<std::uint8_t>> data_;
};

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/costmap2d.hpp"
#endif
