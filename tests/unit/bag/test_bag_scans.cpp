// ROS 1 bags as labelled scans (src/bag/bag_scans.hpp) and `emonav legs train|eval --bag`. Each test
// writes its own small bag with librosbag: scans of two legs and a wall, with leg_tracker's
// /leg_cluster_positions, whose beam labels follow analytically from the geometry.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <geometry_msgs/PoseArray.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

#include "bag_scans.hpp"
#include "emonav/core/error.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using emonav::core::Vec2;

constexpr double kLegRadius = 0.06;  // [m]
constexpr double kWallX = 3.0;       // [m] a wall across the scan's front
constexpr int kBeams = 181;          // -90 .. 90 deg, 1 deg apart

// The two legs of scan k: a person walking across at 1.5 m.
std::array<Vec2, 2> legs_at(int k) {
    const double y = -0.6 + 0.04 * k;
    return {Vec2(1.5, y + 0.12), Vec2(1.5 + 0.05 * std::sin(0.5 * k), y - 0.12)};
}

// Range of beam angle `a` to a circle (centre c, radius r) from the origin; inf when it misses.
double ray_circle(double a, const Vec2& c, double r) {
    const Vec2 d(std::cos(a), std::sin(a));
    const double b = d.dot(c), disc = b * b - (c.squaredNorm() - r * r);
    if (disc < 0.0) return INFINITY;
    const double t = b - std::sqrt(disc);
    return t > 0.0 ? t : INFINITY;
}

struct Beam {
    float range;
    std::int8_t label;
};

// The exact range and label of beam i of scan k: nearest of the legs and the wall; beyond +-60 deg no
// return (the wall is out of range there).
Beam beam(int k, int i) {
    const double a = (-90.0 + i) * M_PI / 180.0;
    const auto legs = legs_at(k);
    double leg = std::min(ray_circle(a, legs[0], kLegRadius), ray_circle(a, legs[1], kLegRadius));
    const double wall = std::cos(a) > 0.0 ? kWallX / std::cos(a) : INFINITY;
    if (leg < wall) return {static_cast<float>(leg), emonav::perception::kBeamLeg};
    if (wall <= 6.0) return {static_cast<float>(wall), emonav::perception::kBeamNotLeg};
    return {std::numeric_limits<float>::quiet_NaN(), emonav::perception::kBeamUnknown};
}

sensor_msgs::LaserScan scan_msg(int k) {
    sensor_msgs::LaserScan s;
    s.header.stamp = ros::Time(100.0 + 0.1 * k);
    s.header.frame_id = "laser";
    s.angle_min = static_cast<float>(-M_PI / 2);
    s.angle_increment = static_cast<float>(M_PI / 180.0);
    s.angle_max = static_cast<float>(M_PI / 2);
    s.range_min = 0.05f;
    s.range_max = 6.0f;
    for (int i = 0; i < kBeams; ++i) s.ranges.push_back(beam(k, i).range);
    return s;
}

// Writes a bag of `scans` scans on /scan, with the legs' centres on /leg_cluster_positions when `labelled`.
fs::path write_bag(const std::string& name, int scans, bool labelled) {
    const fs::path path = fs::temp_directory_path() / ("emonav_test_" + name + ".bag");
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    for (int k = 0; k < scans; ++k) {
        const auto s = scan_msg(k);
        if (labelled) {
            geometry_msgs::PoseArray centres;
            centres.header = s.header;
            for (const Vec2& c : legs_at(k)) {
                geometry_msgs::Pose p;
                p.position.x = c.x();
                p.position.y = c.y();
                p.orientation.w = 1.0;
                centres.poses.push_back(p);
            }
            bag.write("/leg_cluster_positions", s.header.stamp, centres);
        }
        bag.write("/scan", s.header.stamp, s);
    }
    bag.close();
    return path;
}

int run(const std::string& command) { return std::system(command.c_str()); }

}  // namespace

