// What a study leaves behind: episodes.csv, summary.json, summary.md and the two figures.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "emonav/report/figures.hpp"
#include "emonav_harness/study_analysis.hpp"

namespace emonav::sim {

namespace {

// Fixed-point text; "nan" / "inf" for non-finite values in the CSV.
std::string fixed(double v, int decimals) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);  // "-0.000" -> "0.000"
    return s;
}

// A JSON number; null when not finite.
std::string jnum(double v, int decimals = 6) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", decimals, v);
    std::string s = buf;
    if (s == "-0") s = "0";
    return s;
}

std::string jstr(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string condition_json(const StudyCondition& c) {
    return "\"condition\": " + jstr(to_string(c.kind)) + ", \"accuracy\": " + jnum(c.accuracy) + ", \"label\": " +
           jstr(c.label());
}

std::string cell_json(const StudyCell& c) {
    std::ostringstream os;
    os << "{" << condition_json(c.condition) << ", \"episodes\": " << c.episodes
       << ", \"violation_rate\": " << jnum(c.violation_rate) << ", \"phys_violation_rate\": " << jnum(c.phys_violation_rate)
       << ", \"collision_rate\": " << jnum(c.collision_rate) << ", \"mean_collisions\": " << jnum(c.mean_collisions)
       << ", \"goal_rate\": " << jnum(c.goal_rate) << ", \"path_length_m\": " << jnum(c.path_length_m)
       << ", \"time_s\": " << jnum(c.time_s) << ", \"mean_max_sii\": " << jnum(c.max_sii) << "}";
    return os.str();
}

std::string comparison_json(const StudyComparison& c) {
    std::ostringstream os;
    os << "{" << condition_json(c.condition) << ", \"minus\": \"blind\", \"pairs\": " << c.pairs
       << ", \"violation_diff\": " << jnum(c.violation_diff) << ", \"violation_diff_ci95\": [" << jnum(c.violation_lo)
       << ", " << jnum(c.violation_hi) << "], \"only_condition_violated\": " << c.only_condition
       << ", \"only_blind_violated\": " << c.only_blind << ", \"violation_p_mcnemar\": " << jnum(c.violation_p)
       << ", \"path_pairs\": " << c.path_pairs << ", \"path_diff_m\": " << jnum(c.path_diff_m) << ", \"path_diff_ci95\": ["
       << jnum(c.path_lo) << ", " << jnum(c.path_hi) << "], \"path_p_wilcoxon\": " << jnum(c.path_p) << "}";
    return os.str();
}

std::string group_json(const StudyGroup& g, const std::string& indent) {
    const StudyCell* aware = g.cell(StudyConditionKind::aware);
    const StudyCell* blind = g.cell(StudyConditionKind::blind);
    const StudyComparison* cmp = g.comparison(StudyConditionKind::aware);
    const double nan = std::nan("");
    std::ostringstream os;
    const std::string name = g.emotion == proxemics::Emotion::unknown ? "all" : std::string(to_string(g.emotion));
    os << "{\n";
    if (g.has_family) os << indent << "  \"family\": " << jstr(to_string(g.family)) << ",\n";
    os << indent << "  \"emotion\": " << jstr(name) << ",\n"
       << indent << "  \"episodes\": " << g.episodes << ",\n"
       << indent << "  \"violation_rate_aware\": " << jnum(aware ? aware->violation_rate : nan) << ",\n"
       << indent << "  \"violation_rate_blind\": " << jnum(blind ? blind->violation_rate : nan) << ",\n"
       << indent << "  \"path_length_aware_m\": " << jnum(aware ? aware->path_length_m : nan) << ",\n"
       << indent << "  \"path_length_blind_m\": " << jnum(blind ? blind->path_length_m : nan) << ",\n"
       << indent << "  \"violation_diff_ci95\": [" << jnum(cmp ? cmp->violation_lo : nan) << ", "
       << jnum(cmp ? cmp->violation_hi : nan) << "],\n"
       << indent << "  \"path_diff_ci95\": [" << jnum(cmp ? cmp->path_lo : nan) << ", " << jnum(cmp ? cmp->path_hi : nan)
       << "],\n"
       << indent << "  \"violation_diff\": " << jnum(cmp ? cmp->violation_diff : nan) << ",\n"
       << indent << "  \"violation_p_mcnemar\": " << jnum(cmp ? cmp->violation_p : nan) << ",\n"
       << indent << "  \"path_diff_m\": " << jnum(cmp ? cmp->path_diff_m : nan) << ",\n"
       << indent << "  \"path_p_wilcoxon\": " << jnum(cmp ? cmp->path_p : nan) << ",\n"
       << indent << "  \"cells\": [";
    for (std::size_t i = 0; i < g.cells.size(); ++i) os << (i ? "," : "") << "\n" << indent << "    " << cell_json(g.cells[i]);
    os << "\n" << indent << "  ],\n" << indent << "  \"comparisons\": [";
    for (std::size_t i = 0; i < g.comparisons.size(); ++i)
        os << (i ? "," : "") << "\n" << indent << "    " << comparison_json(g.comparisons[i]);
    os << "\n" << indent << "  ]\n" << indent << "}";
    return os.str();
}

std::string pct(double v) { return std::isfinite(v) ? fixed(100.0 * v, 1) + " %" : "-"; }
std::string num(double v, int d) { return std::isfinite(v) ? fixed(v, d) : "-"; }
std::string pval(double p) {
    if (!std::isfinite(p)) return "-";
    if (p < 0.001) return "< 0.001";
    return fixed(p, 3);
}

}  // namespace

