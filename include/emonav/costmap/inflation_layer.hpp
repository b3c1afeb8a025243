#pragma once
/// \file
/// The inflation layer: inflates the lethal cells of the master grid (costmap_2d InflationLayer). It writes
/// into the master directly, so it comes after the layers that mark obstacles.

#include <string>

#include "emonav/core/footprint.hpp"
#include "emonav/costmap/inflation.hpp"
#include "emonav/costmap/layer.hpp"

namespace emonav::costmap {

/// costmap_2d's inflation layer over an exact distance transform (see Inflator). Its combination with
/// the master is costmap_2d's own (max, with the unknown rule of Inflator). The inscribed radius is the
/// footprint's (a circle's radius; a polygon's smallest centre-to-edge distance). One thread per instance.
class InflationLayer : public Layer {
public:
    /// Throws emonav::Error on invalid parameters.
    explicit InflationLayer(const InflationParams& params = {},
                            const core::Footprint& footprint = core::Footprint::pepper());

    std::string name() const override { return "inflation"; }
    /// Remembers the master's extent and asks for a full re-inflation on the next update.
    void match_size(const Costmap2D& master) override;
    /// The whole map on the first update after match_size or a parameter change; afterwards the incoming
    /// box grown by inflation_radius on every side (an empty box stays empty).
    void update_bounds(const UpdateContext& context, WorldBounds& bounds) override;
    /// Inflates `window` of the master from the lethal cells within inflation_radius of it.
    void update_costs(Costmap2D& master, const CellWindow& window) override;

    /// Replaces the parameters (and the inscribed radius, from `footprint`); the next update re-inflates
    /// the whole map. Throws emonav::Error on invalid parameters.
    void set_parameters(const InflationParams& params, const core::Footprint& footprint);
    const InflationParams& params() const { return inflator_.params(); }
    double inscribed_radius() const { return inflator_.inscribed_radius(); }  ///< [m]

private:
    Inflator inflator_;
    WorldBounds master_extent_;
    bool need_full_ = true;
};

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/inflation_layer.hpp"
#endif
