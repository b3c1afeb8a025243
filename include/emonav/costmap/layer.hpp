#pragma once
/// \file
/// The layer protocol of costmap_2d / nav2: each cycle every layer first grows the dirty box
/// (update_bounds), then writes its costs into the master grid inside that box (update_costs). How a
/// layer combines its costs with the master's is its own choice (a CombinationMethod member where it is
/// configurable, as ObstacleLayer::combination; combine.hpp applies one).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"

namespace emonav::costmap {

/// How a layer's costs are written into the master grid (costmap_2d's CostmapLayer helpers).
enum class CombinationMethod {
    true_overwrite,                 ///< master = layer, every cell of the window (updateWithTrueOverwrite)
    overwrite,                      ///< master = layer where layer != unknown (updateWithOverwrite)
    max,                            ///< master = max(master, layer), unknown in master is replaced (updateWithMax)
    max_without_unknown_overwrite,  ///< like max, but a known layer cell never replaced by unknown
    addition,                       ///< master = min(master + layer, 252) for known cells (updateWithAddition)
};

/// An axis-aligned box in world coordinates [m] that only grows. Starts empty.
struct WorldBounds {
    double min_x = std::numeric_limits<double>::infinity();
    double min_y = std::numeric_limits<double>::infinity();
    double max_x = -std::numeric_limits<double>::infinity();
    double max_y = -std::numeric_limits<double>::infinity();

    bool empty() const { return !(min_x <= max_x && min_y <= max_y); }
    /// Grows the box to contain (x, y); non-finite points are ignored.
    void expand(double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        min_x = std::min(min_x, x);
        min_y = std::min(min_y, y);
        max_x = std::max(max_x, x);
        max_y = std::max(max_y, y);
    }
    /// Grows the box to contain a disc of `radius` [m] around `p`.
    void expand(const core::Vec2& p, double radius = 0.0) {
        expand(p.x() - radius, p.y() - radius);
        expand(p.x() + radius, p.y() + radius);
    }
    void expand(const WorldBounds& o) {
        if (o.empty()) return;
        expand(o.min_x, o.min_y);
        expand(o.max_x, o.max_y);
    }
    /// True when `o` lies inside this box.
    bool contains(const WorldBounds& o) const {
        return o.empty() || (min_x <= o.min_x && min_y <= o.min_y && max_x >= o.max_x && max_y >= o.max_y);
    }
};

/// What every layer sees when the layered costmap updates.
struct UpdateContext {
    core::Pose2 robot;  ///< robot pose in the costmap's frame
    double time = 0.0;  ///< [s], the caller's clock, non-decreasing
};

/// A costmap layer. Implementations own their inputs (a static map, scans, people) through their own
/// setters; the layered costmap only drives the protocol below, once per cycle, in layer order.
/// One thread per instance.
class Layer {
public:
    virtual ~Layer() = default;

    /// A short name for diagnostics ("static", "obstacle", "inflation", "social").
    virtual std::string name() const = 0;

    /// Called when the master grid is created, resized or rolls: the layer aligns its own storage.
    virtual void match_size(const Costmap2D& master) { (void)master; }

    /// Grows `bounds` (world frame) by the area this layer wants to change this cycle. Must never shrink
    /// it. May also grow it by what a later layer needs (inflation pads by its radius).
    virtual void update_bounds(const UpdateContext& context, WorldBounds& bounds) = 0;

    /// Writes this layer's costs into `master` inside `window` (already clipped to the master), combined
    /// as the layer documents. Must not touch cells outside `window`.
    virtual void update_costs(Costmap2D& master, const CellWindow& window) = 0;

    /// Drops all state that came from sensors (the obstacle and social layers); static content stays.
    virtual void reset() {}

    bool enabled = true;  ///< disabled layers are skipped by the layered costmap
};

}  // namespace emonav::costmap