std::string study_csv(const std::vector<StudyRow>& rows) {
    std::ostringstream os;
    os << "episode,family,seed,emotion,age,people,walker_speed_mps,laser_noise_m,condition,accuracy,reached_goal,"
          "collisions,person_collisions,max_sii,violation,phys_violation,path_length_m,straight_m,time_s,"
          "min_center_distance_m,min_surface_distance_m,time_above_threshold_s,true_zone_entries,plan_failures\n";
    for (const auto& r : rows) {
        os << r.episode << ',' << to_string(r.family) << ',' << r.seed << ',' << to_string(r.emotion) << ','
           << to_string(r.age) << ',' << r.people << ',' << fixed(r.walker_speed, 3) << ',' << fixed(r.laser_noise, 4)
           << ',' << to_string(r.condition) << ',' << fixed(r.accuracy, 3) << ',' << (r.reached_goal ? 1 : 0) << ','
           << r.collisions << ',' << r.person_collisions << ',' << fixed(r.max_sii, 4) << ',' << (r.violation ? 1 : 0)
           << ',' << (r.phys_violation ? 1 : 0) << ',' << fixed(r.path_length_m, 3) << ',' << fixed(r.straight_m, 3) << ',' << fixed(r.time_s, 2) << ','
           << fixed(r.min_center_distance_m, 3) << ',' << fixed(r.min_surface_distance_m, 3) << ',' << fixed(r.time_above_threshold_s, 2) << ',' << r.true_zone_entries
           << ',' << r.plan_failures << '\n';
    }
    return os.str();
}

std::string study_summary_json(const StudySummary& summary, const StudyConfig& config) {
    std::ostringstream os;
    os << "{\n  \"study\": {\"episodes\": " << summary.episodes << ", \"seed\": " << config.seed
       << ", \"people_source\": " << jstr(to_string(config.people_source))
       << ", \"local_planner\": " << jstr(to_string(config.local_planner)) << ", \"duration_s\": " << jnum(config.duration)
       << ", \"sii_threshold\": 0.14, \"bootstrap_resamples\": " << config.bootstrap_resamples << ", \"conditions\": [";
    for (std::size_t i = 0; i < summary.conditions.size(); ++i) os << (i ? ", " : "") << jstr(summary.conditions[i].label());
    os << "], \"families\": [";
    bool first = true;
    for (const auto& f : config.families) {
        if (f.weight <= 0.0) continue;
        os << (first ? "" : ", ") << "{\"family\": " << jstr(to_string(f.family)) << ", \"weight\": " << jnum(f.weight) << "}";
        first = false;
    }
    os << "]},\n  \"emotions\": [";
    for (std::size_t i = 0; i < summary.emotions.size(); ++i)
        os << (i ? ", " : "") << group_json(summary.emotions[i], "    ");
    os << "],\n  \"overall\": " << group_json(summary.overall, "  ") << ",\n  \"families\": [";
    for (std::size_t i = 0; i < summary.families.size(); ++i)
        os << (i ? ", " : "") << group_json(summary.families[i], "    ");
    os << "]\n}\n";
    return os.str();
}

