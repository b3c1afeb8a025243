#pragma once
/// \file
/// Reading a node's parameter table (param_table.hpp) from the ROS parameter server.

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "emonav_ros/param_table.hpp"

namespace emonav_ros {

/// Reads every parameter of `table` that is set under `nh`'s namespace into `out` (the others keep the
/// struct's defaults), then rejects any parameter under that namespace the table does not know (a typo
/// must not pass silently). Throws emonav::Error naming the parameter (e.g. "~dwa/max_vel_trans"), the
/// value and what was expected on a wrong type or an unknown name; `out` is then unchanged. The caller
/// validates the result (the library's validate() names the struct and field).
template <class Params>
void read_params(const ros::NodeHandle& nh, const std::vector<ParamSpec<Params>>& table, Params& out);

/// The navigator node's parameters from `private_nh` ("~"), validated; the DWA's control period is set to
/// 1 / controller_frequency. Throws emonav::Error with the library's message on a bad value.
NavigatorNodeParams read_navigator_params(const ros::NodeHandle& private_nh);

/// The simulator node's parameters from `private_nh`, validated. Throws emonav::Error on a bad value.
SimNodeParams read_sim_params(const ros::NodeHandle& private_nh);

}  // namespace emonav_ros
