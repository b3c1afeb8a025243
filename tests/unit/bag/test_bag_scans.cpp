// ROS 1 bags as labelled scans and odometry (src/bag/bag_scans.hpp), `emonav legs train|eval --bag` and
// `emonav legs track --bag`. Each test writes its own small bag with librosbag: scans of two legs and a
// wall, with leg_tracker's /leg_cluster_positions, whose beam labels follow analytically from the
// geometry; or a simulator recording (tests/data/legs_track_walker.yaml) with its odometry and the
// laser's static transforms.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <geometry_msgs/PoseArray.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include "bag_scans.hpp"
#include "cli_run.hpp"
#include "emonav/core/error.hpp"
#include "emonav/perception/tracking_csv.hpp"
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

using emonav::core::Pose2;

// The laser on the robot: base_footprint -> base_link -> laser, as robot_state_publisher writes them.
const Pose2 kBaseLink(0.05, 0.0, 0.0);
const Pose2 kLaser(0.12, -0.03, 0.2);

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
    geometry_msgs::Quaternion q;
    q.z = std::sin(0.5 * yaw);
    q.w = std::cos(0.5 * yaw);
    return q;
}

geometry_msgs::TransformStamped static_transform(const std::string& parent, const std::string& child, const Pose2& p) {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = parent;
    t.child_frame_id = child;
    t.transform.translation.x = p.position.x();
    t.transform.translation.y = p.position.y();
    t.transform.rotation = yaw_quaternion(p.yaw);
    return t;
}

// Odometry of base_footprint in odom at `stamp`, for the laser at `laser` in odom.
nav_msgs::Odometry odom_msg(double stamp, const Pose2& laser) {
    nav_msgs::Odometry o;
    o.header.stamp = ros::Time(stamp);
    o.header.frame_id = "odom";
    o.child_frame_id = "base_footprint";
    const Pose2 base = laser.compose(kBaseLink.compose(kLaser).inverse());
    o.pose.pose.position.x = base.position.x();
    o.pose.pose.position.y = base.position.y();
    o.pose.pose.orientation = yaw_quaternion(base.yaw);
    return o;
}

// Writes /tf_static (the laser's mount) at bag time `t`, unless `with_tf` is false.
void write_mount(rosbag::Bag& bag, const ros::Time& t, bool with_tf) {
    if (!with_tf) return;
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(static_transform("base_link", "laser", kLaser));
    tf.transforms.push_back(static_transform("base_footprint", "base_link", kBaseLink));
    bag.write("/tf_static", t, tf);
}

// The laser's pose in odom at scan k of write_odometry_bag.
Pose2 laser_pose(int k) { return Pose2(0.3 * k, 0.1 * k, 0.05 * k); }

// Writes `scans` scans on /scan and odometry on /odom at the same stamps, with /tf_static when `with_tf`.
fs::path write_odometry_bag(const std::string& name, int scans, bool with_tf) {
    const fs::path path = fs::temp_directory_path() / ("emonav_test_" + name + ".bag");
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    write_mount(bag, ros::Time(100.0), with_tf);
    for (int k = 0; k < scans; ++k) {
        const auto s = scan_msg(k);
        bag.write("/scan", s.header.stamp, s);
        bag.write("/odom", s.header.stamp, odom_msg(s.header.stamp.toSec(), laser_pose(k)));
    }
    bag.close();
    return path;
}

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
            CHECK(s.labels[i] ==
                  (s.scan.is_valid(i) ? emonav::perception::kBeamNotLeg : emonav::perception::kBeamUnknown));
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

TEST_CASE("bag: odometry poses the scan frame through the static transforms", "[bag]") {
    const fs::path path = write_odometry_bag("odometry", 10, true);
    emonav::bag::BagOdometryParams params;
    params.odom_topic = "odom";
    params.scan_topic = "/scan";
    const auto samples = emonav::bag::read_bag_odometry(path.string(), params);
    REQUIRE(samples.size() == 10);
    for (int k = 0; k < 10; ++k) {
        const auto& s = samples[static_cast<std::size_t>(k)];
        CHECK(s.stamp == Approx(100.0 + 0.1 * k));
        CHECK(s.pose.position.x() == Approx(laser_pose(k).position.x()).margin(1e-9));
        CHECK(s.pose.position.y() == Approx(laser_pose(k).position.y()).margin(1e-9));
        CHECK(s.pose.yaw == Approx(laser_pose(k).yaw).margin(1e-9));
    }
    params.odom_topic = "/scan";
    CHECK_THROWS_WITH(emonav::bag::read_bag_odometry(path.string(), params),
                      Catch::Contains("sensor_msgs/LaserScan, not nav_msgs/Odometry"));
    params.odom_topic = "/odometry";
    CHECK_THROWS_WITH(emonav::bag::read_bag_odometry(path.string(), params),
                      Catch::Contains("no topic /odometry") && Catch::Contains("/odom, /scan, /tf_static"));
    fs::remove(path);

    const fs::path bare = write_odometry_bag("odometry_no_tf", 3, false);
    params.odom_topic = "/odom";
    CHECK_THROWS_WITH(emonav::bag::read_bag_odometry(bare.string(), params),
                      Catch::Contains(bare.string()) && Catch::Contains("'base_footprint'") &&
                          Catch::Contains("'laser'") && Catch::Contains("/tf_static"));
    fs::remove(bare);
}

