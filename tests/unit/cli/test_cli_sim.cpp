// `emonav sim` end to end on bad inputs: every check happens before the first episode, with exit status 1
// and a message naming the file, key and value; output folders are never mixed between runs; the
// expect: block decides the exit status; progress lines off a terminal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "scenario_files.hpp"

namespace fs = std::filesystem;
using emonav::test::CliRun;
using emonav::test::kFastLoop;
using emonav::test::read_text;
using emonav::test::run_cli;
using emonav::test::scratch_dir;
using emonav::test::write_room_scenario;
using emonav::test::write_text;

namespace {

CliRun sim(const fs::path& dir, const std::string& args, int seconds = 120) {
    return run_cli(dir, "sim " + args + " " + kFastLoop, seconds);
}

}  // namespace

TEST_CASE("sim: an unwritable --out is refused before any episode runs") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_out_unwritable");
    // A scenario that would run for a long time (the goal walled off, 3000 s limit): a command that
    // returns at once with it has checked before running.
    write_text(dir / "long.yaml",
               "name: long\nduration: 3000\nworld:\n  bounds: [0, 0, 6, 4]\n"
               "  obstacles:\n    - box: {center: [3.0, 2.0], size: [0.2, 3.8]}\n"
               "robot:\n  start: [1.0, 2.0, 0]\n  goal: [5.0, 2.0]\n");
    write_text(dir / "afile", "not a folder\n");
    const CliRun r = sim(dir, "long.yaml --out afile/results", 30);
    CHECK(r.exit_code == 1);  // not 124: nothing ran for 3000 simulated seconds
    CHECK_THAT(r.err, Catch::Contains("emonav sim output folder: path = 'afile/results'") &&
                          Catch::Contains("cannot create the folder"));
    CHECK_THAT(r.err, !Catch::Contains("goal"));
    // A folder path that is a file, and a --record-scans file in a missing folder.
    const CliRun f = sim(dir, "long.yaml --out afile", 30);
    CHECK(f.exit_code == 1);
    CHECK_THAT(f.err, Catch::Contains("exists and is not a folder"));
    const CliRun s = sim(dir, "long.yaml --record-scans no/such/folder/scans.csv", 30);
    CHECK(s.exit_code == 1);
    CHECK_THAT(s.err, Catch::Contains("--record-scans: path = 'no/such/folder/scans.csv'") &&
                          Catch::Contains("does not exist"));
    CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("sim: two scenarios with the same name are refused, naming both files") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_duplicate_names");
    write_room_scenario(dir, "first.yaml", "room");
    write_room_scenario(dir, "second.yaml", "room");
    const CliRun r = sim(dir, "first.yaml second.yaml --out out");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("second.yaml: name = 'room'") && Catch::Contains("first.yaml"));
    CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("sim: an earlier run's folder is replaced whole; any other non-empty folder is refused") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_output_rule");
    write_room_scenario(dir, "a.yaml", "alpha");
    write_room_scenario(dir, "b.yaml", "beta");
    REQUIRE(sim(dir, "a.yaml --out out").exit_code == 0);
    REQUIRE(fs::exists(dir / "out/alpha/metrics.json"));
    CHECK_THAT(read_text(dir / "out/.emonav-output"),
               Catch::Contains("state: complete") && Catch::Contains("file: alpha/metrics.json"));
    // The second run replaces the first one's folder whole: no alpha/ beside beta's summary.
    REQUIRE(sim(dir, "b.yaml --out out").exit_code == 0);
    CHECK(!fs::exists(dir / "out/alpha"));
    CHECK(fs::exists(dir / "out/beta/metrics.json"));
    CHECK_THAT(read_text(dir / "out/summary.md"), Catch::Contains("beta") && !Catch::Contains("alpha"));
    // A file emonav did not write: refused, nothing removed.
    write_text(dir / "out/notes.txt", "mine\n");
    const CliRun foreign = sim(dir, "a.yaml --out out");
    CHECK(foreign.exit_code == 1);
    CHECK_THAT(foreign.err, Catch::Contains("holds 'notes.txt'"));
    CHECK(fs::exists(dir / "out/beta/metrics.json"));
    CHECK(fs::exists(dir / "out/notes.txt"));
    // A non-empty folder without the marker: refused.
    fs::create_directories(dir / "mine");
    write_text(dir / "mine/data.csv", "1\n");
    const CliRun unmarked = sim(dir, "a.yaml --out mine");
    CHECK(unmarked.exit_code == 1);
    CHECK_THAT(unmarked.err, Catch::Contains("was not written by emonav"));
    CHECK(fs::exists(dir / "mine/data.csv"));
    // An interrupted run's folder (marker still `running`) is emonav's alone: replaced.
    fs::create_directories(dir / "cut/alpha");
    write_text(dir / "cut/.emonav-output", "emonav output folder (written by emonav sim)\nstate: running\n");
    write_text(dir / "cut/alpha/trajectory.csv", "t\n");
    REQUIRE(sim(dir, "b.yaml --out cut").exit_code == 0);
    CHECK(!fs::exists(dir / "cut/alpha"));
    CHECK(fs::exists(dir / "cut/beta/metrics.json"));
}

