// Bags as input of `emonav legs` (bag_input.hpp).
#include "bag_input.hpp"

#include <iterator>

#include "emonav/core/error.hpp"
#ifdef EMONAV_WITH_ROSBAG
#include "bag_scans.hpp"
#endif

namespace emonav::cli {

void add_bag_options(CLI::App* cmd, BagOptions& o) {
    cmd->add_option("--bag", o.bags, "ROS 1 bag file(s) with LaserScan messages (needs --topic)")->expected(1, -1);
    cmd->add_option("--topic", o.topic, "the bags' sensor_msgs/LaserScan topic");
    cmd->add_option("--positions-topic", o.positions_topic,
                    "geometry_msgs/PoseArray of leg cluster centres (leg_tracker's training bags); a bag "
                    "without it gives negatives only")
        ->capture_default_str();
}

std::vector<perception::LabelledScan> read_scan_inputs(const std::vector<std::string>& csv_files, const BagOptions& o) {
    if (csv_files.empty() && o.bags.empty()) throw Error("--scans or --bag: give labelled scans CSV files or bags");
    std::vector<perception::LabelledScan> scans;
    for (const auto& f : csv_files) {
        auto part = perception::read_scans_csv(f);
        scans.insert(scans.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
    }
    if (o.bags.empty()) return scans;
    if (o.topic.empty()) throw Error("--bag: needs --topic (the bag's LaserScan topic)");
#ifdef EMONAV_WITH_ROSBAG
    bag::BagScanParams params;
    params.scan_topic = o.topic;
    params.positions_topic = o.positions_topic;
    for (const auto& b : o.bags) {
        auto part = bag::read_bag_scans(b, params);
        scans.insert(scans.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
    }
    return scans;
#else
    throw Error("--bag " + o.bags.front() + ": this emonav was built without ROS bag support (librosbag-dev)");
#endif
}

BagRecording read_bag_recording(const std::string& path, const std::string& scan_topic, const std::string& odom_topic) {
#ifdef EMONAV_WITH_ROSBAG
    BagRecording r;
    bag::BagScanParams scans;
    scans.scan_topic = scan_topic;
    scans.positions_topic.clear();  // tracking needs no labels
    r.scans = bag::read_bag_scans(path, scans);
    if (!odom_topic.empty()) {
        bag::BagOdometryParams odometry;
        odometry.odom_topic = odom_topic;
        odometry.scan_topic = scan_topic;
        r.odometry = bag::read_bag_odometry(path, odometry);
    }
    return r;
#else
    (void)scan_topic;
    (void)odom_topic;
    throw Error("--bag " + path + ": this emonav was built without ROS bag support (librosbag-dev)");
#endif
}

}  // namespace emonav::cli
