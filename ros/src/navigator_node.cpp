// emonav_navigator: the library's SocialNavigator fed from ROS topics and tf (navigator_node.hpp).
#include "emonav_ros/navigator_node.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/Twist.h>
#include <tf2/exceptions.h>

#include "emonav/core/error.hpp"
#include "emonav/perception/default_model.hpp"
#include "emonav_ros/conversions.hpp"
#include "emonav_ros/ros_params.hpp"

namespace emonav_ros {

namespace {

using diagnostic_msgs::DiagnosticStatus;
namespace nav = emonav::nav;

// How a navigator status shows in /diagnostics.
unsigned char level_of(nav::NavStatus s) {
    switch (s) {
        case nav::NavStatus::idle:
        case nav::NavStatus::navigating:
        case nav::NavStatus::goal_reached: return DiagnosticStatus::OK;
        case nav::NavStatus::sensor_timeout: return DiagnosticStatus::ERROR;
        default: return DiagnosticStatus::WARN;
    }
}

diagnostic_msgs::KeyValue key_value(const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    return kv;
}

constexpr double kDiagnosticsPeriod = 1.0;  // [s] between unchanged diagnostics (changes go out at once)

}  // namespace

NavigatorNode::NavigatorNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), pnh_(private_nh), params_(read_navigator_params(private_nh)), tf_listener_(tf_) {
    const std::string model =
        params_.node.leg_model.empty() ? emonav::perception::default_leg_model_path() : params_.node.leg_model;
    forest_ = emonav::perception::RandomForest::load(model);
    ROS_INFO("emonav_navigator: leg model %s", model.c_str());

    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    global_costmap_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("global_costmap", 1, true);
    local_costmap_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("local_costmap", 1, true);
    plan_pub_ = pnh_.advertise<nav_msgs::Path>("global_plan", 1, true);
    local_plan_pub_ = pnh_.advertise<nav_msgs::Path>("local_plan", 1);
    markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("people_markers", 1);
    diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);

    map_sub_ = nh_.subscribe("map", 1, &NavigatorNode::on_map, this);
    scan_sub_ = nh_.subscribe("scan", 5, &NavigatorNode::on_scan, this);
    odom_sub_ = nh_.subscribe("odom", 5, &NavigatorNode::on_odom, this);
    goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &NavigatorNode::on_goal, this);
    people_sub_ = nh_.subscribe("people", 5, &NavigatorNode::on_people, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.node.controller_frequency), &NavigatorNode::on_tick, this);
    diag_msg_.status.resize(1);
}

NavigatorNode::~NavigatorNode() = default;

void NavigatorNode::on_map(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    try {
        static_map_ = from_occupancy_grid(*msg, params_.navigator.track_unknown_space);
        restart();
        ROS_INFO("emonav_navigator: map %ux%u at %.3f m", msg->info.width, msg->info.height, msg->info.resolution);
    } catch (const emonav::Error& e) {
        ROS_ERROR("emonav_navigator: map rejected: %s", e.what());
    }
}

void NavigatorNode::restart() {
    navigator_ = std::make_unique<nav::SocialNavigator>(*static_map_, params_.navigator, forest_);
    if (pending_goal_) navigator_->set_goal(*pending_goal_);
    last_tick_time_ = -1.0;
}

void NavigatorNode::on_scan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    scan_ = msg;
    scan_fresh_ = scan_seen_ = true;
}

void NavigatorNode::on_odom(const nav_msgs::Odometry::ConstPtr& msg) {
    odom_velocity_ = {msg->twist.twist.linear.x, msg->twist.twist.linear.y, msg->twist.twist.angular.z};
}

void NavigatorNode::on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    emonav::core::Pose2 goal = to_pose2(msg->pose);
    const std::string& frame = msg->header.frame_id;
    if (!frame.empty() && frame != params_.node.global_frame) {
        std::string error;
        const auto in_global = lookup(frame, ros::Time(0), params_.node.transform_timeout, error);
        if (!in_global) {
            ROS_ERROR("emonav_navigator: goal in frame %s dropped: %s", frame.c_str(), error.c_str());
            return;
        }
        goal = in_global->compose(goal);
    }
    try {
        pending_goal_ = goal;
        if (navigator_) navigator_->set_goal(goal);
        ROS_INFO("emonav_navigator: goal (%.2f, %.2f)", goal.position.x(), goal.position.y());
    } catch (const emonav::Error& e) {
        pending_goal_.reset();
        ROS_ERROR("emonav_navigator: goal rejected: %s", e.what());
    }
}

void NavigatorNode::on_people(const EmotionPeople::ConstPtr& msg) {
    people_msg_ = msg;
    people_received_ = ros::Time::now();
}

std::optional<emonav::core::Pose2> NavigatorNode::lookup(const std::string& frame, const ros::Time& stamp,
                                                         double timeout, std::string& error) const {
    try {
        const auto t = tf_.lookupTransform(params_.node.global_frame, frame, stamp, ros::Duration(timeout));
        return to_pose2(t.transform);
    } catch (const tf2::TransformException& e) {
        if (!stamp.isZero()) return lookup(frame, ros::Time(0), 0.0, error);  // the latest, rather than none
        error = e.what();
        return std::nullopt;
    }
}

