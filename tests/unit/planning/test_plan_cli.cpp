// `emonav plan` end to end: spawns build/bin/emonav on a map written with save_map (skips when the CLI is
// not built).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "emonav/costmap/map_io.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using emonav::costmap::Costmap2D;

namespace {

struct Run {
    int exit_code = -1;
    std::string out;
    std::string err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Run run_cli(const fs::path& dir, const std::string& args) {
    const fs::path exe = emonav::test::binary_dir() / "bin" / "emonav";
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = "'" + exe.string() + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Run r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

/// A 6 x 4 m room at 0.05 m (origin (-1, -0.5)) with a wall at x = 3 m from the bottom up to y = 2.5 m,
/// and a closed box spanning x 4.0 .. 4.85 m, y 2.0 .. 2.85 m.
fs::path write_map(const fs::path& dir) {
    Costmap2D map(120, 80, 0.05, emonav::core::Vec2(-1.0, -0.5));
    for (unsigned y = 0; y < 60; ++y) map.set_cost(80, y, emonav::costmap::cost::lethal);
    for (unsigned i = 0; i <= 16; ++i) {
        map.set_cost(100 + i, 50, emonav::costmap::cost::lethal);
        map.set_cost(100 + i, 66, emonav::costmap::cost::lethal);
        map.set_cost(100, 50 + i, emonav::costmap::cost::lethal);
        map.set_cost(116, 50 + i, emonav::costmap::cost::lethal);
    }
    const fs::path yaml = dir / "room.yaml";
    emonav::costmap::save_map(map, yaml.string());
    return yaml;
}

}  // namespace

TEST_CASE("emonav plan prints one JSON object and exits 0 on a path") {
    const fs::path exe = emonav::test::binary_dir() / "bin" / "emonav";
    if (!fs::exists(exe)) {
        WARN("skipped: the emonav CLI is not built");
        return;
    }
    const fs::path dir = fs::temp_directory_path() / ("emonav_plan_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path yaml = write_map(dir);

    Run r = run_cli(dir, "plan --map '" + yaml.string() + "' --start 0,0 --goal 4,0.5 --json");
    CHECK(r.exit_code == 0);
    INFO(r.out << r.err);
    CHECK(r.out.find("\"status\":\"ok\"") != std::string::npos);
    for (const char* key : {"\"length_m\":", "\"cost\":", "\"expanded\":", "\"time_ms\":", "\"path\":[[0.0,0.0],"})
        CHECK(r.out.find(key) != std::string::npos);
    CHECK(r.out.find("[4.0,0.5]]") != std::string::npos);      // ends at the goal
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);  // exactly one line, one object
    CHECK(r.out.front() == '{');
    // Around the wall's end at y = 2.5 m, clear of its inscribed zone (y >= 2.775 m at x = 3.025 m).
    const auto at = r.out.find("\"length_m\":");
    const double length = std::stod(r.out.substr(at + 11));
    CHECK(length > std::hypot(3.025, 2.775) + std::hypot(0.975, 2.275));
    CHECK(length < 8.0);

    // Human summary.
    r = run_cli(
        dir, "plan --map '" + yaml.string() + "' --start 0,0 --goal 4,0.5 --robot-radius 0.2 --inflation-radius 0.4");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("status: ok") != std::string::npos);

    // No path (inside the closed box): status printed, exit 2.
    r = run_cli(dir, "plan --map '" + yaml.string() + "' --start 0,0 --goal 4.42,2.42 --json");
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("\"status\":\"no_path\"") != std::string::npos);
    // Goal off the map.
    r = run_cli(dir, "plan --map '" + yaml.string() + "' --start 0,0 --goal 40,0.5 --json");
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("goal_off_map") != std::string::npos);

    // Errors: stderr and exit 1.
    r = run_cli(dir, "plan --map '" + (dir / "missing.yaml").string() + "' --start 0,0 --goal 4,0.5");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("missing.yaml") != std::string::npos);
    r = run_cli(dir, "plan --map '" + yaml.string() + "' --start 0,abc --goal 4,0.5");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("--start") != std::string::npos);
    r = run_cli(dir, "plan --map '" + yaml.string() + "' --start 0,0,0,0 --goal 4,0.5");
    CHECK(r.exit_code == 1);
    r = run_cli(dir, "plan --map '" + yaml.string() + "' --start 0,0 --goal 4,0.5 --robot-radius 0.6");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("--inflation-radius") != std::string::npos);
    std::ofstream(dir / "bad.yaml") << "image: room.pgm\nresolution: -1\n";
    r = run_cli(dir, "plan --map '" + (dir / "bad.yaml").string() + "' --start 0,0 --goal 4,0.5");
    CHECK(r.exit_code == 1);
    CHECK_FALSE(r.err.empty());
    fs::remove_all(dir);
}
