#pragma once
/// \file
/// The obstacle layer: marks laser returns as lethal and clears the cells each beam passed through
/// (costmap_2d ObstacleLayer with Bresenham ray tracing), and clears the robot's footprint.

#include <string>
#include <vector>

#include "emonav/core/footprint.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/layer.hpp"

namespace emonav::costmap {

/// One observation source (costmap_2d per-source parameters and defaults; heights do not apply to a
/// planar scan).
struct ObservationSource {
    std::string name = "scan";       ///< for diagnostics (costmap_2d: the source's name)
    double obstacle_range = 2.5;     ///< [m] returns closer than this are marked; costmap_2d default 2.5
    double raytrace_range = 3.0;     ///< [m] beams clear free space up to this; costmap_2d default 3.0
    bool marking = true;             ///< mark returns; costmap_2d default true
    bool clearing = false;           ///< ray-trace free space; costmap_2d default false (laser configs set true)
    bool clear_on_no_return = true;  ///< a beam without a return (NaN, +inf, >= range_max) clears up to
                                     ///< raytrace_range without marking (costmap_2d's inf_is_valid
                                     ///< behaviour for max-range readings)

    /// Throws emonav::Error naming the field unless both ranges are finite and >= 0.
    void validate() const;
};

/// A laser source as laser costmap configurations set it up: marking and clearing.
inline ObservationSource laser_source() {
    ObservationSource s;
    s.clearing = true;
    return s;
}

/// Parameters of the obstacle layer.
struct ObstacleLayerParams {
    std::vector<ObservationSource> sources{laser_source()};  ///< add_scan(.., source) indexes this; at least one
    CombinationMethod combination = CombinationMethod::max;  ///< costmap_2d combination_method default 1 (max)
    bool footprint_clearing_enabled = true;  ///< clear the footprint each update; costmap_2d default true
    bool track_unknown_space = true;         ///< unobserved cells are unknown (else free); costmap_2d inherits
                                             ///< the master's (default false); true keeps a static map's
                                             ///< unknown cells unknown under max (nav2 bringup global setting)

    /// Throws emonav::Error naming the field when there is no source or a source is invalid.
    void validate() const;
};

/// The obstacle layer. Scans are queued by add_scan and applied in the next update_bounds (after the
/// master has rolled), all clearing first, then all marking, then the footprint, as costmap_2d does.
/// Its own grid is cell-aligned with the master and shifted with it. One thread per instance.
class ObstacleLayer : public Layer {
public:
    /// Throws emonav::Error on invalid parameters.
    explicit ObstacleLayer(const ObstacleLayerParams& params = {},
                           const core::Footprint& footprint = core::Footprint::pepper());

    std::string name() const override { return "obstacle"; }
    /// Aligns the layer's grid with the master: shifts it in place when only the origin moved (rolling),
    /// otherwise reallocates it (all cells unknown or free).
    void match_size(const Costmap2D& master) override;
    /// Applies the queued scans to the layer grid and grows `bounds` by every touched cell and by the
    /// footprint at the robot pose.
    void update_bounds(const UpdateContext& context, WorldBounds& bounds) override;
    /// Clears the footprint (if enabled) in the layer, then combines the layer into `window` of the master.
    void update_costs(Costmap2D& master, const CellWindow& window) override;
    /// Forgets every observation (the grid returns to unknown or free).
    void reset() override;

    /// Queues a scan taken at `sensor_pose` (the sensor's pose in the costmap frame) for source
    /// `source`. Individual bad ranges (NaN, inf, negative, out of [range_min, range_max]) are beams
    /// without a return, never an error; a sensor off the map skips clearing but still marks returns that
    /// land on the map. Copies the ranges into a reused buffer (no allocation once warm for a given scan
    /// size). Throws emonav::Error, before changing anything, on a malformed scan header
    /// (LaserScan::validate), a non-finite pose or a source index out of range.
    void add_scan(const core::LaserScan& scan, const core::Pose2& sensor_pose, std::size_t source = 0);
    /// As above, with beams that clear but do not mark: `skip_marking[i]` != 0 for beam i (e.g. the beams
    /// that hit a tracked person, whom the social layer draws instead). `skip_marking` must have one entry
    /// per beam (or be empty: mark every beam); throws emonav::Error otherwise, before changing anything.
    void add_scan(const core::LaserScan& scan, const core::Pose2& sensor_pose, std::size_t source,
                  const std::vector<std::uint8_t>& skip_marking);

    const Costmap2D& grid() const { return grid_; }  ///< the layer's own costs (0, 254 or 255)
    const ObstacleLayerParams& params() const { return params_; }
    std::size_t pending_scans() const { return pending_; }

private:
    struct Observation {
        core::LaserScan scan;
        core::Pose2 pose;
        std::size_t source = 0;
        std::vector<std::uint8_t> skip_marking;  ///< per beam, or empty
    };
    void raytrace(const Observation& o, WorldBounds& bounds);
    void mark(const Observation& o, WorldBounds& bounds);
    void clear_footprint(const core::Pose2& robot);
    std::uint8_t unobserved() const { return params_.track_unknown_space ? cost::unknown : cost::free_space; }

    ObstacleLayerParams params_;
    core::Footprint footprint_;
    Costmap2D grid_;
    std::vector<Observation> observations_;  ///< reused; the first pending_ are queued
    std::vector<std::uint8_t> no_skip_;      ///< stays empty: add_scan without a marking mask
    std::size_t pending_ = 0;
    core::Pose2 footprint_pose_;
    bool footprint_pending_ = false;
};

/// Visits the cells of the Bresenham line from (x0, y0) to (x1, y1), both included, as costmap_2d's
/// raytraceLine does (dominant axis stepping, error term starting at half the dominant length).
/// `visit(x, y)` receives every cell in order; it is the caller's job to check bounds.
template <typename Visit>
void bresenham(long x0, long y0, long x1, long y1, Visit&& visit) {
    const long dx = x1 - x0, dy = y1 - y0;
    const long abs_dx = dx < 0 ? -dx : dx, abs_dy = dy < 0 ? -dy : dy;
    const long step_x = dx < 0 ? -1 : 1, step_y = dy < 0 ? -1 : 1;
    long x = x0, y = y0;
    if (abs_dx >= abs_dy) {
        long error = abs_dx / 2;
        for (long i = 0; i < abs_dx; ++i) {
            visit(x, y);
            x += step_x;
            error += abs_dy;
            if (error >= abs_dx) {
                y += step_y;
                error -= abs_dx;
            }
        }
    } else {
        long error = abs_dy / 2;
        for (long i = 0; i < abs_dy; ++i) {
            visit(x, y);
            y += step_y;
            error += abs_dx;
            if (error >= abs_dy) {
                x += step_x;
                error -= abs_dy;
            }
        }
    }
    visit(x, y);
}

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/obstacle_layer.hpp"
#endif
