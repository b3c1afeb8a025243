// The study's statistics against hand-computed values on a tiny synthetic table, and its outputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "emonav/metrics/statistics.hpp"
#include "emonav_harness/study_analysis.hpp"
#include "test_paths.hpp"

using namespace emonav;
using sim::StudyConditionKind;

namespace {

sim::StudyRow row(int episode, proxemics::Emotion emotion, StudyConditionKind kind, double accuracy, bool violation,
                  bool goal, double path) {
    sim::StudyRow r;
    r.episode = episode;
    r.emotion = emotion;
    r.condition = kind;
    r.accuracy = accuracy;
    r.violation = violation;
    r.reached_goal = goal;
    r.path_length_m = path;
    r.time_s = path / 0.5;
    r.max_sii = violation ? 0.5 : 0.05;
    r.phys_violation = violation && path > 11.5;
    r.collisions = episode == 2 && kind == StudyConditionKind::blind ? 2 : 0;
    return r;
}

// Five angry episodes under aware / blind / noisy 0.85 and one happy episode under aware only.
std::vector<sim::StudyRow> table() {
    using proxemics::Emotion;
    const auto A = StudyConditionKind::aware, B = StudyConditionKind::blind, N = StudyConditionKind::noisy;
    return {
        row(0, Emotion::angry, A, 1, false, true, 10.0),    row(0, Emotion::angry, B, 1, true, true, 10.5),
        row(1, Emotion::angry, A, 1, false, true, 11.0),    row(1, Emotion::angry, B, 1, true, true, 11.0),
        row(2, Emotion::angry, A, 1, true, true, 12.0),     row(2, Emotion::angry, B, 1, true, true, 11.5),
        row(3, Emotion::angry, A, 1, false, false, 20.0),   row(3, Emotion::angry, B, 1, true, true, 9.0),
        row(4, Emotion::angry, A, 1, false, true, 10.0),    row(4, Emotion::angry, B, 1, false, true, 10.2),
        row(0, Emotion::angry, N, 0.85, true, true, 10.4),  row(1, Emotion::angry, N, 0.85, false, true, 11.0),
        row(2, Emotion::angry, N, 0.85, false, true, 11.5), row(3, Emotion::angry, N, 0.85, false, true, 9.0),
        row(4, Emotion::angry, N, 0.85, false, true, 10.2), row(5, Emotion::happy, A, 1, false, true, 9.0),
    };
}

}  // namespace

TEST_CASE("study analysis: rates and means match hand-computed values") {
    const sim::StudySummary s = sim::analyse_study(table(), 2000, 7);
    CHECK(s.episodes == 6);
    REQUIRE(s.conditions.size() == 3);
    CHECK(s.conditions[0].label() == "aware");
    CHECK(s.conditions[1].label() == "blind");
    CHECK(s.conditions[2].label() == "noisy_0.85");
    REQUIRE(s.emotions.size() == 2);
    CHECK(s.emotions[0].emotion == proxemics::Emotion::happy);
    const sim::StudyGroup& angry = s.emotions[1];
    CHECK(angry.emotion == proxemics::Emotion::angry);
    CHECK(angry.episodes == 5);
    const sim::StudyCell* aware = angry.cell(StudyConditionKind::aware);
    const sim::StudyCell* blind = angry.cell(StudyConditionKind::blind);
    const sim::StudyCell* noisy = angry.cell(StudyConditionKind::noisy, 0.85);
    REQUIRE(aware);
    REQUIRE(blind);
    REQUIRE(noisy);
    CHECK(aware->episodes == 5);
    CHECK(aware->violation_rate == Approx(0.2));
    CHECK(blind->violation_rate == Approx(0.8));
    CHECK(noisy->violation_rate == Approx(0.2));
    CHECK(aware->goal_rate == Approx(0.8));
    CHECK(blind->goal_rate == Approx(1.0));
    // Path and time: over the goal-reaching episodes only.
    CHECK(aware->path_length_m == Approx((10.0 + 11.0 + 12.0 + 10.0) / 4));
    CHECK(blind->path_length_m == Approx((10.5 + 11.0 + 11.5 + 9.0 + 10.2) / 5));
    CHECK(aware->time_s == Approx(2.0 * aware->path_length_m));
    CHECK(aware->phys_violation_rate == Approx(0.2));  // episode 2: violation and path 12 > 11.5
    CHECK(blind->collision_rate == Approx(0.2));
    CHECK(blind->mean_collisions == Approx(0.4));
    CHECK(aware->max_sii == Approx((0.05 * 4 + 0.5) / 5));
}

