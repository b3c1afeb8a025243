// The other commands on bad inputs, end to end: one exit-status scheme (CLI11's errors included), soak
// and study outputs and progress, undefined leg-detector metrics, escaped bytes of a bad model file, a
// time column that jumps, and the same distances and goal verdict from `emonav sim` and `emonav metrics`.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "scenario_files.hpp"

namespace fs = std::filesystem;
using emonav::test::CliRun;
using emonav::test::read_text;
using emonav::test::run_cli;
using emonav::test::scratch_dir;
using emonav::test::write_text;

namespace {

// A forest file of the detector's 29 inputs: one leaf, probability 0.5 for every cluster.
const char* kFlatForest = "emonav_forest 1\ninputs 29\ndescription flat\ntrees 1\ntree 0 1\n-1 0x1p-1 0\nend\n";

// A scans CSV of `scans` identical 181-beam scans over 180 degrees; `range` for every beam (or "nan") and
// `label` for every beam.
std::string scans_csv(int scans, const std::string& range, int label) {
    std::string out = std::string(emonav::perception::kScansCsvHeader) + "\n";
    for (int s = 0; s < scans; ++s) {
        std::string ranges, labels;
        for (int i = 0; i < 181; ++i) {
            ranges += (i ? " " : "") + range;
            labels += (i ? " " : "") + std::to_string(label);
        }
        out += "test,rec.bag,/scan," + std::to_string(s) + "," + std::to_string(0.1 * s) +
               ",-1.5707963,0.017453293,0.05,10," + "181," + ranges + "," + labels + "\n";
    }
    return out;
}

// Scans with two leg-sized clusters (3 beams at 2 m, labelled 1) in front of a wall at 5 m (labelled 0),
// shifted by one beam per scan.
std::string leg_scans_csv(int scans) {
    std::string out = std::string(emonav::perception::kScansCsvHeader) + "\n";
    for (int s = 0; s < scans; ++s) {
        std::string ranges, labels;
        for (int i = 0; i < 181; ++i) {
            const bool leg = (i >= 60 + s % 20 && i < 63 + s % 20) || (i >= 120 - s % 20 && i < 123 - s % 20);
            ranges += (i ? " " : "") + std::string(leg ? "2.0" : "5.0");
            labels += (i ? " " : "") + std::string(leg ? "1" : "0");
        }
        out += "test,rec" + std::to_string(s % 3) + ".bag,/scan," + std::to_string(s) + "," + std::to_string(0.1 * s) +
               ",-1.5707963,0.017453293,0.05,10,181," + ranges + "," + labels + "\n";
    }
    return out;
}

}  // namespace

TEST_CASE("legs train: --out is checked before training; progress and where the model went") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_legs_train");
    write_text(dir / "legs.csv", leg_scans_csv(30));
    const CliRun missing = run_cli(dir, "legs train --scans legs.csv --trees 5 --out no/such/m.forest");
    CHECK(missing.exit_code == 1);
    CHECK_THAT(missing.err,
               Catch::Contains("legs train --out: path = 'no/such/m.forest'") && Catch::Contains("does not exist"));
    const CliRun r = run_cli(dir, "legs train --scans legs.csv --trees 5 --out m.forest");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains("legs train: 5 trees in") && Catch::Contains("model written to m.forest"));
    const CliRun eval = run_cli(dir, "legs eval --model m.forest --scans legs.csv --json");
    CHECK(eval.exit_code == 0);  // both classes: every metric defined
    CHECK(nlohmann::json::parse(eval.out)["auc"].is_number());
}

TEST_CASE("exit status: one scheme for every command, CLI11's errors included") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_exit_codes");
    CHECK(run_cli(dir, "--bogus").exit_code == 1);  // CLI11: 109 before
    CHECK(run_cli(dir, "sim").exit_code == 1);      // a required argument: 106 before
    CHECK(run_cli(dir, "legs").exit_code == 1);     // a required subcommand
    CHECK(run_cli(dir, "sim --memory-limit-mib -3 x.yaml").exit_code == 1);
    CHECK(run_cli(dir, "plan --map m.yaml --start 0,0 --goal nope").exit_code == 1);
    CHECK(run_cli(dir, "--version").exit_code == 0);
    for (const char* cmd :
         {"--help", "sim --help", "plan --help", "legs eval --help", "study --help", "soak --help", "metrics --help"}) {
        INFO(cmd);
        const CliRun help = run_cli(dir, cmd);
        CHECK(help.exit_code == 0);
        CHECK_THAT(help.out,
                   Catch::Contains("Exit status: 0 success; 1 error") && Catch::Contains("2 ran, negative verdict"));
    }
}

