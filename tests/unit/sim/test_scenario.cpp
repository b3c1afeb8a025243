// Scenario YAML: the shipped scenarios load; unknown keys and bad values name the key and the file.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "emonav/perception/scan_csv.hpp"
#include "emonav/sim.hpp"
#include "emonav_harness/expectations.hpp"
#include "test_paths.hpp"

using namespace emonav;

namespace {
const char* kMinimal = R"(
name: t
world: {bounds: [0, 0, 5, 5]}
robot: {start: [1, 1, 0], goal: [4, 4]}
)";

std::string error_of(const std::string& text) {
    try {
        sim::parse_scenario(text, "bad.yaml");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("every shipped scenario loads and builds a world") {
    int count = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(test::source_dir() / "examples/scenarios")) {
        if (entry.path().extension() != ".yaml") continue;
        INFO(entry.path());
        const sim::Scenario s = sim::load_scenario(entry.path().string());
        sim::World w(s);
        w.step({});
        CHECK(!sim::load_expectations(entry.path().string()).empty());  // every one is a regression test
        ++count;
    }
    CHECK(count >= 10);
}

TEST_CASE("a minimal scenario gets the documented defaults") {
    const sim::Scenario s = sim::parse_scenario(kMinimal, "min.yaml");
    CHECK(s.name == "t");
    CHECK(s.seed == 1);
    CHECK(s.duration == 60.0);
    CHECK(s.laser.beams == 720);
    CHECK(s.pepper.max_linear == 0.55);
    CHECK(s.people.empty());
}

TEST_CASE("the paper scenarios put the person within 1 m of the straight line") {
    for (const char* n : {"happy_known", "happy_unknown", "angry_known", "angry_unknown", "neutral"}) {
        const auto s =
            sim::load_scenario((test::source_dir() / "examples/scenarios/paper" / (std::string(n) + ".yaml")).string());
        REQUIRE(s.people.size() == 1);
        const core::Vec2 a = s.robot_start.position, b = s.goal.position, p = s.people[0].start.position;
        const core::Vec2 e = (b - a).normalized();
        const double off = std::abs(e.x() * (p - a).y() - e.y() * (p - a).x());
        CHECK(off < 1.0);
        CHECK(s.people[0].behaviour == sim::Behaviour::standing);
    }
}

TEST_CASE("people fields parse") {
    const sim::Scenario s = sim::parse_scenario(std::string(kMinimal) + R"(
people:
  - {id: 3, emotion: angry, emotion_known: false, age: child, behaviour: social_force, start: [2, 2, 1.0],
     waypoints: [[3, 3], [4, 2]], speed: 0.8, loop: true}
laser: {preset: pepper, noise_std: 0}
overrides: {dwa.max_vx: 0.4}
)",
                                                "p.yaml");
    REQUIRE(s.people.size() == 1);
    const auto& p = s.people[0];
    CHECK(p.id == 3);
    CHECK(p.emotion == proxemics::Emotion::angry);
    CHECK_FALSE(p.emotion_known);
    CHECK(p.age == proxemics::AgeGroup::child);
    CHECK(p.behaviour == sim::Behaviour::social_force);
    CHECK(p.waypoints.size() == 2);
    CHECK(p.loop);
    CHECK(p.speed == 0.8);
    CHECK(p.body.leg_radius == Approx(0.045));
    CHECK(s.laser.beams == 61);
    CHECK(s.laser.noise_std == 0.0);
    CHECK(s.overrides.at("dwa.max_vx") == "0.4");
}

