// `emonav metrics` end to end, when the CLI has been built beside the tests.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

TEST_CASE("emonav metrics prints JSON and reports bad rows with their line") {
    const fs::path exe = emonav::test::binary_dir() / "bin" / "emonav";
    if (!fs::exists(exe)) {
        WARN("skipped: build the emonav_cli target first");
        return;
    }
    const fs::path dir = emonav::test::binary_dir() / "test_tmp" / "cli_metrics";
    fs::create_directories(dir);
    const std::string header =
        "t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age\n";
    {
        std::ofstream good(dir / "good.csv");
        good << header << "0,0,0,0,1,2,0,0,0,angry,adult\n1,1,0,0,1,2,0,0,0,angry,adult\n2,1.5,0,0,,,,,,,\n";
        std::ofstream bad(dir / "bad.csv");
        bad << header << "0,0,0,0,1,2,0,0,0,angry,adult\n1,1,0,0,1,2,nan,0,0,angry,adult\n";
    }
    const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
    int rc = std::system(("\"" + exe.string() + "\" metrics --trajectory \"" + (dir / "good.csv").string() +
                          "\" --json --goal 1.5 0 > \"" + out + "\" 2> \"" + err + "\"")
                             .c_str());
    REQUIRE(rc == 0);
    const nlohmann::json j = nlohmann::json::parse(slurp(out));
    CHECK(j["reached_goal"] == true);
    CHECK(j["path_length_m"].get<double>() == Approx(1.5));
    CHECK(j["sii_threshold"].get<double>() == 0.14);
    CHECK(j["psych_violation"] == true);
    rc = std::system(("\"" + exe.string() + "\" metrics --trajectory \"" + (dir / "bad.csv").string() + "\" > \"" +
                      out + "\" 2> \"" + err + "\"")
                         .c_str());
    CHECK(rc != 0);
    CHECK_THAT(slurp(err), Catch::Contains("bad.csv:3") && Catch::Contains("person_y"));
    rc = std::system(("\"" + exe.string() + "\" metrics --trajectory \"" + (dir / "missing.csv").string() + "\" > \"" +
                      out + "\" 2> \"" + err + "\"")
                         .c_str());
    CHECK(rc != 0);
    CHECK_THAT(slurp(err), Catch::Contains("cannot open"));
}
