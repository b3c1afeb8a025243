#pragma once
/// \file
/// The static layer: a prior map (from a map_server file or an in-memory grid) copied into the master
/// (costmap_2d StaticLayer). In a rolling local costmap it copies the window of the static map under the
/// master; in a global costmap the master usually has the static map's geometry.

#include <string>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/layer.hpp"
#include "emonav/costmap/map_io.hpp"

namespace emonav::costmap {

/// Parameters of the static layer (costmap_2d static_layer.cpp defaults).
struct StaticLayerParams {
    bool use_maximum = false;  ///< combine by max instead of true overwrite; costmap_2d default false

    /// Nothing to check at present; kept for uniformity with the other parameter structs.
    void validate() const {}
    /// The combination method these parameters select.
    CombinationMethod combination() const {
        return use_maximum ? CombinationMethod::max : CombinationMethod::true_overwrite;
    }
};

/// A static map as a layer. The master must have the static map's resolution and a whole-cell offset from
/// its origin (checked in match_size); master cells off the static map read as unknown (255).
/// One thread per instance.
class StaticLayer : public Layer {
public:
    /// Takes a copy of `map` (costs already interpreted, e.g. by load_map). Throws emonav::Error when the
    /// map is empty.
    explicit StaticLayer(Costmap2D map, const StaticLayerParams& params = {});
    /// Loads a map_server map (load_map). Throws emonav::Error as load_map does. Compiled: link emonav::io.
    static StaticLayer from_file(const std::string& yaml_path, const MapInterpretation& interpretation = {},
                                 const StaticLayerParams& params = {});

    std::string name() const override { return "static"; }
    /// Aligns with the master. Throws emonav::Error when the resolutions differ or the origins are not a
    /// whole number of cells apart (to 1e-6 of a cell).
    void match_size(const Costmap2D& master) override;
    /// The whole master after a new map, match_size or a roll; nothing otherwise (the content is static).
    void update_bounds(const UpdateContext& context, WorldBounds& bounds) override;
    /// Writes the static map's cells under `window` into the master by the combination method.
    void update_costs(Costmap2D& master, const CellWindow& window) override;

    /// Replaces the static map; the next update rewrites the whole master. The master alignment is
    /// checked at the next match_size (call LayeredCostmap::resize when the geometry changes).
    void set_map(Costmap2D map);
    const Costmap2D& map() const { return map_; }
    const StaticLayerParams& params() const { return params_; }

private:
    Costmap2D map_;
    StaticLayerParams params_;
    long offset_x_ = 0;  ///< static cell x = master cell x + offset_x_
    long offset_y_ = 0;
    WorldBounds master_extent_;
    bool need_bounds_ = true;
};

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/static_layer.hpp"
#endif