TEST_CASE("bag: leg_tracker's cluster positions label the beams of each scan exactly", "[bag]") {
    const fs::path path = write_bag("labelled", 20, true);
    emonav::bag::BagScanParams params;
    params.scan_topic = "/scan";
    const auto scans = emonav::bag::read_bag_scans(path.string(), params);
    REQUIRE(scans.size() == 20);
    for (int k = 0; k < 20; ++k) {
        const auto& s = scans[static_cast<std::size_t>(k)];
        CHECK(s.file == path.filename().string());
        CHECK(s.topic == "/scan");
        CHECK(s.scan_id == k);
        CHECK(s.stamp == Approx(100.0 + 0.1 * k));
        REQUIRE(s.labels.size() == static_cast<std::size_t>(kBeams));
        for (int i = 0; i < kBeams; ++i) CHECK(s.labels[static_cast<std::size_t>(i)] == beam(k, i).label);
    }
    fs::remove(path);
}

TEST_CASE("bag: without cluster positions every valid beam is a negative", "[bag]") {
    const fs::path path = write_bag("negatives", 5, false);
    emonav::bag::BagScanParams params;
    params.scan_topic = "scan";  // without the leading slash
    const auto scans = emonav::bag::read_bag_scans(path.string(), params);
    REQUIRE(scans.size() == 5);
    for (const auto& s : scans)
        for (std::size_t i = 0; i < s.labels.size(); ++i)
            CHECK(s.labels[i] == (s.scan.is_valid(i) ? emonav::perception::kBeamNotLeg : emonav::perception::kBeamUnknown));
    fs::remove(path);
}

TEST_CASE("bag: a missing topic, a wrong type and a file that is no bag are clear errors", "[bag]") {
    const fs::path path = write_bag("errors", 2, true);
    emonav::bag::BagScanParams params;
    params.scan_topic = "/base_scan";
    CHECK_THROWS_WITH(emonav::bag::read_bag_scans(path.string(), params),
                      Catch::Contains("no topic /base_scan") && Catch::Contains("/leg_cluster_positions, /scan"));
    params.scan_topic = "/leg_cluster_positions";
    CHECK_THROWS_WITH(emonav::bag::read_bag_scans(path.string(), params),
                      Catch::Contains("geometry_msgs/PoseArray, not sensor_msgs/LaserScan"));
    params.scan_topic = "";
    CHECK_THROWS_WITH(emonav::bag::read_bag_scans(path.string(), params), Catch::Contains("scan_topic"));
    const fs::path text = fs::temp_directory_path() / "emonav_test_not_a.bag";
    std::ofstream(text) << "not a bag\n";
    params.scan_topic = "/scan";
    CHECK_THROWS_WITH(emonav::bag::read_bag_scans(text.string(), params),
                      Catch::Contains(text.string()) && Catch::Contains("not a readable ROS bag"));
    fs::remove(path);
    fs::remove(text);
}

TEST_CASE("bag: emonav legs train and eval read a bag with --bag and --topic", "[bag][cli]") {
    const fs::path cli = emonav::test::binary_dir() / "bin" / "emonav";
    if (!fs::exists(cli)) {
        WARN("skipped: the emonav CLI is not built");
        return;
    }
    const fs::path path = write_bag("cli", 30, true);
    const fs::path model = fs::temp_directory_path() / "emonav_test_bag.forest";
    const fs::path out = fs::temp_directory_path() / "emonav_test_bag_eval.json";
    const std::string bag = " --bag " + path.string() + " --topic /scan";
    REQUIRE(run(cli.string() + " legs train --trees 5 --out " + model.string() + bag + " > /dev/null") == 0);
    REQUIRE(fs::exists(model));
    REQUIRE(run(cli.string() + " legs eval --json --model " + model.string() + bag + " > " + out.string()) == 0);
    std::ifstream in(out);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(json.find("\"positives\":") != std::string::npos);
    CHECK(json.find("\"positives\":0,") == std::string::npos);  // the legs were found as positives
    // --bag without --topic is refused with the reason.
    CHECK(run(cli.string() + " legs eval --model " + model.string() + " --bag " + path.string() + " 2> " +
              out.string()) != 0);
    std::ifstream err(out);
    const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    CHECK(message.find("needs --topic") != std::string::npos);
    for (const auto& f : {path, model, out}) fs::remove(f);
}
