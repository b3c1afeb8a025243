// emonav_navigator: see include/emonav_ros/navigator_node.hpp and docs/ros.md.
#include <cstdio>

#include <ros/ros.h>

#include "emonav/core/error.hpp"
#include "emonav_ros/navigator_node.hpp"

int main(int argc, char** argv) {
    ros::init(argc, argv, "emonav_navigator");
    try {
        emonav_ros::NavigatorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
        ros::spin();
    } catch (const emonav::Error& e) {
        // A bad parameter or model: the library's message, and the node stops.
        std::fprintf(stderr, "emonav_navigator: %s\n", e.what());
        return 1;
    }
    return 0;
}
