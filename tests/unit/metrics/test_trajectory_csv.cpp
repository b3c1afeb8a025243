#include <catch2/catch.hpp>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "emonav/metrics/metrics_json.hpp"
#include "emonav/metrics/trajectory_csv.hpp"

namespace m = emonav::metrics;
using emonav::core::Pose2;
using emonav::core::Vec2;

namespace {
const std::string kHeader = "t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age\n";

m::Trajectory parse(const std::string& text) {
    std::istringstream in(text);
    return m::parse_trajectory_csv(in, "log.csv");
}

std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const emonav::Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("Trajectory CSV parses steps people and empty steps") {
    const m::Trajectory tr = parse(kHeader +
                                   "# comment\n"
                                   "0,0,0,0,1,3,0.5,-0.5,0,angry,adult\n"
                                   "0,0,0,0,2,4,-1,0,0,happy,child\r\n"
                                   "\n"
                                   "0.1,0.03,0,0.1,,,,,,,\n"
                                   "0.2,0.06,0,0.1,2,4,-1,0,0,happy,child\n");
    REQUIRE(tr.steps.size() == 3);
    CHECK(tr.steps[0].people.size() == 2);
    CHECK(tr.steps[0].people[0].emotion == emonav::proxemics::Emotion::angry);
    CHECK(tr.steps[0].people[1].age == emonav::proxemics::AgeGroup::child);
    CHECK(tr.steps[0].people[0].velocity.x() == -0.5);
    CHECK(tr.steps[1].people.empty());
    CHECK(tr.steps[1].robot.yaw == 0.1);
    CHECK(tr.steps[2].people.at(0).id == 2);
}

TEST_CASE("Trajectory CSV columns may come in any order") {
    const m::Trajectory tr = parse(
        "age,emotion,person_vy,person_vx,person_y,person_x,person_id,robot_yaw,robot_y,robot_x,t\n"
        "elderly,neutral,0,0,2,1,5,0,0,0,0\n");
    REQUIRE(tr.steps.size() == 1);
    CHECK(tr.steps[0].people[0].position.isApprox(Vec2(1, 2)));
    CHECK(tr.steps[0].people[0].age == emonav::proxemics::AgeGroup::elderly);
}

TEST_CASE("Trajectory CSV round-trips through the writer exactly") {
    m::Trajectory tr;
    for (int k = 0; k < 5; ++k) {
        m::TrajectoryStep s;
        s.t = 0.1 * k + 1.0 / 3.0;
        s.robot = Pose2(0.123456789 * k, -0.3, 0.7 / 3.0);
        if (k != 2) {
            emonav::proxemics::Person p;
            p.id = 4;
            p.position = Vec2(1.0 / 7.0, 2.0);
            p.velocity = Vec2(-0.1, 1e-17);
            p.emotion = emonav::proxemics::Emotion::happy;
            s.people.push_back(p);
        }
        tr.steps.push_back(s);
    }
    std::ostringstream out;
    m::write_trajectory_csv(out, tr);
    const m::Trajectory back = parse(out.str());
    REQUIRE(back.steps.size() == 5);
    for (std::size_t k = 0; k < 5; ++k) {
        CHECK(back.steps[k].t == tr.steps[k].t);
        CHECK(back.steps[k].robot.x() == tr.steps[k].robot.x());
        CHECK(back.steps[k].robot.yaw == tr.steps[k].robot.yaw);
        REQUIRE(back.steps[k].people.size() == tr.steps[k].people.size());
        for (std::size_t i = 0; i < back.steps[k].people.size(); ++i) {
            CHECK(back.steps[k].people[i].position == tr.steps[k].people[i].position);
            CHECK(back.steps[k].people[i].velocity == tr.steps[k].people[i].velocity);
        }
    }
    CHECK(out.str().find(",,,,,,\n") != std::string::npos);
}

TEST_CASE("Trajectory CSV writes HumanState steps") {
    std::ostringstream out;
    m::write_trajectory_csv_header(out);
    m::HumanState h;
    h.id = 9;
    h.position = Vec2(0.5, 0.25);
    h.emotion = emonav::proxemics::Emotion::angry;
    h.age = emonav::proxemics::AgeGroup::elderly;
    m::write_trajectory_csv_step(out, 0.0, Pose2(0, 0, 0), std::vector<m::HumanState>{h});
    m::write_trajectory_csv_step(out, 0.1, Pose2(0, 0, 0), std::vector<m::HumanState>{});
    const m::Trajectory back = parse(out.str());
    REQUIRE(back.steps.size() == 2);
    CHECK(back.steps[0].people.at(0).age == emonav::proxemics::AgeGroup::elderly);
    CHECK(back.steps[1].people.empty());
    h.position.x() = NAN;
    std::ostringstream bad;
    CHECK_THROWS_AS(m::write_trajectory_csv_step(bad, 0.2, Pose2(0, 0, 0), std::vector<m::HumanState>{h}),
                    emonav::Error);
    CHECK(bad.str().empty());
}

TEST_CASE("Trajectory CSV bad input names the line") {
    CHECK_THAT(error_of(""), Catch::Contains("empty"));
    CHECK_THAT(error_of(kHeader), Catch::Contains("no data rows"));
    CHECK_THAT(
        error_of(
            "t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion\n0,0,0,0,,,,,,\n"),
        Catch::Contains("missing column") && Catch::Contains("age"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,3,0.5,0,0,angry,adult\n0.1,0,0,0,1,nan,0.5,0,0,angry,adult\n"),
               Catch::Contains("log.csv:3") && Catch::Contains("person_x"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,3,0.5,0,0,angry\n"),
               Catch::Contains("log.csv:2") && Catch::Contains("field count"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,3,0.5,0,0,furious,adult\n"),
               Catch::Contains("log.csv:2") && Catch::Contains("furious"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,3,0.5,0,0,angry,teen\n"), Catch::Contains("teen"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,3,0.5,0,0,angry,adult\n0,0.1,0,0,2,3,0.5,0,0,angry,adult\n"),
               Catch::Contains("log.csv:3") && Catch::Contains("robot pose"));
    CHECK_THAT(error_of(kHeader + "1,0,0,0,1,3,0.5,0,0,angry,adult\n0.5,0,0,0,1,3,0.5,0,0,angry,adult\n"),
               Catch::Contains("log.csv:3") && Catch::Contains("increase"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,3,0.5,0,0,angry,adult\n0,0,0,0,1,3,0.5,0,0,angry,adult\n"),
               Catch::Contains("duplicate"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,,,,,,,\n0,0,0,0,1,3,0.5,0,0,angry,adult\n"), Catch::Contains("only row"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1,,0.5,0,0,angry,adult\n"), Catch::Contains("person fields"));
    CHECK_THAT(error_of(kHeader + "0,0,0,0,1.5,3,0.5,0,0,angry,adult\n"), Catch::Contains("person_id"));
    CHECK_THAT(error_of(kHeader + "0,0x,0,0,1,3,0.5,0,0,angry,adult\n"), Catch::Contains("robot_x"));
    CHECK_THAT(error_of(kHeader + "inf,0,0,0,1,3,0.5,0,0,angry,adult\n"), Catch::Contains("finite"));
    CHECK_THAT(
        error_of("t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age,extra\n"),
        Catch::Contains("unknown column"));
    CHECK_THROWS_AS(m::read_trajectory_csv("does/not/exist.csv"), emonav::Error);
}

TEST_CASE("Evaluating a log and writing JSON") {
    const m::Trajectory tr = parse(kHeader +
                                   "0,0,0,0,1,2,0,0,0,angry,adult\n"
                                   "1,1,0,0,1,2,0,0,0,angry,adult\n"
                                   "2,1.5,0,0,,,,,,,\n");
    m::EpisodeParams p;
    p.name = "unit";
    p.has_goal = true;
    p.goal = Vec2(1.5, 0.0);
    std::vector<m::SiiSample> series;
    const m::EpisodeMetrics e = m::evaluate_trajectory(tr, p, &series);
    CHECK(series.size() == 3);
    CHECK(e.reached_goal);
    CHECK(e.path_length_m == Approx(1.5));
    CHECK(e.max_sii_true == Approx(std::exp(-2.0 / 2.25)));
    CHECK(e.time_above_comfort_true_s == Approx(1.0));  // SII at d = 1 is 0.41 > 0.14 over [1, 2]
    const nlohmann::json j = nlohmann::json::parse(m::to_json(e));
    CHECK(j["name"] == "unit");
    CHECK(j["reached_goal"] == true);
    CHECK(j["collisions"] == 0);
    CHECK(j["time_s"].get<double>() == Approx(2.0));
    CHECK(j["path_length_m"].get<double>() == Approx(1.5));
    // Both distances under their own names (as in emonav sim): centre 1.0 m; surface 1.0 - robot 0.30 -
    // an adult's body 0.25 (metrics::BodyRadiusTable) = 0.45 m.
    CHECK(j["min_center_distance_m"].get<double>() == Approx(1.0));
    CHECK(j["min_surface_distance_m"].get<double>() == Approx(0.45).margin(1e-4));
    CHECK(!j.contains("min_distance_m"));
    CHECK(j["max_sii"].get<double>() == Approx(e.max_sii_true));
    CHECK(j["sii_threshold"].get<double>() == 0.14);
    CHECK(j["time_above_sii_threshold_s"].get<double>() == Approx(1.0));
    CHECK(j["psych_violation"] == true);
    CHECK(j["phys_violation"] == false);
    CHECK(j["people"].size() == 1);
    // No people: infinities become null.
    const nlohmann::json empty = nlohmann::json::parse(m::to_json(m::EpisodeRecorder().metrics(), -1));
    CHECK(empty["min_center_distance_m"].is_null());
    CHECK(empty["min_surface_distance_m"].is_null());
    CHECK(empty["time_to_goal_s"].is_null());
    CHECK(nlohmann::json::parse(m::to_json(std::vector<m::EpisodeMetrics>{e, e})).size() == 2);
}

TEST_CASE("Trajectory CSV refuses a time column that jumps far beyond the log's period") {
    std::string log = kHeader;
    for (int k = 0; k < 10; ++k) log += std::to_string(0.1 * k) + "," + std::to_string(0.1 * k) + ",0,0,,,,,,,\n";
    REQUIRE_NOTHROW(parse(log));
    // A jump to 1e12 s on line 12 (the 11th step): named with the gap and the period.
    const std::string jumped = log + "1e12,1,0,0,,,,,,,\n";
    const std::string msg = error_of(jumped);
    CHECK_THAT(msg, Catch::Contains("log.csv:12: t = 1000000000000") && Catch::Contains("jumps 1e+12 s") &&
                        Catch::Contains("max_gap_factor = 100") && Catch::Contains("period 0.1 s"));
    // A pause of 96 periods is accepted; 102 is not; 0 disables the check.
    CHECK_NOTHROW(parse(log + "10.5,1,0,0,,,,,,,\n"));
    CHECK_THAT(error_of(log + "11.1,1,0,0,,,,,,,\n"), Catch::Contains("log.csv:12: t"));
    m::TrajectoryReadParams off;
    off.max_gap_factor = 0.0;
    std::istringstream in(jumped);
    CHECK(m::parse_trajectory_csv(in, "log.csv", off).steps.size() == 11);
    // Two steps have one interval: nothing to compare it with.
    CHECK_NOTHROW(parse(kHeader + "0,0,0,0,,,,,,,\n1e12,1,0,0,,,,,,,\n"));
    // Bad factors are refused.
    m::TrajectoryReadParams bad;
    bad.max_gap_factor = 0.5;
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("max_gap_factor = 0.5"));
    // A number beyond the double range says so instead of "not a number".
    CHECK_THAT(error_of(kHeader + "0,1e400,0,0,,,,,,,\n"),
               Catch::Contains("robot_x = '1e400': outside the range of a 64-bit double"));
}

TEST_CASE("Trajectory CSV reader refuses folders and devices") {
    CHECK_THROWS_WITH(emonav::metrics::read_trajectory_csv(EMONAV_BINARY_DIR), Catch::Contains("not a regular file"));
    CHECK_THROWS_WITH(emonav::metrics::read_trajectory_csv("/dev/zero"), Catch::Contains("/dev/zero"));
}
