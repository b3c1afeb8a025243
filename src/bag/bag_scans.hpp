#pragma once
// Labelled scans and odometry from a ROS 1 bag (librosbag), for `emonav legs train|eval --bag FILE --topic T`
// and `emonav legs track --bag B --scan-topic T --odom-topic O`. Built
// only when emonav is configured with ROS (EMONAV_WITH_ROSBAG); not part of the installed library, whose
// core has no ROS dependency.

#include <string>
#include <vector>

#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/tracking_csv.hpp"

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

/// How a bag's odometry is read as poses of a scan topic's frame.
struct BagOdometryParams {
    std::string odom_topic;                      ///< the nav_msgs/Odometry topic; required
    std::string scan_topic;                      ///< the LaserScan topic whose frame is posed; required
    std::string tf_static_topic = "/tf_static";  ///< tf2_msgs/TFMessage: the robot's fixed frames
    /// Throws emonav::Error naming "BagOdometryParams", the field and the value when invalid.
    void validate() const;
};

/// One OdometrySample per nav_msgs/Odometry message on `params.odom_topic`, in bag order: stamp = the
/// header stamp, pose = the first scan's frame (its header.frame_id) in the odometry's frame, planar (x, y,
/// yaw; z, roll and pitch are dropped). The odometry poses its child_frame_id; when that is not the scan's
/// frame, the static transforms on `tf_static_topic` must link the two (scan frame up through its parents
/// to child_frame_id, as robot_state_publisher writes them). Throws emonav::Error naming the file when it
/// is not a bag, a topic is missing (listing the bag's topics) or holds another type, the scan topic is
/// empty, or no static transform chain links the frames (naming both). Stamps are checked by
/// perception::OdometryInterpolator.
std::vector<perception::OdometrySample> read_bag_odometry(const std::string& path, const BagOdometryParams& params);

}  // namespace emonav::bag
