// Inline definitions of emonav/costmap/obstacle_layer.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/error.hpp"
#include "emonav/costmap/combine.hpp"

namespace emonav::costmap {

EMONAV_INLINE void ObservationSource::validate() const {
    const std::string where = "ObservationSource '" + name + "'";
    require(std::isfinite(obstacle_range) && obstacle_range >= 0.0, where, "obstacle_range", obstacle_range,
            "must be finite and >= 0");
    require(std::isfinite(raytrace_range) && raytrace_range >= 0.0, where, "raytrace_range", raytrace_range,
            "must be finite and >= 0");
}

EMONAV_INLINE void ObstacleLayerParams::validate() const {
    require(!sources.empty(), "ObstacleLayerParams", "sources.size()", sources.size(), "needs at least one source");
    for (const ObservationSource& s : sources) s.validate();
}

EMONAV_INLINE ObstacleLayer::ObstacleLayer(const ObstacleLayerParams& params, const core::Footprint& footprint)
    : params_(params), footprint_(footprint) {
    params_.validate();
}

EMONAV_INLINE void ObstacleLayer::match_size(const Costmap2D& master) {
    if (grid_.size_x() == master.size_x() && grid_.size_y() == master.size_y() && grid_.cell_count() > 0 &&
        grid_.resolution() == master.resolution()) {
        const double fx = (master.origin().x() - grid_.origin().x()) / grid_.resolution();
        const double fy = (master.origin().y() - grid_.origin().y()) / grid_.resolution();
        if (std::abs(fx - std::round(fx)) <= 1e-6 && std::abs(fy - std::round(fy)) <= 1e-6) {
            grid_.shift_origin(master.origin(), unobserved());  // rolling: keep world-fixed observations
            return;
        }
    }
    grid_.resize(master.size_x(), master.size_y(), master.resolution(), master.origin(), unobserved());
}

EMONAV_INLINE void ObstacleLayer::reset() {
    grid_.fill(unobserved());
    pending_ = 0;
}

EMONAV_INLINE void ObstacleLayer::add_scan(const core::LaserScan& scan, const core::Pose2& sensor_pose,
                                           std::size_t source) {
    add_scan(scan, sensor_pose, source, no_skip_);
}

EMONAV_INLINE void ObstacleLayer::add_scan(const core::LaserScan& scan, const core::Pose2& sensor_pose,
                                           std::size_t source, const std::vector<std::uint8_t>& skip_marking) {
    if (!skip_marking.empty() && skip_marking.size() != scan.ranges.size())
        throw field_error("ObstacleLayer::add_scan", "skip_marking.size()", skip_marking.size(),
                          "must be 0 or the number of beams " + std::to_string(scan.ranges.size()));
    scan.validate("ObstacleLayer::add_scan scan");
    sensor_pose.validate("ObstacleLayer::add_scan sensor_pose");
    if (source >= params_.sources.size())  // the message is built only on failure (add_scan runs per scan)
        throw field_error("ObstacleLayer::add_scan", "source", source,
                          "must be below the number of sources " + std::to_string(params_.sources.size()));
    if (pending_ == observations_.size()) observations_.emplace_back();
    Observation& o = observations_[pending_];
    o.scan = scan;  // reuses the buffers' capacity
    o.pose = sensor_pose;
    o.source = source;
    o.skip_marking.assign(skip_marking.begin(), skip_marking.end());
    ++pending_;
}

namespace detail {

/// Shortens the segment origin -> end so that it stays inside [lo, hi] (origin must be inside).
EMONAV_INLINE core::Vec2 clip_to_box(const core::Vec2& origin, const core::Vec2& end, const core::Vec2& lo,
                                     const core::Vec2& hi) {
    double t = 1.0;
    const core::Vec2 d = end - origin;
    for (int axis = 0; axis < 2; ++axis) {
        if (end[axis] < lo[axis] && d[axis] != 0.0) t = std::min(t, (lo[axis] - origin[axis]) / d[axis]);
        if (end[axis] > hi[axis] && d[axis] != 0.0) t = std::min(t, (hi[axis] - origin[axis]) / d[axis]);
    }
    return origin + std::max(t, 0.0) * d;
}

}  // namespace detail

EMONAV_INLINE void ObstacleLayer::raytrace(const Observation& o, WorldBounds& bounds) {
    const ObservationSource& source = params_.sources[o.source];
    const core::Vec2 origin = o.pose.position;
    Cell origin_cell;
    if (!grid_.world_to_map(origin, origin_cell)) return;  // sensor off the map: no clearing (costmap_2d)
    bounds.expand(origin.x(), origin.y());
    const core::LaserScan& scan = o.scan;
    const core::Vec2 lo = grid_.origin();
    const core::Vec2 hi = grid_.origin() + core::Vec2(grid_.size_x_m() - 1e-3, grid_.size_y_m() - 1e-3);
    const double no_return_length = std::min(source.raytrace_range, scan.range_max);
    const double first = o.pose.yaw + scan.angle_min;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double r = scan.ranges[i];
        double length;
        if (std::isfinite(r) && r >= scan.range_min && r < scan.range_max) {
            length = std::min(r, source.raytrace_range);
        } else if (std::isnan(r) || r >= scan.range_max) {  // NaN, +inf or max range: no return
            if (!source.clear_on_no_return) continue;
            length = no_return_length;
        } else {
            continue;  // negative, -inf or below range_min: not a usable beam
        }
        const double a = first + scan.angle_increment * static_cast<double>(i);
        const core::Vec2 end =
            detail::clip_to_box(origin, origin + length * core::Vec2(std::cos(a), std::sin(a)), lo, hi);
        long x1, y1;
        grid_.world_to_map_unbounded(end, x1, y1);
        // The end is clipped to the grid; clamping its cell too (against rounding) puts both ends on the
        // grid, and every Bresenham cell lies within the ends' bounding box: no per-cell bounds check.
        x1 = std::clamp(x1, 0L, static_cast<long>(grid_.size_x()) - 1);
        y1 = std::clamp(y1, 0L, static_cast<long>(grid_.size_y()) - 1);
        std::uint8_t* cells = grid_.data();
        const long sx = grid_.size_x();
        bresenham(origin_cell.x, origin_cell.y, x1, y1, [&](long x, long y) { cells[y * sx + x] = cost::free_space; });
        bounds.expand(end.x(), end.y());
    }
}

