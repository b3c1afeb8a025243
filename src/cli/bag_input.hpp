#pragma once
// `--bag FILE --topic T` for `emonav legs train|eval`: labelled scans read from ROS 1 bags (src/bag/),
// when emonav was built with librosbag.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "emonav/perception/scan_csv.hpp"

namespace emonav::cli {

/// The bag options of a legs command.
struct BagOptions {
    std::vector<std::string> bags;   ///< --bag FILE (repeatable)
    std::string topic;               ///< --topic T: the LaserScan topic
    std::string positions_topic = "/leg_cluster_positions";  ///< --positions-topic: leg_tracker's labels
};

/// Adds --bag, --topic and --positions-topic to `cmd`.
void add_bag_options(CLI::App* cmd, BagOptions& o);

/// The scans of the scans CSV files, then of the bags. Throws emonav::Error when neither is given, when
/// --bag is given without --topic, or (built without librosbag) when --bag is given at all.
std::vector<perception::LabelledScan> read_scan_inputs(const std::vector<std::string>& csv_files, const BagOptions& o);

}  // namespace emonav::cli
