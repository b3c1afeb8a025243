// emonav_sim: see include/emonav_ros/sim_node.hpp and docs/ros.md.
#include <ros/ros.h>

#include "emonav/core/error.hpp"
#include "emonav_ros/sim_node.hpp"

int main(int argc, char** argv) {
    ros::init(argc, argv, "emonav_sim");
    try {
        emonav_ros::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
        return node.run();
    } catch (const emonav::Error& e) {
        ROS_FATAL("emonav_sim: %s", e.what());
        return 1;
    }
}
