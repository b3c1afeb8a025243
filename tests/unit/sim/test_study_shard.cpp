// Studies split over machines: `--shard K/N` runs and their merge give the single run's rows and outputs
// byte for byte; shard files round-trip losslessly; a set of shards that is not one complete study is
// refused, naming the folders.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "emonav_harness/study_analysis.hpp"
#include "emonav_harness/study_shard.hpp"
#include "test_paths.hpp"

using namespace emonav;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = test::binary_dir() / "test_scratch" / "study_shard" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A small, fast study: 5 episodes x (aware, blind, noisy 0.6).
sim::StudyConfig small_study() {
    sim::StudyConfig c;
    c.episodes = 5;
    c.seed = 23;
    c.accuracies = {1.0, 0.6};
    c.bootstrap_resamples = 200;
    return c;
}

sim::StudyShardResult shard_result(const sim::StudyConfig& c, sim::StudyShard shard) {
    sim::StudyRunOptions run;
    run.jobs = 1;
    run.shard = shard;
    sim::StudyShardResult r;
    r.shard = shard;
    r.episodes = c.episodes;
    r.seed = c.seed;
    r.config_source = "<test>";
    r.config_yaml = "version: 1\nepisodes: 5\nseed: 23\naccuracies: [1.0, 0.6]\nbootstrap_resamples: 200\n";
    r.rows = sim::run_study(c, run);
    return r;
}

}  // namespace

TEST_CASE("study shard: K/N parses, anything else is refused naming the value") {
    const sim::StudyShard s = sim::parse_study_shard("2/5");
    CHECK(s.index == 2);
    CHECK(s.count == 5);
    CHECK(s.label() == "2/5");
    CHECK(s.contains(7));
    CHECK_FALSE(s.contains(8));
    CHECK(sim::parse_study_shard("0/1").count == 1);
    for (const char* bad : {"", "3", "5/5", "-1/4", "1/0", "a/b", "1/4x", " 1/4", "1//4", "1/4/2", "0/100001"})
        CHECK_THROWS_WITH(sim::parse_study_shard(bad), Catch::Contains("--shard") && Catch::Contains("K/N"));
    sim::StudyShard broken;
    broken.index = 3;
    broken.count = 2;
    CHECK_THROWS_WITH(broken.validate(), Catch::Contains("3/2"));
    sim::StudyRunOptions run;
    run.shard = broken;
    CHECK_THROWS_AS(sim::run_study(small_study(), run), Error);
}

TEST_CASE("study shard: the shards' rows are the single run's rows, and merged outputs are byte-identical") {
    const sim::StudyConfig c = small_study();
    const auto whole = sim::run_study(c);
    REQUIRE(whole.size() == 15u);
    const fs::path dir = scratch("merge");
    std::vector<std::string> shard_dirs;
    for (int k : {1, 0}) {  // any order of folders
        const sim::StudyShardResult r = shard_result(c, {k, 2});
        // Shard k holds exactly the episodes e % 2 == k, each under every condition, in order.
        REQUIRE(r.rows.size() == (k == 0 ? 9u : 6u));
        for (std::size_t i = 0; i < r.rows.size(); ++i) {
            const auto& row = r.rows[i];
            CHECK(row.episode == static_cast<int>(2 * (i / 3)) + k);
            CHECK(sim::study_csv({row}) == sim::study_csv({whole[static_cast<std::size_t>(row.episode) * 3 + i % 3]}));
        }
        const fs::path d = dir / ("shard" + std::to_string(k));
        sim::write_study_shard(r, d.string());
        CHECK(fs::exists(d / "episodes.csv"));
        shard_dirs.push_back(d.string());
    }
    const sim::MergedStudy merged = sim::merge_study_shards(shard_dirs);
    CHECK(merged.config.episodes == 5);
    CHECK(merged.config.seed == 23u);
    CHECK(merged.config.bootstrap_resamples == 200);
    CHECK(sim::study_csv(merged.rows) == sim::study_csv(whole));

    const fs::path single = dir / "single", from_shards = dir / "merged";
    sim::write_study_outputs(whole, sim::analyse_study(whole, c.bootstrap_resamples, c.seed), c, single.string());
    sim::write_study_outputs(merged.rows,
                             sim::analyse_study(merged.rows, merged.config.bootstrap_resamples, merged.config.seed),
                             merged.config, from_shards.string());
    for (const char* f : {"episodes.csv", "summary.json", "summary.md", "violation_rate.svg", "path_length.svg"}) {
        INFO(f);
        CHECK(read_text(single / f) == read_text(from_shards / f));
    }
}