std::string study_summary_markdown(const StudySummary& summary, const StudyConfig& config) {
    std::ostringstream os;
    os << "# emonav study\n\n" << summary.episodes << " episodes x " << summary.conditions.size()
       << " conditions, seed " << config.seed << ", people source " << to_string(config.people_source)
       << ", local planner " << to_string(config.local_planner) << ", duration limit " << num(config.duration, 0)
       << " s. Violation: max SII with the true zone above 0.14. Path and time: means over the episodes that reached "
          "the goal.\n\n";
    os << "## Per emotion and condition\n\n"
          "| emotion | condition | episodes | zone violation | phys. violation | collision | goal | path [m] | time [s] | "
          "mean max SII |\n|---|---|---|---|---|---|---|---|---|---|\n";
    auto cells = [&](const StudyGroup& g, const std::string& name) {
        for (const auto& c : g.cells)
            os << "| " << name << " | " << c.condition.label() << " | " << c.episodes << " | " << pct(c.violation_rate)
               << " | " << pct(c.phys_violation_rate) << " | " << pct(c.collision_rate) << " | " << pct(c.goal_rate)
               << " | " << num(c.path_length_m, 2) << " | " << num(c.time_s, 1) << " | " << num(c.max_sii, 3) << " |\n";
    };
    for (const auto& g : summary.emotions) cells(g, std::string(to_string(g.emotion)));
    cells(summary.overall, "all");
    os << "\n## Paired differences (condition minus blind, same episodes)\n\n"
          "| emotion | condition | pairs | violation diff [95 % CI] | McNemar p | path pairs | path diff [m] [95 % CI] | "
          "Wilcoxon p |\n|---|---|---|---|---|---|---|---|\n";
    auto comparisons = [&](const StudyGroup& g, const std::string& name) {
        for (const auto& c : g.comparisons)
            os << "| " << name << " | " << c.condition.label() << " | " << c.pairs << " | " << num(c.violation_diff, 3)
               << " [" << num(c.violation_lo, 3) << ", " << num(c.violation_hi, 3) << "] | " << pval(c.violation_p)
               << " | " << c.path_pairs << " | " << num(c.path_diff_m, 3) << " [" << num(c.path_lo, 3) << ", "
               << num(c.path_hi, 3) << "] | " << pval(c.path_p) << " |\n";
    };
    for (const auto& g : summary.emotions) comparisons(g, std::string(to_string(g.emotion)));
    comparisons(summary.overall, "all");
    os << "\n## Per family (aware versus blind)\n\n"
          "| family | emotion | episodes | zone violation aware / blind | McNemar p | phys. violation aware / blind | "
          "collision aware / blind | goal aware / blind | path diff [m] [95 % CI] | Wilcoxon p |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : summary.families) {
        const StudyCell* a = g.cell(StudyConditionKind::aware);
        const StudyCell* b = g.cell(StudyConditionKind::blind);
        const StudyComparison* c = g.comparison(StudyConditionKind::aware);
        if (!a || !b || !c) continue;
        os << "| " << to_string(g.family) << " | " << to_string(g.emotion) << " | " << g.episodes << " | "
           << pct(a->violation_rate) << " / " << pct(b->violation_rate) << " | " << pval(c->violation_p) << " | "
           << pct(a->phys_violation_rate) << " / " << pct(b->phys_violation_rate) << " | " << pct(a->collision_rate)
           << " / " << pct(b->collision_rate) << " | " << pct(a->goal_rate) << " / " << pct(b->goal_rate) << " | "
           << num(c->path_diff_m, 3) << " [" << num(c->path_lo, 3) << ", " << num(c->path_hi, 3) << "] | "
           << pval(c->path_p) << " |\n";
    }
    return os.str();
}

void write_study_outputs(const std::vector<StudyRow>& rows, const StudySummary& summary, const StudyConfig& config,
                         const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create output folder: " + ec.message());
    const std::filesystem::path d(dir);
    report::write_text_file((d / "episodes.csv").string(), study_csv(rows));
    report::write_text_file((d / "summary.json").string(), study_summary_json(summary, config));
    report::write_text_file((d / "summary.md").string(), study_summary_markdown(summary, config));
    report::write_text_file((d / "violation_rate.svg").string(), study_violation_figure_svg(summary));
    report::write_text_file((d / "path_length.svg").string(), study_path_figure_svg(rows, summary));
}

}  // namespace emonav::sim