void NavigatorNode::on_tick(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;  // use_sim_time before the first /clock
    if (!navigator_) return stop(now, DiagnosticStatus::WARN, "waiting for the map on " + map_sub_.getTopic());
    std::string error;
    const auto robot = lookup(params_.node.base_frame, ros::Time(0), 0.0, error);
    if (!robot) return stop(now, DiagnosticStatus::ERROR, "no robot pose: " + error);
    if (!scan_seen_) return stop(now, DiagnosticStatus::WARN, "waiting for the first scan on " + scan_sub_.getTopic());
    if (now.toSec() < last_tick_time_) {  // the clock went back (a simulator or bag restarted): start afresh
        ROS_WARN("emonav_navigator: time went back %.3f s: navigator restarted", last_tick_time_ - now.toSec());
        restart();
        scan_fresh_ = false;
        return stop(now, DiagnosticStatus::WARN, "time went back: navigator restarted");
    }
    last_tick_time_ = now.toSec();

    nav::NavigatorInput in;
    in.time = now.toSec();
    in.robot_pose = *robot;
    in.velocity = odom_velocity_;
    in.sensor_pose = last_sensor_pose_;
    if (scan_fresh_) {
        scan_fresh_ = false;
        if (const auto sensor =
                lookup(scan_->header.frame_id, scan_->header.stamp, params_.node.transform_timeout, error)) {
            to_emonav(*scan_, scan_buffer_);
            in.scan = &scan_buffer_;
            in.sensor_pose = last_sensor_pose_ = *sensor;
        } else {
            ROS_WARN_THROTTLE(1.0, "emonav_navigator: scan dropped, no transform: %s", error.c_str());
        }
    }
    const bool people_live = people_msg_ && (now - people_received_).toSec() <= params_.node.people_timeout;
    if (people_live) {
        try {
            to_emonav(*people_msg_, people_buffer_);
            const std::string& frame = people_msg_->header.frame_id;
            if (!frame.empty() && frame != params_.node.global_frame) {
                const auto pose = lookup(frame, people_msg_->header.stamp, params_.node.transform_timeout, error);
                if (!pose) throw emonav::Error("people in frame " + frame + ": " + error);
                for (auto& p : people_buffer_) {
                    p.position = pose->to_parent(p.position);
                    p.velocity = pose->rotation() * p.velocity;
                }
            }
            in.people = &people_buffer_;
        } catch (const emonav::Error& e) {
            ROS_WARN_THROTTLE(1.0, "emonav_navigator: people dropped (leg detector instead): %s", e.what());
        }
    }
    try {
        const nav::NavigatorOutput& out = navigator_->tick(in);
        publish(out, now);
        std::string message = std::string(nav::to_string(out.status)) + " (people from the " +
                              (in.people ? "people topic" : "leg detector") + ")";
        if (out.status == nav::NavStatus::sensor_timeout) {
            char age[96];
            std::snprintf(age, sizeof age, ": no scan on %s for %.2f s, stopped", scan_sub_.getTopic().c_str(),
                          (now - scan_->header.stamp).toSec());
            message += age;
        }
        publish_diagnostics(now, level_of(out.status), message);
    } catch (const emonav::Error& e) {
        stop(now, DiagnosticStatus::ERROR, std::string("tick rejected: ") + e.what());
    }
}

void NavigatorNode::stop(const ros::Time& now, unsigned char level, const std::string& message) {
    cmd_pub_.publish(geometry_msgs::Twist());
    publish_diagnostics(now, level, message);
}

void NavigatorNode::publish(const nav::NavigatorOutput& out, const ros::Time& now) {
    geometry_msgs::Twist cmd;
    cmd.linear.x = out.cmd.vx;
    cmd.linear.y = out.cmd.vy;
    cmd.angular.z = out.cmd.wz;
    cmd_pub_.publish(cmd);

    const std::string& frame = params_.node.global_frame;
    if (out.replanned) {
        to_ros(out.plan->poses, frame, now, path_msg_);
        plan_pub_.publish(path_msg_);
    }
    if (local_plan_pub_.getNumSubscribers() > 0) {
        to_ros(out.trajectory->poses, frame, now, path_msg_);
        local_plan_pub_.publish(path_msg_);
    }
    if (markers_pub_.getNumSubscribers() > 0) {
        people_markers(*out.people, frame, now, markers_msg_);
        markers_pub_.publish(markers_msg_);
    }
    if (last_costmap_publish_.isZero() ||
        (now - last_costmap_publish_).toSec() >= params_.node.costmap_publish_period || now < last_costmap_publish_) {
        last_costmap_publish_ = now;
        to_ros(navigator_->global_costmap(), frame, now, grid_scratch_, grid_msg_);
        global_costmap_pub_.publish(grid_msg_);
        to_ros(navigator_->local_costmap(), frame, now, grid_scratch_, grid_msg_);
        local_costmap_pub_.publish(grid_msg_);
    }
}

void NavigatorNode::publish_diagnostics(const ros::Time& now, unsigned char level, const std::string& message) {
    DiagnosticStatus& s = diag_msg_.status[0];
    const bool changed = s.level != level || s.message != message;
    if (!changed && !diag_msg_.header.stamp.isZero() && (now - diag_msg_.header.stamp).toSec() < kDiagnosticsPeriod &&
        now >= diag_msg_.header.stamp)
        return;
    diag_msg_.header.stamp = now;
    s.level = level;
    s.name = "emonav_navigator: navigation";
    s.hardware_id = ros::this_node::getName();
    s.message = message;
    s.values.clear();
    if (navigator_) {
        const nav::NavigatorOutput& o = navigator_->output();
        const nav::NavigatorStats& st = navigator_->stats();
        s.values.push_back(key_value("status", std::string(nav::to_string(o.status))));
        s.values.push_back(key_value("people", std::to_string(o.people ? o.people->size() : 0)));
        s.values.push_back(key_value("replans", std::to_string(st.replans)));
        s.values.push_back(key_value("safety_cuts", std::to_string(st.safety_cuts)));
        s.values.push_back(key_value("has_goal", navigator_->goal() ? "true" : "false"));
    }
    diag_pub_.publish(diag_msg_);
}

}  // namespace emonav_ros