TEST_CASE("study shard: study_shard.json round-trips every field, non-finite values included") {
    sim::StudyShardResult r;
    r.shard = {1, 3};
    r.config_source = "studies/a b.yaml";
    r.config_yaml = "episodes: 9\n# \"quoted\" and \\ backslash\n";
    r.episodes = 9;
    r.seed = 18446744073709551615ull;
    sim::StudyRow row;
    row.episode = 4;
    row.family = sim::StudyFamily::crossing;
    row.seed = 12345678901234567890ull;
    row.emotion = proxemics::Emotion::angry;
    row.age = proxemics::AgeGroup::elderly;
    row.people = 3;
    row.walker_speed = 0.1 + 0.2;  // not a short decimal
    row.laser_noise = 1.0 / 3.0;
    row.condition = sim::StudyConditionKind::noisy;
    row.accuracy = 0.85;
    row.reached_goal = true;
    row.collisions = 2;
    row.person_collisions = 1;
    row.max_sii = std::nextafter(0.14, 1.0);
    row.violation = true;
    row.phys_violation = false;
    row.path_length_m = 1e-300;
    row.straight_m = 12.000000000000002;
    row.time_s = std::nan("");
    row.min_center_distance_m = HUGE_VAL;
    row.time_above_threshold_s = -HUGE_VAL;
    row.true_zone_entries = 7;
    row.plan_failures = 11;
    r.rows = {row, sim::StudyRow{}};
    const sim::StudyShardResult back = sim::parse_study_shard_json(sim::study_shard_json(r), "x.json");
    CHECK(back.shard.index == 1);
    CHECK(back.shard.count == 3);
    CHECK(back.config_source == r.config_source);
    CHECK(back.config_yaml == r.config_yaml);
    CHECK(back.episodes == 9);
    CHECK(back.seed == r.seed);
    REQUIRE(back.rows.size() == 2u);
    const sim::StudyRow& b = back.rows[0];
    CHECK(b.episode == 4);
    CHECK(b.family == row.family);
    CHECK(b.seed == row.seed);
    CHECK(b.emotion == row.emotion);
    CHECK(b.age == row.age);
    CHECK(b.people == 3);
    CHECK(b.walker_speed == row.walker_speed);
    CHECK(b.laser_noise == row.laser_noise);
    CHECK(b.condition == row.condition);
    CHECK(b.accuracy == row.accuracy);
    CHECK(b.reached_goal);
    CHECK(b.collisions == 2);
    CHECK(b.person_collisions == 1);
    CHECK(b.max_sii == row.max_sii);
    CHECK(b.violation);
    CHECK_FALSE(b.phys_violation);
    CHECK(b.path_length_m == row.path_length_m);
    CHECK(b.straight_m == row.straight_m);
    CHECK(std::isnan(b.time_s));
    CHECK(b.min_center_distance_m == HUGE_VAL);
    CHECK(b.time_above_threshold_s == -HUGE_VAL);
    CHECK(b.true_zone_entries == 7);
    CHECK(b.plan_failures == 11);
    CHECK(sim::study_shard_json(back) == sim::study_shard_json(r));
}

