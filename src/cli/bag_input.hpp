#pragma once
// `--bag FILE --topic T` for `emonav legs train|eval` and `--bag B --scan-topic T [--odom-topic O]` for
// `emonav legs track`: scans and odometry read from ROS 1 bags (src/bag/), when emonav was built with
// librosbag.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/tracking_csv.hpp"

namespace emonav::cli {

/// The bag options of a legs command.
struct BagOptions {
    std::vector<std::string> bags;                           ///< --bag FILE (repeatable)
    std::string topic;                                       ///< --topic T: the LaserScan topic
    std::string positions_topic = "/leg_cluster_positions";  ///< --positions-topic: leg_tracker's labels
};

/// Adds --bag, --topic and --positions-topic to `cmd`.
void add_bag_options(CLI::App* cmd, BagOptions& o);

/// The scans of the scans CSV files, then of the bags. Throws emonav::Error when neither is given, when
/// --bag is given without --topic, or (built without librosbag) when --bag is given at all.
std::vector<perception::LabelledScan> read_scan_inputs(const std::vector<std::string>& csv_files, const BagOptions& o);

/// One recording read from a bag, for `emonav legs track`.
struct BagRecording {
    std::vector<perception::LabelledScan> scans;       ///< every LaserScan of the scan topic, in time order
    std::vector<perception::OdometrySample> odometry;  ///< the scan frame's odometry poses; empty without a topic
};

/// The scans of `scan_topic` in the bag at `path` and, when `odom_topic` is not empty, the odometry of
/// that topic (bag::read_bag_odometry). Throws emonav::Error naming the bag and topic when they cannot be
/// read, or (built without librosbag) naming --bag.
BagRecording read_bag_recording(const std::string& path, const std::string& scan_topic, const std::string& odom_topic);

}  // namespace emonav::cli