TEST_CASE("sim: bodies overlapping at t = 0 are refused, naming both and the overlap") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_overlap");
    struct Case {
        const char* extra;
        const char* words;
    };
    const Case cases[] = {
        {"people:\n  - {id: 7, start: [1.1, 2.0, 0]}\n", "robot and people[0] (id 7) overlap by 0.450 m"},
        {"people:\n  - {id: 1, start: [3, 1, 0]}\n  - {id: 2, start: [3.3, 1, 0]}\n",
         "people[0] (id 1) and people[1] (id 2) overlap by 0.200 m"},
    };
    for (const Case& c : cases) {
        INFO(c.extra);
        write_room_scenario(dir, "s.yaml", "s", c.extra);
        const CliRun r = sim(dir, "s.yaml --out out");
        CHECK(r.exit_code == 1);
        CHECK_THAT(r.err, Catch::Contains("s.yaml: ") && Catch::Contains(c.words) && Catch::Contains("t = 0"));
    }
    // The robot inside a box, and against the wall along the bounds.
    write_text(dir / "box.yaml",
               "name: box\nworld:\n  bounds: [0, 0, 6, 4]\n  obstacles:\n"
               "    - box: {center: [1.2, 2.0], size: [0.4, 0.4]}\nrobot:\n  start: [1.0, 2.0, 0]\n"
               "  goal: [5.0, 2.0]\n");
    const CliRun box = sim(dir, "box.yaml --out out");
    CHECK(box.exit_code == 1);
    CHECK_THAT(box.err, Catch::Contains("robot and world.obstacles[0] overlap by 0.300 m"));
    write_text(dir / "wall.yaml",
               "name: wall\nworld:\n  bounds: [0, 0, 6, 4]\nrobot:\n  start: [0.1, 2.0, 0]\n"
               "  goal: [5.0, 2.0]\n");
    const CliRun wall = sim(dir, "wall.yaml --out out");
    CHECK(wall.exit_code == 1);
    CHECK_THAT(wall.err, Catch::Contains("robot and the wall along world.bounds overlap by 0.200 m"));
    CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("sim: a world too large for memory is refused at once, naming the estimate and the key") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_memory");
    // The case: 1000 m x 1000 m at 0.05 m ran 142 s and took 6.6 GB.
    write_text(dir / "huge.yaml",
               "name: huge\nworld:\n  bounds: [0, 0, 1000, 1000]\n  resolution: 0.05\n"
               "robot:\n  start: [1, 1, 0]\n  goal: [999, 999]\n");
    const CliRun r = sim(dir, "huge.yaml --out out", 30);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("huge.yaml: memory estimate: needs about 6") &&
                          Catch::Contains("above the limit of 2048 MiB") &&
                          Catch::Contains("runner.memory_limit_mib") && Catch::Contains("--memory-limit-mib"));
    CHECK_THAT(r.err, !Catch::Contains("unexpected"));
    // A lower limit from the command line refuses a world the default accepts.
    write_room_scenario(dir, "room.yaml", "room");
    const CliRun low = sim(dir, "room.yaml --out out --memory-limit-mib 5");
    CHECK(low.exit_code == 1);
    CHECK_THAT(low.err, Catch::Contains("above the limit of 5 MiB"));
    // The scenario's override wins over the command line.
    write_room_scenario(dir, "raised.yaml", "raised", "overrides:\n  runner.memory_limit_mib: 64\n");
    CHECK(sim(dir, "raised.yaml --out out --memory-limit-mib 5").exit_code == 0);
}

