// Inline definitions of emonav/costmap/layered_costmap.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/layered_costmap.hpp"

#include "emonav/core/error.hpp"

namespace emonav::costmap {

EMONAV_INLINE WorldBounds extent_of(const Costmap2D& map) {
    WorldBounds b;
    if (map.cell_count() == 0) return b;
    b.expand(map.origin().x(), map.origin().y());
    b.expand(map.origin().x() + map.size_x_m(), map.origin().y() + map.size_y_m());
    return b;
}

EMONAV_INLINE LayeredCostmap::LayeredCostmap(unsigned size_x, unsigned size_y, double resolution,
                                             const core::Vec2& origin, bool rolling_window, std::uint8_t default_value)
    : master_(size_x, size_y, resolution, origin, default_value),
      rolling_(rolling_window),
      default_value_(default_value) {}

EMONAV_INLINE void LayeredCostmap::add_layer(std::shared_ptr<Layer> layer) {
    require(layer != nullptr, "LayeredCostmap", "layer", "null", "must not be null");
    layer->match_size(master_);
    layers_.push_back(std::move(layer));
    first_update_ = true;
}

EMONAV_INLINE std::shared_ptr<Layer> LayeredCostmap::find_layer(const std::string& name) const {
    for (const auto& layer : layers_)
        if (layer->name() == name) return layer;
    return nullptr;
}

EMONAV_INLINE void LayeredCostmap::resize(unsigned size_x, unsigned size_y, double resolution,
                                          const core::Vec2& origin) {
    master_.resize(size_x, size_y, resolution, origin, default_value_);
    for (const auto& layer : layers_) layer->match_size(master_);
    first_update_ = true;
}

EMONAV_INLINE void LayeredCostmap::update(const UpdateContext& context) {
    context.robot.validate("LayeredCostmap::update robot pose");
    WorldBounds bounds;
    if (rolling_) {
        const core::Vec2 half(0.5 * master_.size_x_m(), 0.5 * master_.size_y_m());
        const auto shift = master_.shift_origin(context.robot.position - half, default_value_);
        if (shift.first != 0 || shift.second != 0) {
            for (const auto& layer : layers_) layer->match_size(master_);
            bounds.expand(extent_of(master_));
        }
    }
    if (first_update_) bounds.expand(extent_of(master_));
    first_update_ = false;

    for (const auto& layer : layers_) {
        if (!layer->enabled) continue;
        const WorldBounds before = bounds;
        layer->update_bounds(context, bounds);
        if (!bounds.contains(before)) {
            ++illegal_bounds_changes_;
            bounds.expand(before);
        }
    }
    last_bounds_ = bounds;
    last_window_ = bounds.empty() ? CellWindow{}
                                  : master_.window_of(core::Vec2(bounds.min_x, bounds.min_y),
                                                      core::Vec2(bounds.max_x, bounds.max_y));
    if (last_window_.empty()) return;
    master_.fill(last_window_, default_value_);
    for (const auto& layer : layers_)
        if (layer->enabled) layer->update_costs(master_, last_window_);
}

}  // namespace emonav::costmap
