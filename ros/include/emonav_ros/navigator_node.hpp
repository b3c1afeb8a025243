#pragma once
/// \file
/// emonav_navigator: emonav::nav::SocialNavigator as a ROS 1 node. The node converts messages, looks up
/// poses with tf2 and calls the navigator once per control tick; everything between the scan and the
/// command is the library's. Topics and parameters: docs/ros.md.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "emonav/nav/social_navigator.hpp"
#include "emonav_ros/EmotionPeople.h"
#include "emonav_ros/param_table.hpp"

namespace emonav_ros {

/// The navigator node. Construct it after ros::init; it subscribes and advertises in `nh`'s namespace
/// (scan, odom, map, people, move_base_simple/goal -> cmd_vel, ~global_costmap, ~local_costmap,
/// ~global_plan, ~local_plan, ~people_markers, /diagnostics) and ticks on a timer at
/// controller_frequency (ROS time: /clock under use_sim_time). Single-threaded: run it with ros::spin().
class NavigatorNode {
public:
    /// Reads and validates the parameters from `private_nh` and loads the leg model. Throws emonav::Error
    /// with the library's message on a bad parameter or an unreadable model (the main then exits 1).
    NavigatorNode(ros::NodeHandle nh, ros::NodeHandle private_nh);
    ~NavigatorNode();

    const NavigatorNodeParams& params() const { return params_; }

private:
    void on_map(const nav_msgs::OccupancyGrid::ConstPtr& msg);
    void on_scan(const sensor_msgs::LaserScan::ConstPtr& msg);
    void on_odom(const nav_msgs::Odometry::ConstPtr& msg);
    void on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg);
    void on_people(const EmotionPeople::ConstPtr& msg);
    void on_tick(const ros::TimerEvent& event);
    /// A fresh navigator on the static map, with the goal if one was given (a new map, or time going back).
    void restart();

    /// The pose of `frame` in the global frame at `stamp` (latest when zero), waiting up to `timeout`.
    std::optional<emonav::core::Pose2> lookup(const std::string& frame, const ros::Time& stamp, double timeout,
                                              std::string& error) const;
    void stop(const ros::Time& now, unsigned char level, const std::string& message);
    void publish(const emonav::nav::NavigatorOutput& out, const ros::Time& now);
    void publish_diagnostics(const ros::Time& now, unsigned char level, const std::string& message);

    ros::NodeHandle nh_, pnh_;
    NavigatorNodeParams params_;
    std::optional<emonav::perception::RandomForest> forest_;
    std::optional<emonav::costmap::Costmap2D> static_map_;
    std::unique_ptr<emonav::nav::SocialNavigator> navigator_;
    std::optional<emonav::core::Pose2> pending_goal_;

    tf2_ros::Buffer tf_;
    tf2_ros::TransformListener tf_listener_;

    // Latest inputs.
    sensor_msgs::LaserScan::ConstPtr scan_;
    bool scan_fresh_ = false;  // a scan arrived since the last tick
    bool scan_seen_ = false;
    emonav::core::Twist2 odom_velocity_;
    EmotionPeople::ConstPtr people_msg_;
    ros::Time people_received_;

    // Buffers reused from tick to tick (they keep their capacity).
    emonav::core::LaserScan scan_buffer_;
    std::vector<emonav::proxemics::Person> people_buffer_;
    emonav::core::Pose2 last_sensor_pose_;
    std::vector<std::int8_t> grid_scratch_;
    nav_msgs::OccupancyGrid grid_msg_;
    nav_msgs::Path path_msg_;
    visualization_msgs::MarkerArray markers_msg_;
    diagnostic_msgs::DiagnosticArray diag_msg_;
    ros::Time last_costmap_publish_;
    double last_tick_time_ = -1.0;

    ros::Subscriber map_sub_, scan_sub_, odom_sub_, goal_sub_, people_sub_;
    ros::Publisher cmd_pub_, global_costmap_pub_, local_costmap_pub_, plan_pub_, local_plan_pub_, markers_pub_,
        diag_pub_;
    ros::Timer timer_;
};

}  // namespace emonav_ros
