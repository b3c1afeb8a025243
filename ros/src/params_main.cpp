// emonav_ros_params: prints the nodes' parameter tables as Markdown (docs/ros.md is checked against it).
#include <cstdio>
#include <string>

#include "emonav_ros/param_table.hpp"

int main(int argc, char** argv) {
    const std::string which = argc > 1 ? argv[1] : "";
    if (which == "navigator")
        std::fputs(emonav_ros::markdown_table(emonav_ros::navigator_param_table()).c_str(), stdout);
    else if (which == "sim") std::fputs(emonav_ros::markdown_table(emonav_ros::sim_param_table()).c_str(), stdout);
    else {
        std::fprintf(stderr, "usage: emonav_ros_params navigator|sim\n");
        return 2;
    }
    return 0;
}
