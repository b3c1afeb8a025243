#pragma once
/// \file
/// The paper's two costmaps, one call away: global = static + obstacle + inflation over the whole map;
/// local = a rolling window around the robot with static + obstacle + inflation, and a slot for more
/// layers (the social layer) after inflation.

#include <memory>
#include <string>
#include <vector>

#include "emonav/core/footprint.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/inflation_layer.hpp"
#include "emonav/costmap/layered_costmap.hpp"
#include "emonav/costmap/obstacle_layer.hpp"
#include "emonav/costmap/static_layer.hpp"

namespace emonav::costmap {

/// Parameters of make_global_costmap.
struct GlobalCostmapParams {
    core::Footprint footprint = core::Footprint::pepper();  ///< Pepper's 0.30 m circle (see Footprint::pepper)
    StaticLayerParams static_layer;                         ///< costmap_2d defaults (true overwrite)
    ObstacleLayerParams obstacle_layer;  ///< costmap_2d defaults, one marking + clearing laser source
    InflationParams inflation;           ///< costmap_2d defaults (0.55 m, factor 10)
    bool track_unknown_space = true;     ///< master default 255 (else 0); nav2 bringup's global setting

    /// Validates every nested struct; throws emonav::Error naming the field.
    void validate() const;
};

/// Parameters of make_local_costmap.
struct LocalCostmapParams {
    double size_m = 6.0;  ///< [m] side of the square rolling window, rounded to whole cells of the static
                          ///< map's resolution (which the window always uses). 6 m covers the obstacle layer's
                          ///< 3 m ray-trace range in every direction (nav2 bringup uses 3 m, costmap_2d 10 m).
    core::Footprint footprint = core::Footprint::pepper();  ///< Pepper's 0.30 m circle
    StaticLayerParams static_layer;      ///< costmap_2d defaults: the window of the static map is copied in
    ObstacleLayerParams obstacle_layer;  ///< costmap_2d defaults, one marking + clearing laser source
    InflationParams inflation;           ///< costmap_2d defaults (0.55 m, factor 10)
    bool track_unknown_space = false;    ///< master default 255 (else 0); costmap_2d default false
    /// Layers appended after inflation, in order (the social layer goes here); null entries are rejected.
    std::vector<std::shared_ptr<Layer>> extra_layers;

    /// Throws emonav::Error naming the field on a size that is not finite and > 0, a null extra layer, or an
    /// invalid nested struct.
    void validate() const;
};

/// A layered costmap with typed access to its standard layers. Movable, not copyable (layers are shared).
/// Thread safety: not thread-safe; one thread per instance. Separate instances share nothing (no globals),
/// so a global and a local costmap may be updated on two threads at once.
class NavigationCostmap {
public:
    /// Queues a scan for the obstacle layer (ObstacleLayer::add_scan; same exceptions).
    void add_scan(const core::LaserScan& scan, const core::Pose2& sensor_pose, std::size_t source = 0) {
        obstacle_->add_scan(scan, sensor_pose, source);
    }
    /// As above with beams that clear without marking (ObstacleLayer::add_scan with skip_marking).
    void add_scan(const core::LaserScan& scan, const core::Pose2& sensor_pose, std::size_t source,
                  const std::vector<std::uint8_t>& skip_marking) {
        obstacle_->add_scan(scan, sensor_pose, source, skip_marking);
    }
    /// One update cycle at the robot's pose (LayeredCostmap::update; same exceptions).
    void update(const core::Pose2& robot, double time = 0.0) { layered_.update(robot, time); }
    /// Appends a layer after all current ones (e.g. the social layer). Throws on null.
    void add_layer(std::shared_ptr<Layer> layer) { layered_.add_layer(std::move(layer)); }

    const Costmap2D& costmap() const { return layered_.costmap(); }  ///< the combined grid
    LayeredCostmap& layered() { return layered_; }
    const LayeredCostmap& layered() const { return layered_; }
    StaticLayer& static_layer() { return *static_; }
    ObstacleLayer& obstacle_layer() { return *obstacle_; }
    InflationLayer& inflation_layer() { return *inflation_; }
    const StaticLayer& static_layer() const { return *static_; }
    const ObstacleLayer& obstacle_layer() const { return *obstacle_; }
    const InflationLayer& inflation_layer() const { return *inflation_; }
    /// The first layer named `name` ("static", "obstacle", "inflation", "social", ...), or null.
    std::shared_ptr<Layer> find_layer(const std::string& name) const { return layered_.find_layer(name); }

private:
    friend NavigationCostmap make_global_costmap(const Costmap2D&, const GlobalCostmapParams&);
    friend NavigationCostmap make_local_costmap(const Costmap2D&, const LocalCostmapParams&);
    NavigationCostmap(LayeredCostmap layered, std::shared_ptr<StaticLayer> s, std::shared_ptr<ObstacleLayer> o,
                      std::shared_ptr<InflationLayer> i)
        : layered_(std::move(layered)), static_(std::move(s)), obstacle_(std::move(o)), inflation_(std::move(i)) {}

    LayeredCostmap layered_;
    std::shared_ptr<StaticLayer> static_;
    std::shared_ptr<ObstacleLayer> obstacle_;
    std::shared_ptr<InflationLayer> inflation_;
};

/// The global costmap: a master with `static_map`'s geometry, layers static + obstacle + inflation.
/// Throws emonav::Error on invalid parameters or an empty map.
NavigationCostmap make_global_costmap(const Costmap2D& static_map, const GlobalCostmapParams& params = {});

/// The local costmap: a square rolling window of params.size_m at the static map's resolution (initially
/// centred on the static map; each update re-centres it on the robot), layers static (the matching window
/// of `static_map`) + obstacle + inflation + params.extra_layers. Throws emonav::Error on invalid
/// parameters or an empty map.
NavigationCostmap make_local_costmap(const Costmap2D& static_map, const LocalCostmapParams& params = {});

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/navigation_costmaps.hpp"
#endif