TEST_CASE("unknown keys and bad values are errors naming the file and the key") {
    auto has = [](const std::string& msg, const std::string& part) {
        INFO(msg);
        CHECK(msg.find(part) != std::string::npos);
    };
    has(error_of(std::string(kMinimal) + "colour: red\n"), "bad.yaml");
    has(error_of(std::string(kMinimal) + "colour: red\n"), "colour");
    has(error_of(std::string(kMinimal) + "people: [{id: 1, emotion: sad, start: [1, 2]}]\n"), "people[0].emotion");
    has(error_of(std::string(kMinimal) + "people: [{id: 1, age: teen, start: [1, 2]}]\n"), "people[0].age");
    has(error_of(std::string(kMinimal) + "people: [{id: 1, start: [1, 2], hat: 1}]\n"), "people[0].hat");
    has(error_of(std::string(kMinimal) + "people: [{id: 1, behaviour: waypoints, start: [1, 2]}]\n"),
        "people[0].waypoints");
    has(error_of(std::string(kMinimal) + "people: [{id: 1, start: [1, 2]}, {id: 1, start: [2, 2]}]\n"), "duplicate id");
    has(error_of(std::string(kMinimal) + "people: [{id: 1, start: [9, 2]}]\n"), "people[0].start");
    has(error_of(std::string(kMinimal) + "laser: sparse\n"), "preset");
    has(error_of(std::string(kMinimal) + "laser: {beams: 1}\n"), "laser.beams");
    has(error_of(std::string(kMinimal) + "duration: -1\n"), "duration");
    has(error_of(std::string(kMinimal) + "seed: abc\n"), "seed");
    has(error_of("name: t\nrobot: {start: [1, 1], goal: [2, 2]}\n"), "world");
    has(error_of("name: t\nworld: {bounds: [0, 0, 5, 5]}\nrobot: {start: [1, 1]}\n"), "robot.goal");
    has(error_of("name: t\nworld: {bounds: [5, 0, 0, 5]}\nrobot: {start: [1, 1], goal: [2, 2]}\n"), "world.bounds");
    has(error_of("name: t\nworld: {bounds: [0, 0, 5, 5], obstacles: [{polygon: [[0, 0], [1, 1], [2, 2]]}]}\n"
                 "robot: {start: [1, 1], goal: [2, 2]}\n"),
        "polygon");
    has(error_of(std::string(kMinimal) + "seed: 3\nseed: 4\n"), "duplicate key");
    has(error_of("name: t\nworld: {bounds: [0, 0, 5, 5], furniture: [{type: sofa, center: [1, 1]}]}\n"
                 "robot: {start: [1, 1], goal: [2, 2]}\n"),
        "furniture[0].type");
    has(error_of("name: [unclosed\n"), "malformed YAML");
    has(error_of("name: 'a b'\nworld: {bounds: [0, 0, 5, 5]}\nrobot: {start: [1, 1], goal: [2, 2]}\n"), "name");
    CHECK_THROWS_AS(sim::load_scenario("/nonexistent/x.yaml"), Error);
}

TEST_CASE("the simulator writes scans in the shared format, losslessly") {
    const auto path = std::filesystem::temp_directory_path() / "emonav_test_scans.csv";
    sim::Scenario s =
        sim::parse_scenario(std::string(kMinimal) + "people: [{id: 1, start: [2.5, 1, 3.14159]}]\n", "c.yaml");
    sim::World w(s);
    core::LaserScan scan;
    sim::BeamLabels labels;
    {
        perception::ScanCsvWriter writer(path.string());
        w.laser_scan(scan, &labels);
        writer.write("emonav_sim", "c.yaml", "/scan", 0, w.time(), scan, labels);
        auto short_labels = labels;
        short_labels.pop_back();
        CHECK_THROWS_AS(writer.write("emonav_sim", "c.yaml", "/scan", 1, w.time(), scan, short_labels), Error);
        CHECK(writer.rows() == 1);
        writer.flush();
    }
    std::ifstream in(path);
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    CHECK(header ==
          "dataset,file,topic,scan_id,stamp,angle_min,angle_increment,range_min,range_max,n_beams,ranges,labels");
    std::vector<std::string> cols;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
    REQUIRE(cols.size() == 12);
    CHECK(cols[9] == "720");
    std::stringstream rs(cols[10]), ls(cols[11]);
    int n = 0, legs = 0;
    for (std::string r, l; rs >> r && ls >> l; ++n) {
        if (r == "nan") CHECK(l == "-1");
        else CHECK((l == "0" || l == "1"));
        legs += l == "1";
    }
    CHECK(n == 720);
    CHECK(legs > 0);
    // Read back: every valid range bit for bit, the header numbers exactly, the rejected row absent.
    const auto back = perception::read_scans_csv(path.string());
    REQUIRE(back.size() == 1);
    CHECK(back[0].scan.angle_min == scan.angle_min);
    CHECK(back[0].scan.angle_increment == scan.angle_increment);
    CHECK(back[0].scan.range_min == scan.range_min);
    CHECK(back[0].stamp == w.time());
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (scan.is_valid(i)) CHECK(back[0].scan.ranges[i] == scan.ranges[i]);
        else CHECK(std::isnan(back[0].scan.ranges[i]));
        CHECK(back[0].labels[i] == labels[i]);
    }
    std::filesystem::remove(path);
}

TEST_CASE("fuzz regression: a non-scalar mapping key is an error naming the file") {
    // Found by fuzz/fuzz_scenario.cpp: yaml-cpp's conversion exception escaped from the key check.
    const std::string complex_key = std::string(kMinimal) + "? [start_delay, 2.0]\n: 1\n";
    CHECK_THAT(error_of(complex_key), Catch::Contains("bad.yaml") && Catch::Contains("keys must be plain names"));
    const std::string nested =
        std::string(kMinimal) + "people:\n  - id: 1\n    emotion: happy\n    ? {a: 1}\n    : 2\n    start: [2, 2]\n";
    CHECK_THAT(error_of(nested), Catch::Contains("bad.yaml") && Catch::Contains("people[0]"));
}

TEST_CASE("load_scenario refuses a folder") {
    const auto dir = emonav::test::binary_dir() / "test_scratch" / "scenario_folder.yaml";
    std::filesystem::create_directories(dir);
    CHECK_THROWS_WITH(sim::load_scenario(dir.string()), Catch::Contains("not a regular file"));
}