TEST_CASE("study analysis: paired differences and tests match hand-computed values") {
    const sim::StudySummary s = sim::analyse_study(table(), 2000, 7);
    const sim::StudyGroup& angry = s.emotions[1];
    const sim::StudyComparison* c = angry.comparison(StudyConditionKind::aware);
    REQUIRE(c);
    CHECK(c->pairs == 5);
    // violation differences aware - blind: -1, -1, 0, -1, 0.
    CHECK(c->violation_diff == Approx(-0.6));
    CHECK(c->only_condition == 0);
    CHECK(c->only_blind == 3);
    CHECK(c->violation_p == Approx(0.25));  // McNemar exact: 2 * 0.5^3
    CHECK(c->violation_lo >= -1.0);
    CHECK(c->violation_lo <= -0.6);
    CHECK(c->violation_hi >= -0.6);
    CHECK(c->violation_hi <= 0.0);
    // Paths where both reached the goal (episodes 0, 1, 2, 4): -0.5, 0, +0.5, -0.2.
    CHECK(c->path_pairs == 4);
    CHECK(c->path_diff_m == Approx(-0.05));
    CHECK(c->path_p == Approx(metrics::wilcoxon_signed_rank_p({-0.5, 0.0, 0.5, -0.2})));
    CHECK(c->path_lo <= c->path_diff_m);
    CHECK(c->path_hi >= c->path_diff_m);
    CHECK(c->path_lo >= -0.5);
    CHECK(c->path_hi <= 0.5);
    // Noisy 0.85 - blind: violations 1/1, 0/1, 0/1, 0/1, 0/0.
    const sim::StudyComparison* n = angry.comparison(StudyConditionKind::noisy, 0.85);
    REQUIRE(n);
    CHECK(n->only_condition == 0);
    CHECK(n->only_blind == 3);
    CHECK(n->violation_diff == Approx(-0.6));
    CHECK(n->path_pairs == 5);
    CHECK(n->path_diff_m == Approx((-0.1 + 0.0 + 0.0 + 0.0 + 0.0) / 5));
    // The happy episode has no blind pair.
    const sim::StudyComparison* h = s.emotions[0].comparison(StudyConditionKind::aware);
    REQUIRE(h);
    CHECK(h->pairs == 0);
    CHECK(std::isnan(h->violation_diff));
    CHECK(h->violation_p == 1.0);
    CHECK(s.emotions[0].cell(StudyConditionKind::blind)->episodes == 0);
    // Overall: all six episodes, the five pairs.
    CHECK(s.overall.episodes == 6);
    CHECK(s.overall.comparison(StudyConditionKind::aware)->pairs == 5);
    CHECK(s.overall.cell(StudyConditionKind::aware)->episodes == 6);
}

TEST_CASE("study analysis: is deterministic and rejects duplicate rows") {
    const auto a = sim::analyse_study(table(), 500, 3), b = sim::analyse_study(table(), 500, 3);
    CHECK(a.emotions[1].comparisons[0].violation_lo == b.emotions[1].comparisons[0].violation_lo);
    CHECK(a.emotions[1].comparisons[0].path_hi == b.emotions[1].comparisons[0].path_hi);
    auto rows = table();
    rows.push_back(rows.front());
    CHECK_THROWS_WITH(sim::analyse_study(rows), Catch::Contains("appears twice"));
}

TEST_CASE("study outputs: files, CSV rows and the summary JSON contract") {
    const auto rows = table();
    const sim::StudySummary s = sim::analyse_study(rows, 500, 1);
    sim::StudyConfig config;
    const std::filesystem::path dir = test::binary_dir() / "test_outputs" / "study_outputs";
    std::filesystem::remove_all(dir);
    sim::write_study_outputs(rows, s, config, dir.string());
    for (const char* f : {"episodes.csv", "summary.json", "summary.md", "violation_rate.svg", "path_length.svg"})
        CHECK(std::filesystem::file_size(dir / f) > 0);
    std::ifstream csv(dir / "episodes.csv");
    std::string line;
    int lines = 0;
    std::getline(csv, line);
    CHECK(line.rfind("episode,family,seed,emotion,age,", 0) == 0);
    while (std::getline(csv, line)) ++lines;
    CHECK(lines == static_cast<int>(rows.size()));

    const auto j = nlohmann::json::parse(sim::study_summary_json(s, config));
    REQUIRE(j["emotions"].size() == 2);
    const auto& angry = j["emotions"][1];
    CHECK(angry["emotion"] == "angry");
    CHECK(angry["episodes"] == 5);
    CHECK(angry["violation_rate_aware"].get<double>() == Approx(0.2));
    CHECK(angry["violation_rate_blind"].get<double>() == Approx(0.8));
    CHECK(angry["path_length_aware_m"].get<double>() == Approx(10.75));
    CHECK(angry["path_length_blind_m"].get<double>() == Approx(10.44));
    REQUIRE(angry["violation_diff_ci95"].size() == 2);
    REQUIRE(angry["path_diff_ci95"].size() == 2);
    CHECK(angry["violation_diff_ci95"][0].get<double>() <= angry["violation_diff_ci95"][1].get<double>());
    CHECK(j["emotions"][0]["violation_rate_blind"].is_null());  // no blind happy episode: NaN -> null
    CHECK(j["overall"]["emotion"] == "all");

    const std::string svg = sim::study_violation_figure_svg(s);
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("angry") != std::string::npos);
    CHECK(sim::study_path_figure_svg(rows, s).find("noisy_0.85") != std::string::npos);
}
