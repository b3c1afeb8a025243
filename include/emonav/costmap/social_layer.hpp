#pragma once
/// \file
/// The social layer: each person's personal zone (radius from the proxemics policy) as a not-traversable
/// core, surrounded by the Gaussian of ROS social_navigation_layers' ProxemicLayer, stretched forward with
/// the person's speed. Formulas and sources: docs/proxemics.md.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/layer.hpp"
#include "emonav/proxemics/person.hpp"
#include "emonav/proxemics/policy.hpp"

namespace emonav::costmap {

/// Parameters of SocialLayer. The Gaussian defaults are the dynamic-reconfigure defaults of ROS 1
/// social_navigation_layers' ProxemicLayer (cfg/ProxemicLayer.cfg): with use_personal_zone = false the layer
/// writes exactly that layer's costs (a standing person then reaches the cutoff at 1.010 m).
struct SocialLayerParams {
    /// [cost] peak of the Gaussian, in (0, 252] so that people are never lethal; ROS default 77.
    double amplitude = 77.0;
    /// [cost] costs below this are not written, in (0, amplitude); ROS default 10.
    double cutoff = 10.0;
    /// [m^2] variance of the Gaussian (a variance, not a standard deviation), > 0; ROS default 0.25.
    double covariance = 0.25;
    /// [s/m] velocity factor: ahead of a person walking at speed v the variance along the heading is
    /// covariance * (1 + v * factor); >= 0; ROS default 5.
    double factor = 5.0;
    /// [s] a person not refreshed by set_people for longer than this is dropped; >= 0; ROS default 0.75.
    double keep_time = 0.75;
    /// [m/s] speeds at or below this count as standing (no front lobe), >= 0; default 0 as in ROS 1
    /// (nav2_social_costmap_plugin uses 0.1 to ignore tracker jitter).
    double still_speed = 0.0;
    /// true: cells whose centre lies within the personal radius get zone_cost and the Gaussian starts at
    /// the zone's edge (the paper's adaptive zone). false: no zone, the Gaussian starts at the person's
    /// centre (the ROS ProxemicLayer exactly).
    bool use_personal_zone = true;
    /// [cost] cost inside the personal zone, in [253, 254]; default INSCRIBED (253): planners treat the cell
    /// as not traversable for the robot's centre, yet a person is never a lethal obstacle.
    int zone_cost = cost::inscribed;
    /// false (ROS): cells of the master that are NO_INFORMATION (255) stay so. true: people overwrite them.
    bool overwrite_unknown = false;

    /// Throws emonav::Error naming "SocialLayerParams", the field and its value when a value is outside the
    /// ranges above or not finite.
    void validate() const;

    /// [m] distance from a standing person's zone edge (its centre when use_personal_zone is false) at which
    /// the cost falls to the cutoff: sqrt(-2 covariance ln(cutoff / amplitude)); 1.010 m at the ROS
    /// defaults (social_navigation_layers' get_radius).
    double standing_reach() const;
    /// [m] the same reach straight ahead of a person walking at `speed` [m/s]:
    /// sqrt(-2 covariance (1 + speed factor) ln(cutoff / amplitude)).
    double front_reach(double speed) const;
};

/// Parses a YAML mapping with any of the SocialLayerParams fields as keys, e.g.
///     {amplitude: 77, cutoff: 10, covariance: 0.25, factor: 5, keep_time: 0.75, still_speed: 0,
///      use_personal_zone: true, zone_cost: 253, overwrite_unknown: false}
/// Missing keys keep their defaults; the result is validated. Throws emonav::Error naming `where` and the key
/// on malformed YAML, an unknown key, a value of the wrong type, or a value validate() rejects. Compiled:
/// link emonav::io.
SocialLayerParams social_layer_params_from_yaml(std::string_view yaml_text, std::string_view where = "social_layer");

/// A Layer that writes people into the master grid with max combination (costmap_2d updateWithMax; cells
/// that are NO_INFORMATION stay so unless overwrite_unknown). Usable in local (rolling) and global costmaps:
/// people are kept in world coordinates and drawn on whatever grid update_costs is given.
///
/// Per person with personal radius r (from the policy), centre p, heading h and speed v, for a cell centre
/// c at distance d = |c - p| in direction (mx, my) of the person's frame (x along the heading):
///   d <= r                      -> zone_cost
///   otherwise, with e = d - r:     a = amplitude * exp(-(e/d)^2 (mx^2 / (2 varx) + my^2 / (2 vary)))
///                                  varx = covariance (1 + v factor) if mx > 0 else covariance,
///                                  vary = covariance; written as floor(a) when a >= cutoff.
/// With r = 0 this is social_navigation_layers' gaussian() exactly; with r > 0 the same Gaussian is moved
/// outward radially by r. Not thread-safe; one thread per instance. No allocation per cycle once the number
/// of people has been seen (buffers only grow).
class SocialLayer final : public Layer {
public:
    /// Throws emonav::Error (from params.validate()) on invalid parameters.
    explicit SocialLayer(const SocialLayerParams& params = {});

    std::string name() const override { return "social"; }
    /// Always CombinationMethod::max.
    CombinationMethod combination() const { return CombinationMethod::max; }
    const SocialLayerParams& params() const { return params_; }

