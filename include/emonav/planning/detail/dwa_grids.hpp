#pragma once
/// \file
/// Internal grids of the DWA planner, each over a window of the local costmap: a geodesic distance field
/// (chamfer 5-7 metric, Dial's bucket queue) for the path and goal critics, and an exact squared
/// Euclidean distance transform to the nearest obstacle cell for the footprint check. Buffers grow to the
/// largest window seen and are reused, so that steady-state cycles do not allocate.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/detail/edt.hpp"

namespace emonav::planning::detail {

/// Geodesic distance over the free cells of a window (cost below `block_from`), in chamfer units: 5 per
/// orthogonal step and 7 per diagonal step (1 cell = 5 units; error against the Euclidean distance in
/// free space below 2% along the axes and diagonals and at most about 6% in between). Diagonal steps
/// may not cut a blocked corner. Dial's algorithm over 8 circular buckets with lazy deletion, on a grid
/// with a one-cell blocked border (no bounds checks): 4 bytes per cell plus the buckets. Not thread-safe.
class ChamferField {
public:
    /// Distance of a cell that no seed reaches.
    static constexpr std::int32_t kUnreachable = INT32_MAX;
    /// Chamfer units per cell.
    static constexpr int kUnitsPerCell = 5;

    /// Reserves room for windows of up to `cells` cells, so that later reset() calls do not allocate.
    void reserve(std::size_t cells);
    /// Prepares the field over `window` (already clipped to `map`) and marks every cell unreached.
    /// Cells whose cost is >= `block_from` are blocked. Grows buffers only when the window is larger than
    /// any before.
    void reset(const costmap::Costmap2D& map, const costmap::CellWindow& window, std::uint8_t block_from);
    /// Adds a seed (distance 0) at map cell (mx, my). Returns false, adding nothing, when the cell is
    /// outside the window or blocked.
    bool add_seed(int mx, int my);
    /// Number of seeds added since reset().
    int seed_count() const { return seeds_; }
    /// Runs the propagation from the seeds.
    void propagate();
    /// Distance at map cell (mx, my) in chamfer units; kUnreachable outside the window, blocked or unreached.
    std::int32_t at(int mx, int my) const {
        if (!window_.contains(mx, my)) return kUnreachable;
        const std::int32_t d = dist_[local(mx, my)];
        return d == kBlocked ? kUnreachable : d;
    }
    /// The window the field covers.
    const costmap::CellWindow& window() const { return window_; }

private:
    // Index in the bordered grid of map cell (mx, my) inside the window.
    std::size_t local(int mx, int my) const {
        return static_cast<std::size_t>(my - window_.min_y + 1) * static_cast<std::size_t>(stride_) +
               static_cast<std::size_t>(mx - window_.min_x + 1);
    }
    static constexpr std::int32_t kBlocked = -1;  // distance of a blocked cell (below every distance)
    costmap::CellWindow window_;
    std::int32_t stride_ = 0;         // window width + 2
    std::vector<std::int32_t> dist_;  // bordered grid; blocked cells and the border hold kBlocked
    // Circular bucket queue (max edge weight 7 < 8 buckets): bucket d & 7 holds cells queued at distance d.
    std::array<std::vector<std::int32_t>, 8> buckets_;
    std::size_t queued_ = 0;  // entries in all buckets, stale ones included
    int seeds_ = 0;
};

/// Squared Euclidean distance, in cells^2 between cell centres, from every cell of a window to the
/// nearest obstacle cell of the window: the costmap's exact transform (costmap/detail/edt.hpp, Meijster's
/// algorithm in integers), exact for windows below 65535 cells a side. Obstacle cells are those with cost
/// == lethal, and unknown (255) when `unknown_is_obstacle`. Callers make the window large enough that
/// obstacles outside it cannot matter. Not thread-safe.
class ClearanceField {
public:
    /// Squared distance of a cell with no obstacle in the window.
    static constexpr float kFar = 1e18f;
    /// The transform's column cap: its largest, so that no distance inside a window is capped.
    static constexpr unsigned kColumnCap = 65535;

    /// Reserves room for windows of up to `cells` cells (and sides of up to `side` cells).
    void reserve(std::size_t cells, std::size_t side);
    /// Computes the transform over `window` (already clipped to `map`).
    void compute(const costmap::Costmap2D& map, const costmap::CellWindow& window, bool unknown_is_obstacle);
    /// Squared distance [cells^2] at map cell (mx, my); kFar outside the window or without obstacles.
    float at(int mx, int my) const {
        if (!window_.contains(mx, my)) return kFar;
        return d2_[static_cast<std::size_t>(my - window_.min_y) * static_cast<std::size_t>(window_.width()) +
                   static_cast<std::size_t>(mx - window_.min_x)];
    }
    const costmap::CellWindow& window() const { return window_; }

private:
    costmap::CellWindow window_;
    std::vector<float> d2_;
    costmap::detail::EdtScratch scratch_;
};

}  // namespace emonav::planning::detail

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/planning/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/planning/impl/dwa_grids.hpp"
#endif
