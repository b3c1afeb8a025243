// Inline definitions of emonav/costmap/static_layer.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/static_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "emonav/core/error.hpp"
#include "emonav/costmap/combine.hpp"
#include "emonav/costmap/layered_costmap.hpp"

namespace emonav::costmap {

EMONAV_INLINE StaticLayer::StaticLayer(Costmap2D map, const StaticLayerParams& params)
    : map_(std::move(map)), params_(params) {
    params_.validate();
    require(map_.cell_count() > 0, "StaticLayer", "map", "0 cells", "the static map is empty");
}

EMONAV_INLINE void StaticLayer::set_map(Costmap2D map) {
    require(map.cell_count() > 0, "StaticLayer", "map", "0 cells", "the static map is empty");
    map_ = std::move(map);
    need_bounds_ = true;
}

EMONAV_INLINE void StaticLayer::match_size(const Costmap2D& master) {
    // match_size runs on every roll of a local costmap: build the message only on failure.
    if (!(std::abs(master.resolution() - map_.resolution()) <= 1e-9 * map_.resolution()))
        throw field_error("StaticLayer", "master resolution", master.resolution(),
                          "must equal the static map's resolution " + emonav::detail::to_text(map_.resolution()));
    const double fx = (master.origin().x() - map_.origin().x()) / map_.resolution();
    const double fy = (master.origin().y() - map_.origin().y()) / map_.resolution();
    require(std::abs(fx - std::round(fx)) <= 1e-6 && std::abs(fy - std::round(fy)) <= 1e-6, "StaticLayer",
            "master origin", master.origin().transpose(),
            "must lie a whole number of cells from the static map's origin");
    offset_x_ = std::lround(fx);
    offset_y_ = std::lround(fy);
    master_extent_ = extent_of(master);
    need_bounds_ = true;
}

EMONAV_INLINE void StaticLayer::update_bounds(const UpdateContext& context, WorldBounds& bounds) {
    (void)context;
    if (!need_bounds_) return;
    bounds.expand(master_extent_);
    need_bounds_ = false;
}

EMONAV_INLINE void StaticLayer::update_costs(Costmap2D& master, const CellWindow& window) {
    const CellWindow w = master.clip(window);
    if (w.empty()) return;
    const CombinationMethod method = params_.combination();
    const long sx = map_.size_x(), sy = map_.size_y();
    // The window's columns that lie on the static map.
    const long on_x0 = std::clamp<long>(-offset_x_, w.min_x, w.max_x);
    const long on_x1 = std::clamp<long>(sx - offset_x_, w.min_x, w.max_x);
    for (int y = w.min_y; y < w.max_y; ++y) {
        std::uint8_t* row = master.data() + master.index(0, static_cast<unsigned>(y));
        const long static_y = y + offset_y_;
        const bool row_on = static_y >= 0 && static_y < sy && on_x0 < on_x1;
        if (!row_on) {
            // Off the static map the layer is unknown: only a true overwrite writes it.
            if (method == CombinationMethod::true_overwrite)
                std::memset(row + w.min_x, cost::unknown, static_cast<std::size_t>(w.width()));
            continue;
        }
        if (method == CombinationMethod::true_overwrite) {
            std::memset(row + w.min_x, cost::unknown, static_cast<std::size_t>(on_x0 - w.min_x));
            std::memset(row + on_x1, cost::unknown, static_cast<std::size_t>(w.max_x - on_x1));
        }
        const std::uint8_t* src = map_.data() + static_cast<std::size_t>(static_y) * map_.size_x() +
                                  static_cast<std::size_t>(on_x0 + offset_x_);
        combine_span(row + on_x0, src, static_cast<std::size_t>(on_x1 - on_x0), method);
    }
}

}  // namespace emonav::costmap
