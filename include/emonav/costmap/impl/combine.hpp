// Inline definitions of emonav/costmap/combine.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/combine.hpp"

#include <algorithm>
#include <cstring>

#include "emonav/core/error.hpp"

namespace emonav::costmap {

EMONAV_INLINE void combine_span(std::uint8_t* master, const std::uint8_t* layer, std::size_t count,
                                CombinationMethod method) {
    switch (method) {
        case CombinationMethod::true_overwrite: std::memcpy(master, layer, count); return;
        case CombinationMethod::max:
            for (std::size_t i = 0; i < count; ++i) {
                const std::uint8_t l = layer[i], m = master[i];
                master[i] = l == cost::unknown ? m : ((m == cost::unknown || m < l) ? l : m);
            }
            return;
        default:
            for (std::size_t i = 0; i < count; ++i) master[i] = combine_cell(master[i], layer[i], method);
            return;
    }
}

EMONAV_INLINE void combine(Costmap2D& master, const Costmap2D& layer, const CellWindow& window,
                           CombinationMethod method) {
    if (master.size_x() != layer.size_x() || master.size_y() != layer.size_y())  // per update: no eager message
        throw field_error(
            "combine", "layer size", std::to_string(layer.size_x()) + "x" + std::to_string(layer.size_y()),
            "must equal the master's " + std::to_string(master.size_x()) + "x" + std::to_string(master.size_y()));
    const CellWindow w = master.clip(window);
    for (int y = w.min_y; y < w.max_y; ++y) {
        const std::size_t i = master.index(static_cast<unsigned>(w.min_x), static_cast<unsigned>(y));
        combine_span(master.data() + i, layer.data() + i, static_cast<std::size_t>(w.width()), method);
    }
}

EMONAV_INLINE const char* to_string(CombinationMethod method) {
    switch (method) {
        case CombinationMethod::true_overwrite: return "true_overwrite";
        case CombinationMethod::overwrite: return "overwrite";
        case CombinationMethod::max: return "max";
        case CombinationMethod::max_without_unknown_overwrite: return "max_without_unknown_overwrite";
        case CombinationMethod::addition: return "addition";
    }
    return "max";
}

}  // namespace emonav::costmap