TEST_CASE("bag: legs track --bag tracks a bag as --scans and --odom track the same recording's CSV", "[bag][cli]") {
    EMONAV_SKIP_WITHOUT_CLI();
    namespace ep = emonav::perception;
    using emonav::test::run_cli;
    const fs::path dir = emonav::test::scratch_dir("bag_legs_track");
    const fs::path scenario = emonav::test::source_dir() / "tests" / "data" / "legs_track_walker.yaml";
    REQUIRE(run_cli(dir, "sim '" + scenario.string() + "' --record-scans s.csv --record-odom o.csv", 60).exit_code ==
            0);

    // The recording as a bag: its scans on /scan (frame laser), its odometry on /odom as base_footprint's.
    const auto scans = ep::read_scans_csv((dir / "s.csv").string());
    const auto odometry = ep::read_odometry_csv((dir / "o.csv").string());
    REQUIRE(scans.size() > 20);
    {
        rosbag::Bag bag((dir / "r.bag").string(), rosbag::bagmode::Write);
        const ros::Duration start(1.0);  // bag times must be > 0; the header stamps are the recording's
        write_mount(bag, ros::Time(0) + start, true);
        for (const auto& s : scans) {
            sensor_msgs::LaserScan m;
            m.header.stamp = ros::Time(s.stamp);
            m.header.frame_id = "laser";
            m.angle_min = static_cast<float>(s.scan.angle_min);
            m.angle_increment = static_cast<float>(s.scan.angle_increment);
            m.angle_max = static_cast<float>(s.scan.angle_min + s.scan.angle_increment * (s.scan.size() - 1));
            m.time_increment = static_cast<float>(s.scan.time_increment);
            m.scan_time = static_cast<float>(s.scan.scan_time);
            m.range_min = static_cast<float>(s.scan.range_min);
            m.range_max = static_cast<float>(s.scan.range_max);
            m.ranges.assign(s.scan.ranges.begin(), s.scan.ranges.end());
            bag.write("/scan", m.header.stamp + start, m);
        }
        for (const auto& o : odometry) bag.write("/odom", ros::Time(o.stamp) + start, odom_msg(o.stamp, o.pose));
    }

    const auto csv = run_cli(dir, "legs track --scans s.csv --odom o.csv --out csv_tracks.csv", 60);
    const auto bag =
        run_cli(dir, "legs track --bag r.bag --scan-topic /scan --odom-topic /odom --out bag_tracks.csv", 60);
    INFO(csv.err << bag.err);
    REQUIRE(csv.exit_code == 0);
    REQUIRE(bag.exit_code == 0);
    CHECK_THAT(bag.err, Catch::Contains("tracked " + std::to_string(scans.size()) + " scans"));
    const auto a = ep::read_tracks_csv((dir / "csv_tracks.csv").string());
    const auto b = ep::read_tracks_csv((dir / "bag_tracks.csv").string());
    REQUIRE(!a.empty());
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(b[i].stamp == Approx(a[i].stamp).margin(1e-6));
        CHECK(b[i].track_id == a[i].track_id);
        CHECK((b[i].position - a[i].position).norm() < 1e-6);
        CHECK((b[i].velocity - a[i].velocity).norm() < 1e-6);
        CHECK(b[i].confidence == Approx(a[i].confidence).margin(1e-9));
    }
    // Without --odom-topic the bag is tracked in the moving scan frame: other velocities.
    const auto still = run_cli(dir, "legs track --bag r.bag --scan-topic scan --out still.csv", 60);
    REQUIRE(still.exit_code == 0);
    CHECK(emonav::test::read_text(dir / "still.csv") != emonav::test::read_text(dir / "bag_tracks.csv"));
    fs::remove_all(dir);
}
