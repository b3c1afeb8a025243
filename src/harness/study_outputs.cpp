// What a study leaves behind: episodes.csv, summary.json, summary.md and the two figures.
#include <nlohmann/json.hpp>

#include "json_number.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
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

// The summary's numbers: 6 significant digits, null when not finite.
nlohmann::ordered_json number(double v) { return detail::rounded_number_or_null(v); }

nlohmann::ordered_json interval(double lo, double hi) {
    return nlohmann::ordered_json::array({number(lo), number(hi)});
}

void add_condition(nlohmann::ordered_json& j, const StudyCondition& c) {
    j["condition"] = std::string(to_string(c.kind));
    j["accuracy"] = number(c.accuracy);
    j["label"] = c.label();
}

nlohmann::ordered_json cell_json(const StudyCell& c) {
    nlohmann::ordered_json j;
    add_condition(j, c.condition);
    j["episodes"] = c.episodes;
    j["violation_rate"] = number(c.violation_rate);
    j["phys_violation_rate"] = number(c.phys_violation_rate);
    j["collision_rate"] = number(c.collision_rate);
    j["mean_collisions"] = number(c.mean_collisions);
    j["goal_rate"] = number(c.goal_rate);
    j["path_length_m"] = number(c.path_length_m);
    j["time_s"] = number(c.time_s);
    j["mean_max_sii"] = number(c.max_sii);
    return j;
}

nlohmann::ordered_json comparison_json(const StudyComparison& c) {
    nlohmann::ordered_json j;
    add_condition(j, c.condition);
    j["minus"] = "blind";
    j["pairs"] = c.pairs;
    j["violation_diff"] = number(c.violation_diff);
    j["violation_diff_ci95"] = interval(c.violation_lo, c.violation_hi);
    j["only_condition_violated"] = c.only_condition;
    j["only_blind_violated"] = c.only_blind;
    j["violation_p_mcnemar"] = number(c.violation_p);
    j["path_pairs"] = c.path_pairs;
    j["path_diff_m"] = number(c.path_diff_m);
    j["path_diff_ci95"] = interval(c.path_lo, c.path_hi);
    j["path_p_wilcoxon"] = number(c.path_p);
    return j;
}

nlohmann::ordered_json group_json(const StudyGroup& g) {
    const StudyCell* aware = g.cell(StudyConditionKind::aware);
    const StudyCell* blind = g.cell(StudyConditionKind::blind);
    const StudyComparison* cmp = g.comparison(StudyConditionKind::aware);
    const double nan = std::nan("");
    nlohmann::ordered_json j;
    if (g.has_family) j["family"] = std::string(to_string(g.family));
    j["emotion"] = g.emotion == proxemics::Emotion::unknown ? "all" : std::string(to_string(g.emotion));
    j["episodes"] = g.episodes;
    j["violation_rate_aware"] = number(aware ? aware->violation_rate : nan);
    j["violation_rate_blind"] = number(blind ? blind->violation_rate : nan);
    j["path_length_aware_m"] = number(aware ? aware->path_length_m : nan);
    j["path_length_blind_m"] = number(blind ? blind->path_length_m : nan);
    j["violation_diff_ci95"] = interval(cmp ? cmp->violation_lo : nan, cmp ? cmp->violation_hi : nan);
    j["path_diff_ci95"] = interval(cmp ? cmp->path_lo : nan, cmp ? cmp->path_hi : nan);
    j["violation_diff"] = number(cmp ? cmp->violation_diff : nan);
    j["violation_p_mcnemar"] = number(cmp ? cmp->violation_p : nan);
    j["path_diff_m"] = number(cmp ? cmp->path_diff_m : nan);
    j["path_p_wilcoxon"] = number(cmp ? cmp->path_p : nan);
    j["cells"] = nlohmann::ordered_json::array();
    for (const StudyCell& c : g.cells) j["cells"].push_back(cell_json(c));
    j["comparisons"] = nlohmann::ordered_json::array();
    for (const StudyComparison& c : g.comparisons) j["comparisons"].push_back(comparison_json(c));
    return j;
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
           << ',' << (r.phys_violation ? 1 : 0) << ',' << fixed(r.path_length_m, 3) << ',' << fixed(r.straight_m, 3)
           << ',' << fixed(r.time_s, 2) << ',' << fixed(r.min_center_distance_m, 3) << ','
           << fixed(r.min_surface_distance_m, 3) << ',' << fixed(r.time_above_threshold_s, 2) << ','
           << r.true_zone_entries << ',' << r.plan_failures << '\n';
    }
    return os.str();
}

std::string study_summary_json(const StudySummary& summary, const StudyConfig& config) {
    nlohmann::ordered_json study;
    study["episodes"] = summary.episodes;
    study["seed"] = config.seed;
    study["people_source"] = std::string(to_string(config.people_source));
    study["local_planner"] = std::string(to_string(config.local_planner));
    study["duration_s"] = number(config.duration);
    study["sii_threshold"] = 0.14;
    study["bootstrap_resamples"] = config.bootstrap_resamples;
    study["conditions"] = nlohmann::ordered_json::array();
    for (const StudyCondition& c : summary.conditions) study["conditions"].push_back(c.label());
    study["families"] = nlohmann::ordered_json::array();
    for (const auto& f : config.families) {
        if (f.weight <= 0.0) continue;
        study["families"].push_back({{"family", std::string(to_string(f.family))}, {"weight", number(f.weight)}});
    }
    nlohmann::ordered_json j;
    j["study"] = std::move(study);
    j["emotions"] = nlohmann::ordered_json::array();
    for (const StudyGroup& g : summary.emotions) j["emotions"].push_back(group_json(g));
    j["overall"] = group_json(summary.overall);
    j["families"] = nlohmann::ordered_json::array();
    for (const StudyGroup& g : summary.families) j["families"].push_back(group_json(g));
    return j.dump(2) + "\n";
}

std::string study_summary_markdown(const StudySummary& summary, const StudyConfig& config) {
    std::ostringstream os;
    os << "# emonav study\n\n"
       << summary.episodes << " episodes x " << summary.conditions.size() << " conditions, seed " << config.seed
       << ", people source " << to_string(config.people_source) << ", local planner " << to_string(config.local_planner)
       << ", duration limit " << num(config.duration, 0)
       << " s. Violation: max SII with the true zone above 0.14. Path and time: means over the episodes that reached "
          "the goal.\n\n";
    os << "## Per emotion and condition\n\n"
          "| emotion | condition | episodes | zone violation | phys. violation | collision | goal | path [m] | time "
          "[s] | "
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
          "| emotion | condition | pairs | violation diff [95 % CI] | McNemar p | path pairs | path diff [m] [95 % CI] "
          "| "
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
