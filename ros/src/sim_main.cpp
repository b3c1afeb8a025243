// emonav_sim: see include/emonav_ros/sim_node.hpp and docs/ros.md.
#include <cstdio>

#include <ros/ros.h>

#include "emonav/core/error.hpp"
#include "emonav_ros/sim_node.hpp"

int main(int argc, char** argv) {
    ros::init(argc, argv, "emonav_sim");
    try {
        emonav_ros::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
        return node.run();
    } catch (const emonav::Error& e) {
        std::fprintf(stderr, "emonav_sim: %s\n", e.what());
        return 1;
    }
}
