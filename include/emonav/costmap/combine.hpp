#pragma once
/// \file
/// costmap_2d's CostmapLayer combination functions (updateWithTrueOverwrite, updateWithOverwrite,
/// updateWithMax, nav2's updateWithMaxWithoutUnknownOverwrite, updateWithAddition) on spans of cells.

#include <cstddef>
#include <cstdint>

#include "emonav/costmap/costmap2d.hpp"
#include "emonav/costmap/layer.hpp"

namespace emonav::costmap {

/// Combines one cell of a layer into the master by `method` (costmap_2d rules):
/// true_overwrite: layer; overwrite: layer unless it is unknown; max: skip an unknown layer cell, else
/// the layer when the master is unknown or lower; max_without_unknown_overwrite: as max, but an unknown
/// master cell is never overwritten; addition: skip an unknown layer cell, an unknown master takes the
/// layer, else min(master + layer, 252).
inline std::uint8_t combine_cell(std::uint8_t master, std::uint8_t layer, CombinationMethod method) {
    switch (method) {
        case CombinationMethod::true_overwrite: return layer;
        case CombinationMethod::overwrite: return layer == cost::unknown ? master : layer;
        case CombinationMethod::max:
            if (layer == cost::unknown) return master;
            return (master == cost::unknown || master < layer) ? layer : master;
        case CombinationMethod::max_without_unknown_overwrite:
            if (layer == cost::unknown || master == cost::unknown) return master;
            return master < layer ? layer : master;
        case CombinationMethod::addition: {
            if (layer == cost::unknown) return master;
            if (master == cost::unknown) return layer;
            const unsigned sum = static_cast<unsigned>(master) + layer;
            return sum >= cost::inscribed ? static_cast<std::uint8_t>(cost::inscribed - 1)
                                          : static_cast<std::uint8_t>(sum);
        }
    }
    return master;
}

/// Combines `count` layer cells into `count` master cells.
void combine_span(std::uint8_t* master, const std::uint8_t* layer, std::size_t count, CombinationMethod method);

/// Combines the cells of `window` (clipped to both grids) of `layer` into `master`; the two grids must
/// have the same size (they are cell-aligned, as a layer's own grid is with the master).
/// Throws emonav::Error when the sizes differ.
void combine(Costmap2D& master, const Costmap2D& layer, const CellWindow& window, CombinationMethod method);

/// "true_overwrite", "overwrite", "max", "max_without_unknown_overwrite" or "addition".
const char* to_string(CombinationMethod method);

}  // namespace emonav::costmap

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/costmap/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/costmap/impl/combine.hpp"
#endif
