#pragma once
// Labelled scans from a ROS 1 bag (librosbag), for `emonav legs train|eval --bag FILE --topic T`. Built
// only when emonav is configured with ROS (EMONAV_WITH_ROSBAG); not part of the installed library, whose
// core has no ROS dependency.

#include <string>
#include <vector>

#include "emonav/perception/scan_csv.hpp"

namespace emonav::bag {

/// How a bag's scans are read and labelled.
struct BagScanParams {
    std::string scan_topic;  ///< the sensor_msgs/LaserScan topic; required
    /// geometry_msgs/PoseArray of positive cluster centres in the laser frame, as leg_tracker's
    /// extract_positive_training_clusters writes them (its train_leg_detector reads the same topic).
    std::string positions_topic = "/leg_cluster_positions";
    /// [m] a beam whose point lies within this of a listed centre is a leg beam. emonav 0.1: a leg's
    /// points lie within its radius (0.04-0.08 m) of the centroid, plus range noise; the next leg's
    /// centre is >= 0.2 m away.
    double match_radius = 0.1;
    /// Throws emonav::Error naming "BagScanParams", the field and the value when invalid.
    void validate() const;
};

/// Every LaserScan on `params.scan_topic` of the bag at `path`, in time order, as a LabelledScan
/// (dataset "bag", file = the bag's file name, scan_id from 0, stamp = the header stamp). Labels: a beam
/// without a valid return is kBeamUnknown; when the bag holds `positions_topic`, a beam within
/// match_radius of one of the centres listed for that scan (the PoseArray with the scan's stamp, else the
/// latest one before it) is kBeamLeg and every other valid beam kBeamNotLeg; without that topic every
/// valid beam is kBeamNotLeg (a negatives bag). Throws emonav::Error naming the file when it cannot be
/// opened as a bag, when the scan topic is missing (listing the bag's topics) or holds another type, or
/// when a scan is malformed (LaserScan::validate).
std::vector<perception::LabelledScan> read_bag_scans(const std::string& path, const BagScanParams& params);

}  // namespace emonav::bag
