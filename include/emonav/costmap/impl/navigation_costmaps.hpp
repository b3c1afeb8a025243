// Inline definitions of emonav/costmap/navigation_costmaps.hpp, which includes this file at its end: not for direct
// use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/navigation_costmaps.hpp"

#include <cmath>

#include "emonav/core/error.hpp"

namespace emonav::costmap {

EMONAV_INLINE void GlobalCostmapParams::validate() const {
    static_layer.validate();
    obstacle_layer.validate();
    inflation.validate();
}

EMONAV_INLINE void LocalCostmapParams::validate() const {
    require(std::isfinite(size_m) && size_m > 0.0, "LocalCostmapParams", "size_m", size_m, "must be finite and > 0");
    for (std::size_t i = 0; i < extra_layers.size(); ++i)
        require(extra_layers[i] != nullptr, "LocalCostmapParams", "extra_layers index", i, "must not be null");
    static_layer.validate();
    obstacle_layer.validate();
    inflation.validate();
}

EMONAV_INLINE NavigationCostmap make_global_costmap(const Costmap2D& static_map, const GlobalCostmapParams& params) {
    params.validate();
    require(static_map.cell_count() > 0, "make_global_costmap", "static_map", "0 cells", "the static map is empty");
    LayeredCostmap layered(static_map.size_x(), static_map.size_y(), static_map.resolution(), static_map.origin(),
                           false, params.track_unknown_space ? cost::unknown : cost::free_space);
    auto s = std::make_shared<StaticLayer>(static_map, params.static_layer);
    auto o = std::make_shared<ObstacleLayer>(params.obstacle_layer, params.footprint);
    auto i = std::make_shared<InflationLayer>(params.inflation, params.footprint);
    layered.add_layer(s);
    layered.add_layer(o);
    layered.add_layer(i);
    return NavigationCostmap(std::move(layered), std::move(s), std::move(o), std::move(i));
}

EMONAV_INLINE NavigationCostmap make_local_costmap(const Costmap2D& static_map, const LocalCostmapParams& params) {
    params.validate();
    require(static_map.cell_count() > 0, "make_local_costmap", "static_map", "0 cells", "the static map is empty");
    const double res = static_map.resolution();
    const double cells = std::max(1.0, std::round(params.size_m / res));
    require(cells * cells <= 2.0e9, "LocalCostmapParams", "size_m", params.size_m, "window has too many cells");
    const auto n = static_cast<unsigned>(cells);
    // Start centred on the static map, on its cell lattice (the static layer needs whole-cell offsets).
    const long cx = static_cast<long>(static_map.size_x() / 2) - static_cast<long>(n / 2);
    const long cy = static_cast<long>(static_map.size_y() / 2) - static_cast<long>(n / 2);
    const core::Vec2 origin = static_map.origin() + core::Vec2(cx * res, cy * res);
    LayeredCostmap layered(n, n, res, origin, true, params.track_unknown_space ? cost::unknown : cost::free_space);
    auto s = std::make_shared<StaticLayer>(static_map, params.static_layer);
    auto o = std::make_shared<ObstacleLayer>(params.obstacle_layer, params.footprint);
    auto i = std::make_shared<InflationLayer>(params.inflation, params.footprint);
    layered.add_layer(s);
    layered.add_layer(o);
    layered.add_layer(i);
    for (const auto& extra : params.extra_layers) layered.add_layer(extra);
    return NavigationCostmap(std::move(layered), std::move(s), std::move(o), std::move(i));
}

}  // namespace emonav::costmap
