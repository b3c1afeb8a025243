#pragma once
/// \file
/// An ordered stack of layers over one master grid, updated with costmap_2d's protocol
/// (LayeredCostmap::updateMap), optionally as a rolling window that follows the robot.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/layer.hpp"

namespace emonav::costmap {

/// The master grid and its layers. Each update(): (rolling window only) re-centre the grid on the robot
/// by Costmap2D::shift_origin, which moves the overlap in place and resets only the cells that came into
/// view, then notify the layers through match_size; grow the world bounds through every enabled layer's
/// update_bounds in order (a shift starts them at the whole map); clip them to a cell window; reset that
/// window to the default value; run every enabled layer's update_costs in order on it. Not thread-safe.
class LayeredCostmap {
public:
    /// A master grid of `size_x` x `size_y` cells of `resolution` [m] with its lower-left corner at `origin`
    /// [m], every cell `default_value` (costmap_2d: 255 with track_unknown_space, else 0). With
    /// `rolling_window`, update() keeps the robot at the centre. Throws emonav::Error on a bad geometry.
    LayeredCostmap(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin,
                   bool rolling_window = false, std::uint8_t default_value = cost::free_space);

    /// Appends a layer (after all others) and calls its match_size. Throws emonav::Error on a null layer.
    void add_layer(std::shared_ptr<Layer> layer);
    /// The layers in update order.
    const std::vector<std::shared_ptr<Layer>>& layers() const { return layers_; }
    /// The first layer whose name() is `name`, or null.
    std::shared_ptr<Layer> find_layer(const std::string& name) const;

    /// Runs one update cycle (see the class comment). Throws emonav::Error when the robot pose is not
    /// finite, before anything changes. A layer that shrinks the bounds is counted in
    /// illegal_bounds_changes() and the bounds are grown back (costmap_2d only warns).
    void update(const UpdateContext& context);
    /// update({robot, time}).
    void update(const core::Pose2& robot, double time = 0.0) { update(UpdateContext{robot, time}); }

    /// Changes the master's geometry (all cells reset to the default value) and calls every layer's
    /// match_size. Same checks as the constructor.
    void resize(unsigned size_x, unsigned size_y, double resolution, const core::Vec2& origin);

    const Costmap2D& costmap() const { return master_; }  ///< the combined grid
    bool rolling_window() const { return rolling_; }
    std::uint8_t default_value() const { return default_value_; }
    /// The world bounds and the cell window of the last update (empty before the first).
    const WorldBounds& last_bounds() const { return last_bounds_; }
    const CellWindow& last_window() const { return last_window_; }
    /// How many times a layer shrank the bounds (a layer bug).
    std::size_t illegal_bounds_changes() const { return illegal_bounds_changes_; }

private:
    Costmap2D master_;
    bool rolling_;
    std::uint8_t default_value_;
    std::vector<std::shared_ptr<Layer>> layers_;
    WorldBounds last_bounds_;
    CellWindow last_window_;
    std::size_t illegal_bounds_changes_ = 0;
    bool first_update_ = true;
};

/// The world box covered by `map` [m].
WorldBounds extent_of(const Costmap2D& map);

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/layered_costmap.hpp"
#endif
