// Inline definitions of emonav/costmap/inflation_layer.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/inflation_layer.hpp"

namespace emonav::costmap {

EMONAV_INLINE InflationLayer::InflationLayer(const InflationParams& params, const core::Footprint& footprint)
    : inflator_(params, footprint.inscribed_radius()) {}

EMONAV_INLINE void InflationLayer::match_size(const Costmap2D& master) {
    master_extent_ = WorldBounds{};
    master_extent_.expand(master.origin().x(), master.origin().y());
    master_extent_.expand(master.origin().x() + master.size_x_m(), master.origin().y() + master.size_y_m());
    need_full_ = true;
}

EMONAV_INLINE void InflationLayer::update_bounds(const UpdateContext& context, WorldBounds& bounds) {
    (void)context;
    if (need_full_) {
        bounds.expand(master_extent_);
        need_full_ = false;
        return;
    }
    if (bounds.empty()) return;
    const double r = inflator_.params().inflation_radius;
    bounds.expand(bounds.min_x - r, bounds.min_y - r);
    bounds.expand(bounds.max_x + r, bounds.max_y + r);
}

EMONAV_INLINE void InflationLayer::update_costs(Costmap2D& master, const CellWindow& window) {
    inflator_.inflate(master, window);
}

EMONAV_INLINE void InflationLayer::set_parameters(const InflationParams& params, const core::Footprint& footprint) {
    inflator_.set_parameters(params, footprint.inscribed_radius());
    need_full_ = true;
}

}  // namespace emonav::costmap
