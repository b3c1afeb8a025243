#pragma once
/// \file
/// The nodes' ROS parameters as tables: each entry names a parameter (relative to the node's private
/// namespace, '/' between a nested struct and its field, e.g. "dwa/max_vel_trans"), its unit, what it
/// does, and the field of a parameter struct it sets. The same tables read the parameter server
/// (ros_params.hpp) and print the docs' parameter tables (emonav_ros_params), so the two cannot differ.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "emonav/core/field_table.hpp"
#include "emonav/nav/navigator_params.hpp"

namespace emonav_ros {

/// A parameter whose value is one of a few words (an enum), or a composite (the footprint radius); the
/// server holds a number when `numeric`, else a string.
template <class Params>
using ChoiceField = emonav::core::ChoiceField<Params>;

/// One parameter: name, unit ("" for none), description, and the field it sets. The navigator's entries
/// are the library's table (emonav::nav::navigator_fields_of) with '/' for '.'.
template <class Params>
using ParamSpec = emonav::core::FieldSpec<Params>;

/// The navigator node's own settings (frames, rates, sources); the library's are in NavigatorParams.
struct NodeParams {
    std::string global_frame = "map";      ///< REP-105 map frame: plans, costmaps, people
    std::string base_frame = "base_link";  ///< REP-105 robot base frame
    double controller_frequency = 10.0;    ///< [Hz] control ticks (the paper's and the simulator's 10 Hz)
    /// Leg detector forest file; "" = the shipped model (emonav::perception::default_leg_model_path()).
    std::string leg_model;
    /// [s] the people topic counts as silent when its last message is older than this; the navigator then
    /// uses its own leg detector with unknown emotions (emonav 0.5 s, the navigator's scan_timeout).
    double people_timeout = 0.5;
    double transform_timeout = 0.2;       ///< [s] wait for the laser's transform at the scan's stamp
    double costmap_publish_period = 1.0;  ///< [s] between costmap publications (costmap_2d publish_frequency 1 Hz)
    /// Throws emonav::Error naming "NodeParams", the field and the value when out of range.
    void validate() const;
};

/// Everything the navigator node reads from the parameter server.
struct NavigatorNodeParams {
    NodeParams node;
    emonav::nav::NavigatorParams navigator;
    /// Validates both parts (throws emonav::Error naming the struct and field).
    void validate() const;
};

/// The simulator node's settings.
struct SimNodeParams {
    std::string scenario;  ///< scenario file (docs/scenarios.md); required
    std::string map_frame = "map";
    std::string odom_frame = "odom";
    std::string base_frame = "base_link";
    std::string laser_frame = "base_laser";
    /// [1] simulated seconds per wall second; 0 = as fast as the navigator answers (lockstep only).
    double rate = 1.0;
    /// After each step, wait for a cmd_vel before the next (up to lockstep_timeout): the navigator sees
    /// every scan and the run does not depend on the machine's speed (the closed loop of `emonav sim`).
    bool lockstep = true;
    double lockstep_timeout = 2.0;  ///< [s] of wall time; then the step goes on with the last command
    bool publish_people = true;     ///< publish the people topic (ground truth with emotions)
    bool publish_scan = true;       ///< publish the scan (off: a silent laser)
    /// [s] simulated time after the episode's end (goal or duration) before the node exits; < 0 keeps
    /// it running, publishing the last state.
    double exit_after = -1.0;
    /// Throws emonav::Error naming "SimNodeParams", the field and the value when out of range.
    void validate() const;
};

/// The navigator node's parameters.
const std::vector<ParamSpec<NavigatorNodeParams>>& navigator_param_table();
/// The simulator node's parameters.
const std::vector<ParamSpec<SimNodeParams>>& sim_param_table();

/// The value of `spec` in `params` as text ("0.55", "true", "dwa", "\"map\"").
template <class Params>
std::string value_text(const ParamSpec<Params>& spec, const Params& params);

/// A Markdown table (parameter, default, unit, description) of `table` with the defaults of Params{}.
template <class Params>
std::string markdown_table(const std::vector<ParamSpec<Params>>& table);

}  // namespace emonav_ros