TEST_CASE("sim: the expect block sets the exit status; misspelt keys are refused at load") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_expect");
    write_room_scenario(dir, "pass.yaml", "pass", "expect:\n  reached_goal: true\n  max_collisions: 0\n");
    write_room_scenario(dir, "fail.yaml", "fail", "expect:\n  reached_goal: false\n  max_sii_above: 0.5\n");
    write_room_scenario(dir, "typo.yaml", "typo", "expect:\n  reached_gaol: true\n");
    const CliRun ok = sim(dir, "pass.yaml --out out");
    CHECK(ok.exit_code == 0);
    CHECK_THAT(ok.err, Catch::Contains("expectations met"));
    const CliRun failed = sim(dir, "pass.yaml fail.yaml --out out");
    CHECK(failed.exit_code == 2);
    CHECK_THAT(failed.err, Catch::Contains("fail: expectation FAILED: max_sii_above 0.5: got 0.0000") &&
                               Catch::Contains("reached_goal false: got true"));
    CHECK_THAT(failed.err, !Catch::Contains("pass: expectation FAILED"));
    CHECK_THAT(read_text(dir / "out/summary.md"),
               Catch::Contains("## Expectations not met") && Catch::Contains("fail: FAILED"));
    CHECK(fs::exists(dir / "out/fail/metrics.json"));  // the outputs are written all the same
    CHECK(sim(dir, "fail.yaml --out out --no-expect").exit_code == 0);
    const CliRun typo = sim(dir, "typo.yaml --out out");
    CHECK(typo.exit_code == 1);
    CHECK_THAT(typo.err, Catch::Contains("typo.yaml: expect.reached_gaol = 'reached_gaol': unknown key (allowed:"));
    // shorter_than a scenario that is not in the run is skipped, and says so.
    write_room_scenario(dir, "ref.yaml", "ref", "expect:\n  shorter_than: elsewhere\n");
    const CliRun skipped = sim(dir, "ref.yaml --out out");
    CHECK(skipped.exit_code == 0);
    CHECK_THAT(skipped.err,
               Catch::Contains("expectation skipped: shorter_than elsewhere") && Catch::Contains("not in this run"));
}

TEST_CASE("sim: off a terminal, a line per scenario and where the outputs went") {
    EMONAV_SKIP_WITHOUT_CLI();
    const fs::path dir = scratch_dir("cli_sim_progress");
    write_room_scenario(dir, "a.yaml", "alpha");
    write_room_scenario(dir, "b.yaml", "beta");
    const CliRun r = sim(dir, "a.yaml b.yaml --out results");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains("sim: alpha: goal reached at") && Catch::Contains("1/2") &&
                          Catch::Contains("sim: beta: goal reached at") && Catch::Contains("2/2") &&
                          Catch::Contains("ETA"));
    CHECK_THAT(r.err, Catch::Contains("sim: 2 scenarios in ") && Catch::Contains("outputs in results"));
    CHECK(r.err.find('\r') == std::string::npos);  // no bar off a terminal
}
