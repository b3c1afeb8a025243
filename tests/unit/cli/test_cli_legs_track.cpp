// `emonav legs track`, `legs mot` and `legs eval --json` end to end on a short simulator recording
// (tests/data/legs_track_walker.yaml: one person walking across in front of the robot), and the bad
// input combinations of `legs track`.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/perception/tracking_csv.hpp"

namespace fs = std::filesystem;
using emonav::test::CliRun;
using emonav::test::read_text;
using emonav::test::run_cli;
using emonav::test::scratch_dir;
using emonav::test::source_dir;
using emonav::test::write_text;

namespace {

// Records the walker scenario into `dir`: s.csv (labelled scans), t.csv (truth), o.csv (odometry).
void record_walker(const fs::path& dir) {
    const fs::path scenario = source_dir() / "tests" / "data" / "legs_track_walker.yaml";
    const CliRun r = run_cli(
        dir, "sim '" + scenario.string() + "' --record-scans s.csv --record-truth t.csv --record-odom o.csv", 60);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    REQUIRE(fs::exists(dir / "t.csv"));
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TEST_CASE("legs track: a simulator recording tracked with odometry, then scored by legs mot") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_legs_track");
    record_walker(dir);
    const CliRun track = run_cli(dir, "legs track --scans s.csv --odom o.csv --out tracks.csv", 60);
    INFO(track.err);
    REQUIRE(track.exit_code == 0);
    CHECK_THAT(track.err, Catch::Contains("track rows written to tracks.csv"));
    CHECK(first_line(read_text(dir / "tracks.csv")) == "stamp,track_id,x,y,vx,vy,confidence");
    const auto rows = emonav::perception::read_tracks_csv((dir / "tracks.csv").string());
    REQUIRE(!rows.empty());
    for (const auto& row : rows) {
        CHECK(row.confidence >= 0.0);
        CHECK(row.confidence <= 1.0);
        CHECK(row.velocity.norm() < 3.0);  // a walker at 0.8 m/s, robot motion removed by the odometry
    }

    const CliRun mot = run_cli(dir, "legs mot --tracks tracks.csv --truth t.csv --json", 60);
    INFO(mot.err);
    REQUIRE(mot.exit_code == 0);
    const auto j = nlohmann::json::parse(mot.out);
    for (const char* field : {"frames", "truths", "matches", "misses", "false_positives", "id_switches",
                              "fragmentations", "mota", "motp", "match_distance", "truth_tracks"})
        CHECK(j.contains(field));
    const auto truths = j["truths"].get<std::size_t>(), matches = j["matches"].get<std::size_t>();
    CHECK(j["frames"].get<std::size_t>() > 10);
    CHECK(truths > 10);
    CHECK(matches > truths / 2);  // the one walker is tracked most of the time
    CHECK(matches + j["misses"].get<std::size_t>() == truths);
    CHECK(j["mota"].get<double>() <= 1.0);
    CHECK(j["mota"].get<double>() > 0.0);
    REQUIRE(j["motp"].is_number());
    CHECK(j["motp"].get<double>() >= 0.0);
    CHECK(j["motp"].get<double>() <= j["match_distance"].get<double>());
    REQUIRE(j["truth_tracks"].size() == 1);
    CHECK(j["truth_tracks"][0]["person_id"] == 1);
    CHECK(j["truth_tracks"][0]["matched"].get<std::size_t>() > 0);
    fs::remove_all(dir);
}

TEST_CASE("legs track: a missing file, both or neither recordings, and lone bag options are named errors") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_legs_track_errors");
    write_text(dir / "a.csv", "");
    struct Case {
        std::string args, words;
    };
    const Case cases[] = {
        {"--scans no_such.csv", "no_such.csv"},
        {"--bag no_such.bag --scan-topic /scan", "no_such.bag"},  // no bag, or built without librosbag
        {"--scans a.csv --bag a.bag --scan-topic /scan", "--scans and --bag are alternatives"},
        {"", "--scans F.csv or --bag B --scan-topic T"},
        {"--bag a.bag", "--bag: needs --scan-topic"},
        {"--scans a.csv --scan-topic /scan", "--scan-topic: needs --bag"},
        {"--scans a.csv --odom-topic /odom", "--odom-topic: needs --bag"},
        {"--bag a.bag --scan-topic /scan --odom a.csv --odom-topic /odom", "--odom and --odom-topic are alternatives"},
    };
    for (const Case& c : cases) {
        const CliRun r = run_cli(dir, "legs track " + c.args + " --out tracks.csv", 30);
        INFO(c.args);
        CHECK(r.exit_code == 1);
        CHECK_THAT(r.err, Catch::Contains("emonav: error: ") && Catch::Contains(c.words));
        CHECK(!fs::exists(dir / "tracks.csv"));
    }
    fs::remove_all(dir);
}

TEST_CASE("legs eval --json: the best-F1 threshold and the F1 at the model's calibrated threshold") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_legs_eval_thresholds");
    record_walker(dir);
    const fs::path model = source_dir() / "models" / "legs_default.forest";
    const double calibrated =
        emonav::perception::RandomForest::load(model.string(), emonav::perception::kLegFeatureCount)
            .decision_threshold();
    const std::string eval = "legs eval --model '" + model.string() + "' --scans s.csv --json";
    const CliRun r = run_cli(dir, eval, 60);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["positives"].get<std::size_t>() > 0);
    CHECK(j["model_threshold"].get<double>() == Approx(calibrated));
    CHECK(j["threshold"].get<double>() == Approx(calibrated));
    CHECK(j["f1_at_model_threshold"].get<double>() == Approx(j["f1"].get<double>()));
    const double best = j["best_f1"].get<double>(), best_threshold = j["best_threshold"].get<double>();
    CHECK(best >= j["f1_at_model_threshold"].get<double>() - 1e-12);  // the best over all thresholds
    CHECK(best <= 1.0);
    CHECK(best_threshold >= 0.0);
    CHECK(best_threshold <= 1.0);

    // Another --threshold moves the first fields only.
    const CliRun at = run_cli(dir, eval + " --threshold 0.2", 60);
    REQUIRE(at.exit_code == 0);
    const auto k = nlohmann::json::parse(at.out);
    CHECK(k["threshold"].get<double>() == Approx(0.2));
    CHECK(k["model_threshold"].get<double>() == Approx(calibrated));
    CHECK(k["f1_at_model_threshold"].get<double>() == Approx(j["f1_at_model_threshold"].get<double>()));
    CHECK(k["best_f1"].get<double>() == Approx(best));
    fs::remove_all(dir);
}