EMONAV_INLINE void ObstacleLayer::mark(const Observation& o, WorldBounds& bounds) {
    const ObservationSource& source = params_.sources[o.source];
    const core::LaserScan& scan = o.scan;
    const double first = o.pose.yaw + scan.angle_min;
    const bool skipping = !o.skip_marking.empty();
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double r = scan.ranges[i];
        if (!(std::isfinite(r) && r >= scan.range_min && r < scan.range_max)) continue;
        if (r >= source.obstacle_range) continue;
        if (skipping && o.skip_marking[i]) continue;
        const double a = first + scan.angle_increment * static_cast<double>(i);
        const core::Vec2 p = o.pose.position + r * core::Vec2(std::cos(a), std::sin(a));
        Cell c;
        if (!grid_.world_to_map(p, c)) continue;
        grid_.set_cost(c.x, c.y, cost::lethal);
        bounds.expand(p.x(), p.y());
    }
}

EMONAV_INLINE void ObstacleLayer::update_bounds(const UpdateContext& context, WorldBounds& bounds) {
    for (std::size_t k = 0; k < pending_; ++k)
        if (params_.sources[observations_[k].source].clearing) raytrace(observations_[k], bounds);
    for (std::size_t k = 0; k < pending_; ++k)
        if (params_.sources[observations_[k].source].marking) mark(observations_[k], bounds);
    pending_ = 0;
    if (params_.footprint_clearing_enabled) {
        footprint_pose_ = context.robot;
        footprint_pending_ = true;
        bounds.expand(context.robot.position, footprint_.circumscribed_radius());
    }
}

EMONAV_INLINE void ObstacleLayer::clear_footprint(const core::Pose2& robot) {
    const double r = footprint_.circumscribed_radius();
    const CellWindow w = grid_.window_of(robot.position - core::Vec2(r, r), robot.position + core::Vec2(r, r));
    for (int y = w.min_y; y < w.max_y; ++y)
        for (int x = w.min_x; x < w.max_x; ++x)
            if (footprint_.contains(robot.to_local(grid_.map_to_world(x, y))))
                grid_.set_cost(static_cast<unsigned>(x), static_cast<unsigned>(y), cost::free_space);
}

EMONAV_INLINE void ObstacleLayer::update_costs(Costmap2D& master, const CellWindow& window) {
    if (footprint_pending_) {
        clear_footprint(footprint_pose_);
        footprint_pending_ = false;
    }
    combine(master, grid_, window, params_.combination);
}

}  // namespace emonav::costmap