TEST_CASE("soak: the shipped model from any folder, seeds by hash, outputs and progress") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_soak");  // outside the source tree: no models/ here
    const CliRun r =
        run_cli(dir, "soak --scenarios 2 --seed 3 --duration 2 --max-people 2 --out results --verbose", 300);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("episodes 2"));
    CHECK_THAT(r.err, Catch::Contains("soak: seed ") && Catch::Contains("2/2") &&
                          Catch::Contains("soak: 2 episodes in") && Catch::Contains("outputs in results"));
    CHECK_THAT(read_text(dir / "results/summary.txt"), Catch::Contains("leg model: ") &&
                                                           Catch::Contains("legs_default.forest") &&
                                                           Catch::Contains("episodes 2"));
    const std::string csv = read_text(dir / "results/episodes.csv");
    CHECK_THAT(csv, Catch::StartsWith("episode,seed,people,reached_goal"));
    CHECK_THAT(read_text(dir / "results/.emonav-output"), Catch::Contains("file: episodes.csv"));
    // The same folder again is replaced; a foreign non-empty folder is refused before any episode.
    fs::create_directories(dir / "mine");
    write_text(dir / "mine/keep.txt", "x");
    const CliRun refused = run_cli(dir, "soak --scenarios 200 --out mine", 30);
    CHECK(refused.exit_code == 1);
    CHECK_THAT(refused.err, Catch::Contains("emonav soak output folder: path = 'mine'"));
}

TEST_CASE("study: an empty config is an error; outputs follow the one folder rule, with progress") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_study");
    write_text(dir / "empty.yaml", "");
    write_text(dir / "cut.yaml", "# The built-in default study of `emonav study` written out (tests ch");
    for (const char* f : {"empty.yaml", "cut.yaml"}) {
        const CliRun r = run_cli(dir, std::string("study --config ") + f + " --out out", 30);
        CHECK(r.exit_code == 1);
        CHECK_THAT(r.err, Catch::Contains(f) && Catch::Contains("empty"));
    }
    write_text(dir / "one.yaml",
               "version: 1\nepisodes: 1\naccuracies: [1.0]\nbootstrap_resamples: 100\n"
               "families:\n  passing_standing:\n");
    const CliRun r = run_cli(dir, "study --config one.yaml --jobs 1 --out results", 300);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err,
               Catch::Contains("study: one.yaml: 1 episodes x 2 conditions, seed 1, families passing_standing") &&
                   Catch::Contains("study: 2 episode-conditions in") && Catch::Contains("outputs in results"));
    CHECK_THAT(read_text(dir / "results/episodes.csv"),
               Catch::Contains("min_center_distance_m,min_surface_distance_m"));
    CHECK_THAT(read_text(dir / "results/.emonav-output"), Catch::Contains("file: summary.json"));
    write_text(dir / "results/extra.csv", "x");
    const CliRun mixed = run_cli(dir, "study --config one.yaml --jobs 1 --out results", 30);
    CHECK(mixed.exit_code == 1);
    CHECK_THAT(mixed.err, Catch::Contains("holds 'extra.csv'"));
}

TEST_CASE("legs eval: undefined metrics are an error (null in JSON), never auc 0.5") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_legs_undefined");
    write_text(dir / "flat.forest", kFlatForest);
    write_text(dir / "walls.csv", scans_csv(3, "2.0", 0));  // clusters, none of them a leg
    write_text(dir / "empty.csv", scans_csv(3, "nan", 0));  // no returns: no clusters at all
    const CliRun walls = run_cli(dir, "legs eval --model flat.forest --scans walls.csv --json");
    CHECK(walls.exit_code == 1);
    const auto j = nlohmann::json::parse(walls.out);
    CHECK(j["auc"].is_null());
    CHECK(j["recall"].is_null());
    CHECK(j["positives"] == 0);
    CHECK_THAT(walls.err, Catch::Contains("legs eval: metrics undefined on these scans") &&
                              Catch::Contains("0 positive") &&
                              Catch::Contains("undefined: precision, recall, f1, auc, ap"));  // 0.5 is not > 0.5
    const CliRun empty = run_cli(dir, "legs eval --model flat.forest --scans empty.csv");
    CHECK(empty.exit_code == 1);
    CHECK_THAT(empty.out, Catch::Contains("clusters=0") && Catch::Contains("auc=n/a") && !Catch::Contains("0.5000"));
    CHECK_THAT(empty.err, Catch::Contains("nothing to score"));
}

