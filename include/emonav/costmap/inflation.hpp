#pragma once
/// \file
/// costmap_2d's inflation: the cost of a cell as a function of its distance to the nearest lethal cell,
/// computed exactly with a linear-time Euclidean distance transform instead of costmap_2d's bucketed BFS.

#include <cstdint>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/detail/edt.hpp"

namespace emonav::costmap {

/// Parameters of inflation (costmap_2d InflationPlugin.cfg / nav2 inflation_layer).
struct InflationParams {
    double inflation_radius =
        0.55;  ///< [m] cells farther than this from every obstacle keep their cost; costmap_2d default 0.55
    double cost_scaling_factor =
        10.0;  ///< [1/m] decay of the cost beyond the inscribed radius; costmap_2d default 10 (Nav2 bringup 3)
    bool inflate_unknown =
        false;  ///< unknown cells take any inflated cost > 0 (else only >= 253); costmap_2d default false
    bool inflate_around_unknown = false;  ///< unknown cells are inflated like obstacles; nav2 default false

    /// Throws emonav::Error naming the field when inflation_radius is not finite and >= 0 or
    /// cost_scaling_factor is not finite and >= 0.
    void validate() const;
};

/// costmap_2d's InflationLayer::computeCost for a distance `distance` [m] to the nearest obstacle:
/// 254 at distance 0, 253 when distance <= inscribed_radius, else 252 * exp(-cost_scaling_factor *
/// (distance - inscribed_radius)) truncated to an integer.
std::uint8_t inflation_cost(double distance, double inscribed_radius, double cost_scaling_factor);

/// Inflates obstacles of a Costmap2D in place, reusing its scratch buffers (no allocation once warm for
/// a given window size). A cell gets the cost of its distance d (between cell centres) to the nearest
/// lethal cell (and unknown cell with inflate_around_unknown) when d <= inflation_radius (+1e-9 m), combined
/// with the cell's old value as costmap_2d does: an unknown cell takes the cost only when it is >= 253
/// (any cost > 0 with inflate_unknown), any other cell keeps max(old, cost); obstacle cells themselves
/// are left as they are (an unknown cell inflated around stays unknown, unlike nav2 which makes it lethal). Exact:
/// equals the brute-force minimum over all obstacle cells. Time linear in the window (padded by the radius). One thread
/// per instance.
class Inflator {
public:
    /// Throws emonav::Error on invalid params or an inscribed radius that is not finite and >= 0 [m].
    explicit Inflator(const InflationParams& params = {}, double inscribed_radius = 0.0);

    /// Replaces the parameters (same checks as the constructor).
    void set_parameters(const InflationParams& params, double inscribed_radius);
    const InflationParams& params() const { return params_; }
    double inscribed_radius() const { return inscribed_radius_; }

    /// Inflates the cells of `window` (clipped to the map) from the obstacles inside `window` padded by
    /// the inflation radius; cells outside `window` are not written. Throws emonav::Error when the
    /// radius spans more than 4096 cells at the map's resolution.
    void inflate(Costmap2D& map, const CellWindow& window);
    /// Inflates the whole map.
    void inflate(Costmap2D& map) { inflate(map, map.full_window()); }

    /// The number of cells the radius spans at `resolution` [m/cell]: floor(inflation_radius / resolution).
    int cell_radius(double resolution) const;

private:
    void rebuild_table(double resolution);

    InflationParams params_;
    double inscribed_radius_ = 0.0;
    double table_resolution_ = 0.0;    ///< resolution the cost table was built for (0: none)
    std::uint32_t max_d2_ = 0;         ///< largest squared cell distance that is inflated
    unsigned cell_radius_ = 0;         ///< floor(sqrt(max_d2_))
    std::vector<std::uint8_t> costs_;  ///< cost by squared cell distance, 0..max_d2_
    detail::SiteRule sites_{};
    detail::EdtScratch scratch_;
};

/// One-shot inflation of the whole `map` in place (allocates its scratch). Same rules as Inflator.
void inflate(Costmap2D& map, const InflationParams& params, double inscribed_radius);

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/inflation.hpp"
#endif
