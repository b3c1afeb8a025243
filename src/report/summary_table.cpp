// Markdown summary table of episode metrics.
#include "emonav/report/summary_table.hpp"

#include <cmath>
#include <cstdio>

namespace emonav::report {
namespace {
std::string num(double v) {
    if (!std::isfinite(v)) return "-";
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}
std::string cell(std::string text) {
    std::string out;
    for (char c : text) {
        if (c == '|') out += "\\|";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out;
}
}  // namespace

std::string summary_table_markdown(const std::vector<metrics::EpisodeMetrics>& episodes) {
    std::string s =
        "| episode | goal | time [s] | path [m] | min dist [m] | collisions | max SII (true) | max SII (fixed) | "
        "t SII>comfort [s] | true-zone entries | psych | phys |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
    for (const metrics::EpisodeMetrics& m : episodes) {
        s += "| " + cell(m.name) + " | " + (m.has_goal ? (m.reached_goal ? "yes" : "no") : "-") + " | " +
             num(m.reached_goal ? m.time_to_goal_s : m.duration_s) + " | " + num(m.path_length_m) + " | " +
             num(m.min_surface_distance_m) + " | " + std::to_string(m.collisions) + " | " + num(m.max_sii_true) +
             " | " + num(m.max_sii_fixed) + " | " + num(m.time_above_comfort_true_s) + " | " +
             std::to_string(m.true_zone.entries) + " | " + (m.psych_violation ? "yes" : "no") + " | " +
             (m.phys_violation ? "yes" : "no") + " |\n";
    }
    return s;
}

}  // namespace emonav::report