TEST_CASE("legs eval: a bad model file is quoted with escaped bytes; a huge range says why") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_legs_bytes");
    write_text(dir / "png.forest", std::string("\x89PNG\r\n\x1a\n\x00\x01\xff", 11));
    write_text(dir / "ok.csv", scans_csv(1, "2.0", 0));
    const CliRun r = run_cli(dir, "legs eval --model png.forest --scans ok.csv");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err,
               Catch::Contains("png.forest:1: magic = '\\x89PNG'") && Catch::Contains("not an emonav forest file"));
    for (unsigned char c : r.err) CHECK((c == '\n' || (c >= 0x20 && c < 0x7f)));  // nothing raw reaches the terminal
    write_text(dir / "huge.csv", scans_csv(1, "1e300", 0));
    write_text(dir / "flat.forest", kFlatForest);
    const CliRun huge = run_cli(dir, "legs eval --model flat.forest --scans huge.csv");
    CHECK(huge.exit_code == 1);
    CHECK_THAT(huge.err, Catch::Contains("huge.csv:2: ranges = '1e300': outside the range of a 32-bit float"));
    CHECK_THAT(huge.err, !Catch::Contains("not a number"));
}

TEST_CASE("metrics: a time column that jumps is refused; --max-gap-factor 0 accepts it") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_metrics_gap");
    std::string log = "t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age\n";
    for (int k = 0; k < 20; ++k) log += std::to_string(0.1 * k) + "," + std::to_string(0.05 * k) + ",0,0,,,,,,,\n";
    write_text(dir / "jump.csv", log + "1e12,1.0,0,0,,,,,,,\n");
    const CliRun r = run_cli(dir, "metrics --trajectory jump.csv");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("jump.csv:22: t = 1000000000000") && Catch::Contains("times the log's period"));
    CHECK(run_cli(dir, "metrics --trajectory jump.csv --max-gap-factor 0").exit_code == 0);
}

TEST_CASE("distances and the goal verdict mean the same in emonav sim and emonav metrics") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_metrics_agree");
    // A standing angry adult and a child beside the robot's line; the goal at the default tolerance.
    emonav::test::write_room_scenario(dir, "pass.yaml", "pass",
                                      "people:\n  - {id: 1, emotion: angry, start: [3.0, 3.1, 0]}\n"
                                      "  - {id: 2, age: child, start: [4.2, 1.0, 0]}\n");
    REQUIRE(run_cli(dir, "sim pass.yaml --out out " + std::string(emonav::test::kFastLoop)).exit_code == 0);
    const auto sim = nlohmann::json::parse(read_text(dir / "out/pass/metrics.json"));
    const CliRun m = run_cli(dir, "metrics --trajectory out/pass/trajectory.csv --goal 5 2 --json");
    REQUIRE(m.exit_code == 0);
    const auto met = nlohmann::json::parse(m.out);
    CHECK(sim["reached_goal"] == met["reached_goal"]);
    CHECK(sim["path_length_m"].get<double>() == Approx(met["path_length_m"].get<double>()).margin(1e-6));
    CHECK(sim["min_center_distance_m"].get<double>() ==
          Approx(met["min_center_distance_m"].get<double>()).margin(1e-6));
    CHECK(sim["min_surface_distance_m"].get<double>() ==
          Approx(met["min_surface_distance_m"].get<double>()).margin(1e-4));
    CHECK(!sim.contains("min_distance_m"));
    CHECK(!met.contains("min_distance_m"));
    CHECK(sim["people"][1]["min_surface_distance_m"].get<double>() ==
          Approx(met["people"][1]["min_surface_distance_m"].get<double>()).margin(1e-4));
}
