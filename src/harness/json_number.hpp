#pragma once
// Internal to the harness: numbers for its JSON outputs (metrics.json, the study's summary.json).

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

namespace emonav::sim::detail {

/// A number, or null when it is not finite (no people: no distance; goal not reached: no time), as in
/// `emonav metrics --json`.
inline nlohmann::ordered_json number_or_null(double v) {
    if (!std::isfinite(v)) return nullptr;
    return v;
}

/// As number_or_null, rounded to 6 significant digits (what the study's summary reports), never -0.
inline nlohmann::ordered_json rounded_number_or_null(double v) {
    if (!std::isfinite(v)) return nullptr;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    const double rounded = std::strtod(buf, nullptr);
    return number_or_null(rounded == 0.0 ? 0.0 : rounded);
}

}  // namespace emonav::sim::detail