    /// Takes this cycle's people (map frame) and their personal radii from `policy`, stamped with `time`
    /// [s]. People with an id >= 0 replace the entry with the same id (or are added); entries with an id
    /// not in `people` stay until they are older than keep_time, bridging short tracking gaps. People with
    /// id < 0 are anonymous: all anonymous entries are replaced by this call's anonymous people.
    /// Throws emonav::Error (Person::validate: NaN position or velocity, confidence outside [0, 1]; a
    /// non-finite time) before changing anything.
    void set_people(const std::vector<proxemics::Person>& people, const proxemics::ProxemicsPolicy& policy,
                    double time);
    /// As above with each person's zone radius [m] given (`radii[i]` for `people[i]`, finite and >= 0)
    /// instead of a policy, e.g. a navigator's zones after a deliberate shrink. Throws emonav::Error when
    /// the sizes differ or a radius is invalid, before changing anything.
    void set_people(const std::vector<proxemics::Person>& people, const std::vector<double>& radii, double time);

    /// Drops entries older than keep_time at context.time, then grows `bounds` by the area of every live
    /// person (cost >= cutoff or in the zone) and by last cycle's area, so that vacated cells are cleared.
    void update_bounds(const UpdateContext& context, WorldBounds& bounds) override;

    /// Writes the people drawn by the last update_bounds into `master` inside `window` (max combination).
    void update_costs(Costmap2D& master, const CellWindow& window) override;

    /// Forgets every person and the previous area.
    void reset() override;

    /// Live entries (after the last set_people / update_bounds).
    std::size_t size() const { return entries_.size(); }
    /// The personal radius [m] of the live entry with `id`, or a negative value when there is none.
    double radius_of(int id) const;

    /// The cost this layer gives a cell centred at `point` [m] (map frame) over free space: the max over
    /// live entries, 0 when below the cutoff everywhere. For tests and critics; O(people).
    std::uint8_t cost_at(const core::Vec2& point) const;

private:
    struct Entry {
        int id = -1;
        core::Vec2 position = core::Vec2::Zero();
        double cos_h = 1.0;  ///< heading as cos, sin
        double sin_h = 0.0;
        double radius = 0.0;         ///< zone radius drawn [m] (0 when use_personal_zone is false)
        double inv2var_front = 0.0;  ///< 1 / (2 varx) ahead
        bool radial = true;          ///< no front lobe: costs depend on distance only
        double stamp = 0.0;
        WorldBounds box;  ///< world box of every cell this entry writes
    };

    void prepare(Entry& e, const proxemics::Person& p, double radius, double time) const;
    /// Replaces the entries from `people` with the radii in scratch_radii_ (validated already).
    void apply_people(const std::vector<proxemics::Person>& people, double time);
    std::uint8_t entry_cost(const Entry& e, double dx, double dy) const;
    /// Writes the zone (cells whose centre lies within the radius) of `e`; update_costs draws every zone
    /// before any Gaussian.
    void draw_zone(const Entry& e, Costmap2D& master, const CellWindow& w) const;
    /// Whether a Gaussian can no longer change `cell`: it holds at least the Gaussian's peak value, or it is
    /// NO_INFORMATION and stays so.
    bool saturated(std::uint8_t cell) const {
        return cell == cost::unknown ? !params_.overwrite_unknown : cell >= level_value_[0];
    }
    void draw_radial(const Entry& e, Costmap2D& master, const CellWindow& w) const;
    void draw_general(const Entry& e, int slot, Costmap2D& master, const CellWindow& w) const;
    /// The slot of a radial lookup table for `radius`, built on demand; -1 when none is free this cycle or
    /// the table cannot be exact (then draw_radial is used).
    int table_for(double radius);
    void build_table(int slot, double radius);
    void draw_table(const Entry& e, int slot, Costmap2D& master, const CellWindow& w) const;
    /// Index into levels_ for the Gaussian exponent q in [0, q_max_].
    int level_of(double q) const;

    SocialLayerParams params_;
    double inv2var_ = 0.0;  ///< 1 / (2 covariance)
    double q_max_ = 0.0;    ///< ln(amplitude / cutoff)
    // Cost levels of the Gaussian, highest first: a cell with exponent q gets level_value_[j] for the first
    // j with q <= level_q_[j] (q beyond the last bound: not written).
    std::array<std::uint8_t, 256> level_value_{};
    std::array<double, 256> level_q_{};
    std::array<double, 256> level_e_{};  ///< sqrt(2 covariance level_q_): the same bounds on e for radial use
    int level_count_ = 0;
    static constexpr int kLutBins = 1024;
    std::array<std::uint8_t, kLutBins + 1> lut_{};  ///< first level index for q at each bin's lower edge

    static constexpr std::size_t kBoundarySamples = 128;
    std::array<double, kBoundarySamples> ray_cos_{};  ///< unit rays for bounding a front lobe
    std::array<double, kBoundarySamples> ray_sin_{};

    // Radial lookup tables, one per distinct zone radius (cached across cycles): the cost of a standing
    // person as a function of the squared distance d2, on kTableBins bins of [0, reach^2]; within bin i the
    // cost is table_lo_ up to table_thr_ and table_hi_ beyond it (exact: at most one level bound per bin).
    static constexpr int kTableSlots = 8;
    static constexpr int kTableBins = 4096;
    struct TableSlot {
        double radius = -1.0;
        double max_d2 = 0.0;
        double inv_bin = 0.0;
        std::uint64_t used = 0;  ///< update_costs cycle that last used this slot
        bool exact = false;
    };
    std::array<TableSlot, kTableSlots> tables_{};
    struct Miss {
        double radius = -1.0;
        std::uint64_t cycle = 0;
    };
    std::array<Miss, 2 * kTableSlots> misses_{};  ///< radii recently drawn without a table
    std::vector<double> table_thr_;
    std::vector<std::uint8_t> table_lo_;
    std::vector<std::uint8_t> table_hi_;
    std::uint64_t cycle_ = 0;

    std::vector<Entry> entries_;
    std::vector<double> scratch_radii_;
    WorldBounds previous_;
};

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/social_layer.hpp"
#endif