TEST_CASE("study shard: malformed shard files name the file and the field") {
    sim::StudyShardResult r;
    r.shard = {0, 2};
    r.episodes = 2;
    r.seed = 1;
    r.rows = {sim::StudyRow{}};
    const std::string good = sim::study_shard_json(r);
    auto error = [](const std::string& text) {
        try {
            sim::parse_study_shard_json(text, "s.json");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        const auto at = t.find(from);
        REQUIRE(at != std::string::npos);
        return t.replace(at, from.size(), to);
    };
    CHECK_THAT(error("{"), Catch::Contains("s.json") && Catch::Contains("malformed JSON"));
    CHECK_THAT(error("[]"), Catch::Contains("s.json") && Catch::Contains("object"));
    CHECK_THAT(error(replaced("emonav-study-shard", "something-else")), Catch::Contains("format"));
    CHECK_THAT(error(replaced("\"version\": 1", "\"version\": 2")), Catch::Contains("version"));
    CHECK_THAT(error(replaced("\"shard\": 0", "\"shard\": 2")), Catch::Contains("shard"));
    CHECK_THAT(error(replaced("\"family\": \"passing_standing\"", "\"family\": \"ballroom\"")),
               Catch::Contains("rows[0].family") && Catch::Contains("ballroom"));
    CHECK_THAT(error(replaced("\"collisions\": 0", "\"collisions\": -1")), Catch::Contains("rows[0].collisions"));
    CHECK_THAT(error(replaced("\"max_sii\": 0.0", "\"max_sii\": \"lots\"")), Catch::Contains("rows[0].max_sii"));
    CHECK_THAT(error(replaced("\"reached_goal\": false,", "")),
               Catch::Contains("rows[0].reached_goal") && Catch::Contains("missing"));
    const fs::path dir = scratch("missing");
    CHECK_THROWS_WITH(sim::read_study_shard(dir.string()),
                      Catch::Contains("study_shard.json") && Catch::Contains("cannot open"));
}

TEST_CASE("study shard: merge refuses shard sets that are not one complete study") {
    const sim::StudyConfig c = small_study();
    const fs::path dir = scratch("refuse");
    const auto write = [&](const sim::StudyShardResult& r, const std::string& name) {
        const fs::path d = dir / name;
        sim::write_study_shard(r, d.string());
        return d.string();
    };
    const sim::StudyShardResult s0 = shard_result(c, {0, 2});
    const sim::StudyShardResult s1 = shard_result(c, {1, 2});
    const std::string a = write(s0, "a"), b = write(s1, "b");
    CHECK(sim::merge_study_shards({a, b}).rows.size() == 15u);

    CHECK_THROWS_WITH(sim::merge_study_shards({}), Catch::Contains("no shard folders"));
    CHECK_THROWS_WITH(sim::merge_study_shards({a}), Catch::Contains("shard 1/2 is missing"));
    CHECK_THROWS_WITH(sim::merge_study_shards({a, a, b}), Catch::Contains("given twice") && Catch::Contains(a));

    sim::StudyShardResult other_seed = s1;
    other_seed.seed = 24;
    CHECK_THROWS_WITH(sim::merge_study_shards({a, write(other_seed, "seed")}),
                      Catch::Contains("not from the same study") && Catch::Contains("seed 24"));
    sim::StudyShardResult other_n = s1;
    other_n.shard = {1, 3};
    CHECK_THROWS_WITH(sim::merge_study_shards({a, write(other_n, "n")}), Catch::Contains("not from the same study"));
    sim::StudyShardResult other_config = s1;
    other_config.config_yaml += "duration: 30\n";
    CHECK_THROWS_WITH(sim::merge_study_shards({a, write(other_config, "config")}), Catch::Contains("configs differ"));

    sim::StudyShardResult short_rows = s1;
    short_rows.rows.pop_back();
    CHECK_THROWS_WITH(sim::merge_study_shards({a, write(short_rows, "short")}),
                      Catch::Contains("episode 3 under noisy_0.6 ") && Catch::Contains("missing"));
    sim::StudyShardResult repeated = s1;
    repeated.rows.push_back(repeated.rows.front());
    CHECK_THROWS_WITH(sim::merge_study_shards({a, write(repeated, "repeated")}), Catch::Contains("appears twice"));
    sim::StudyShardResult foreign = s1;
    foreign.rows.front().episode = 0;  // an episode of shard 0
    CHECK_THROWS_WITH(sim::merge_study_shards({a, write(foreign, "foreign")}),
                      Catch::Contains("does not belong to shard 1/2"));
}
