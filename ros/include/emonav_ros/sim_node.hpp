#pragma once
/// \file
/// emonav_sim: the Box2D world of emonav::sim as a ROS world (the role Gazebo had in the paper). Loads a
/// scenario and publishes /clock, the scan, odometry, tf (map -> odom -> base_link -> laser), the map
/// (latched), the people (ground truth; the true emotion where the scenario says the robot knows it,
/// else "unknown"), the goal (latched) and, at the episode's end, its metrics judged on ground truth
/// (~episode, JSON, latched), and the true zones for RViz (~true_zones); drives Pepper from cmd_vel. Topics and
/// parameters: docs/ros.md.

#include <memory>
#include <string>

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include "emonav/metrics/episode.hpp"
#include "emonav/sim/scenario.hpp"
#include "emonav/sim/world.hpp"
#include "emonav_ros/param_table.hpp"

namespace emonav_ros {

/// The simulator node. Construct after ros::init (with /use_sim_time set for the other nodes); run()
/// owns the loop and the clock.
class SimNode {
public:
    /// Reads the parameters and loads the scenario. Throws emonav::Error on a bad parameter or scenario.
    SimNode(ros::NodeHandle nh, ros::NodeHandle private_nh);
    ~SimNode();
    /// Runs the episode until ROS shuts down (or exit_after past the end). Returns the exit code (0); a
    /// non-finite command is logged and replaced by a stop.
    int run();

private:
    void on_cmd(const geometry_msgs::Twist::ConstPtr& msg);
    void publish_state(const ros::Time& stamp);
    void publish_episode();
    /// ~true_zones: each person's TRUE zone (the one the metrics judge) and the robot's outline, for RViz.
    void publish_true_zones(const emonav::core::Pose2& robot, const ros::Time& stamp);
    void wait_for_command(unsigned long seen, const ros::WallTime& deadline);

    ros::NodeHandle nh_, pnh_;
    SimNodeParams params_;
    emonav::sim::Scenario scenario_;
    std::unique_ptr<emonav::sim::World> world_;
    std::unique_ptr<emonav::metrics::EpisodeRecorder> recorder_;
    std::vector<emonav::metrics::HumanState> humans_;
    std::vector<double> true_radius_;

    emonav::core::Twist2 cmd_;
    unsigned long commands_ = 0;  // cmd_vel messages received

    emonav::core::LaserScan scan_;
    tf2_ros::TransformBroadcaster tf_;
    tf2_ros::StaticTransformBroadcaster static_tf_;
    ros::Publisher clock_pub_, scan_pub_, odom_pub_, map_pub_, people_pub_, truth_pub_, goal_pub_, episode_pub_,
        zones_pub_;
    ros::Subscriber cmd_sub_;
};

}  // namespace emonav_ros
