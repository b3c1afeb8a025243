// Inline definitions of emonav/costmap/inflation.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/inflation.hpp"

#include <cmath>

#include "emonav/core/error.hpp"

namespace emonav::costmap {
namespace detail {
inline constexpr double kRadiusSlack = 1e-9;  // [m] so that a distance of exactly k cells counts despite rounding
inline constexpr unsigned kMaxCellRadius = 4096;
}  // namespace detail

EMONAV_INLINE void InflationParams::validate() const {
    require(std::isfinite(inflation_radius) && inflation_radius >= 0.0, "InflationParams", "inflation_radius",
            inflation_radius, "must be finite and >= 0");
    require(std::isfinite(cost_scaling_factor) && cost_scaling_factor >= 0.0, "InflationParams", "cost_scaling_factor",
            cost_scaling_factor, "must be finite and >= 0");
}

EMONAV_INLINE std::uint8_t inflation_cost(double distance, double inscribed_radius, double cost_scaling_factor) {
    if (distance == 0.0) return cost::lethal;
    if (distance <= inscribed_radius) return cost::inscribed;
    const double factor = std::exp(-cost_scaling_factor * (distance - inscribed_radius));
    return static_cast<std::uint8_t>((cost::inscribed - 1) * factor);
}

EMONAV_INLINE Inflator::Inflator(const InflationParams& params, double inscribed_radius) {
    set_parameters(params, inscribed_radius);
}

EMONAV_INLINE void Inflator::set_parameters(const InflationParams& params, double inscribed_radius) {
    params.validate();
    require(std::isfinite(inscribed_radius) && inscribed_radius >= 0.0, "Inflator", "inscribed_radius",
            inscribed_radius, "must be finite and >= 0");
    params_ = params;
    inscribed_radius_ = inscribed_radius;
    table_resolution_ = 0.0;
    sites_ = detail::SiteRule{cost::lethal, params.inflate_around_unknown};
}

EMONAV_INLINE int Inflator::cell_radius(double resolution) const {
    return static_cast<int>(std::floor((params_.inflation_radius + detail::kRadiusSlack) / resolution));
}

EMONAV_INLINE void Inflator::rebuild_table(double resolution) {
    const double limit = params_.inflation_radius + detail::kRadiusSlack;
    const double cells = limit / resolution;
    require(cells <= detail::kMaxCellRadius, "InflationParams", "inflation_radius", params_.inflation_radius,
            "spans more than 4096 cells at resolution " + emonav::detail::to_text(resolution));
    // Largest integer d2 with sqrt(d2) * resolution <= limit.
    auto max_d2 = static_cast<std::uint32_t>(std::floor(cells * cells));
    while (max_d2 > 0 && std::sqrt(static_cast<double>(max_d2)) * resolution > limit) --max_d2;
    while (std::sqrt(static_cast<double>(max_d2 + 1)) * resolution <= limit) ++max_d2;
    max_d2_ = max_d2;
    cell_radius_ = static_cast<unsigned>(std::floor(std::sqrt(static_cast<double>(max_d2))));
    while ((cell_radius_ + 1) * (cell_radius_ + 1) <= max_d2_) ++cell_radius_;
    costs_.resize(max_d2_ + 1);
    for (std::uint32_t d2 = 0; d2 <= max_d2_; ++d2)
        costs_[d2] = inflation_cost(std::sqrt(static_cast<double>(d2)) * resolution, inscribed_radius_,
                                    params_.cost_scaling_factor);
    table_resolution_ = resolution;
}

EMONAV_INLINE void Inflator::inflate(Costmap2D& map, const CellWindow& window) {
    const CellWindow target = map.clip(window);
    if (target.empty()) return;
    if (table_resolution_ != map.resolution()) rebuild_table(map.resolution());
    if (max_d2_ == 0) return;  // the radius is below one cell: no cell but the obstacles themselves is in reach
    const int pad = static_cast<int>(cell_radius_);
    const CellWindow source =
        map.clip({target.min_x - pad, target.min_y - pad, target.max_x + pad, target.max_y + pad});
    const std::uint8_t* table = costs_.data();
    const std::uint32_t max_d2 = max_d2_;
    const bool inflate_unknown = params_.inflate_unknown;
    std::uint8_t* cells = map.data();
    const std::size_t stride = map.size_x();
    const int x_begin = target.min_x - source.min_x, x_end = target.max_x - source.min_x;
    detail::squared_edt_rows(map, sites_, source, target, cell_radius_ + 1, scratch_,
                             [&](int y, const std::uint32_t* d2) {
                                 if (d2 == nullptr) return;
                                 std::uint8_t* row = cells + static_cast<std::size_t>(y) * stride + source.min_x;
                                 for (int x = x_begin; x < x_end; ++x) {
                                     const std::uint32_t d = d2[x];
                                     if (d == 0 || d > max_d2)
                                         continue;  // obstacle cells keep their value (lethal or unknown)
                                     const std::uint8_t c = table[d];
                                     const std::uint8_t old = row[x];
                                     if (old == cost::unknown) {
                                         if (inflate_unknown ? c > cost::free_space : c >= cost::inscribed) row[x] = c;
                                     } else if (c > old) {
                                         row[x] = c;
                                     }
                                 }
                             });
}

EMONAV_INLINE void inflate(Costmap2D& map, const InflationParams& params, double inscribed_radius) {
    Inflator(params, inscribed_radius).inflate(map);
}

}  // namespace emonav::costmap
