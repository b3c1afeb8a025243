// emonav_sim: the Box2D world as a ROS world (sim_node.hpp).
#include "emonav_ros/sim_node.hpp"

#include <cmath>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "emonav/core/error.hpp"
#include "emonav/metrics/metrics_json.hpp"
#include "emonav/proxemics/policy.hpp"
#include "emonav_ros/EmotionPeople.h"
#include "emonav_ros/conversions.hpp"
#include "emonav_ros/ros_params.hpp"

namespace emonav_ros {

namespace {

namespace sim = emonav::sim;

// The episode judged as `emonav sim` judges it: ground truth, each person against their TRUE zone.
emonav::metrics::EpisodeParams episode_params(const sim::Scenario& sc) {
    emonav::metrics::EpisodeParams ep;
    ep.name = sc.name;
    ep.has_goal = true;
    ep.goal = sc.goal.position;
    ep.goal_tolerance = sc.goal_tolerance;
    ep.robot.radius = sc.pepper.radius;
    ep.clearance_backend = emonav::metrics::ClearanceBackend::analytic;
    ep.reserve_steps = static_cast<std::size_t>(sc.duration * sc.control_rate) + 2;
    return ep;
}

constexpr double kNavigatorWait = 60.0;  // [s] of wall time the lockstep waits for a navigator to start

geometry_msgs::TransformStamped stamped(const emonav::core::Pose2& p, const std::string& parent,
                                        const std::string& child, const ros::Time& stamp) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = parent;
    t.child_frame_id = child;
    t.transform = to_transform_msg(p);
    return t;
}

}  // namespace

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), pnh_(private_nh), params_(read_sim_params(private_nh)), scenario_(sim::load_scenario(params_.scenario)) {
    world_ = std::make_unique<sim::World>(scenario_);
    recorder_ = std::make_unique<emonav::metrics::EpisodeRecorder>(episode_params(scenario_));
    emonav::proxemics::ProxemicsParams truth;
    truth.robot_radius = scenario_.pepper.radius;
    const emonav::proxemics::ProxemicsPolicy policy(truth);
    for (const auto& p : scenario_.people) true_radius_.push_back(policy.radius(p.emotion, 1.0, p.age));
    humans_.resize(scenario_.people.size());

    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 5);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 5);
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    people_pub_ = nh_.advertise<EmotionPeople>("people", 5);
    truth_pub_ = pnh_.advertise<EmotionPeople>("true_people", 5);
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1, true);
    episode_pub_ = pnh_.advertise<std_msgs::String>("episode", 1, true);
    zones_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("true_zones", 1);
    cmd_sub_ = nh_.subscribe("cmd_vel", 1, &SimNode::on_cmd, this);
}

SimNode::~SimNode() = default;

void SimNode::on_cmd(const geometry_msgs::Twist::ConstPtr& msg) {
    cmd_ = {msg->linear.x, msg->linear.y, msg->angular.z};
    ++commands_;
}

void SimNode::publish_state(const ros::Time& stamp) {
    const emonav::core::Pose2 robot = world_->robot_pose();
    const emonav::core::Pose2 odom = world_->odom_pose();
    // map -> odom carries the odometry's drift: robot = (map -> odom) o odom.
    tf_.sendTransform(stamped(robot.compose(odom.inverse()), params_.map_frame, params_.odom_frame, stamp));
    tf_.sendTransform(stamped(odom, params_.odom_frame, params_.base_frame, stamp));

    nav_msgs::Odometry od;
    od.header.stamp = stamp;
    od.header.frame_id = params_.odom_frame;
    od.child_frame_id = params_.base_frame;
    od.pose.pose = to_pose_msg(odom);
    const emonav::core::Twist2 v = world_->robot_velocity();
    od.twist.twist.linear.x = v.vx;
    od.twist.twist.linear.y = v.vy;
    od.twist.twist.angular.z = v.wz;
    odom_pub_.publish(od);

    EmotionPeople seen, truth;
    seen.header.stamp = truth.header.stamp = stamp;
    seen.header.frame_id = truth.header.frame_id = params_.map_frame;
    for (const sim::PersonState& ps : world_->people()) {
        emonav::proxemics::Person p = ps.as_person();
        truth.people.push_back(to_msg(p));
        if (!ps.emotion_known) p.emotion = emonav::proxemics::Emotion::unknown;
        seen.people.push_back(to_msg(p));
    }
    if (params_.publish_people) people_pub_.publish(seen);
    truth_pub_.publish(truth);
    if (zones_pub_.getNumSubscribers() > 0) publish_true_zones(robot, stamp);

    if (params_.publish_scan && world_->scan_due()) {
        world_->laser_scan(scan_);
        sensor_msgs::LaserScan msg;
        to_ros(scan_, msg);
        msg.header.stamp = stamp;
        msg.header.frame_id = params_.laser_frame;
        scan_pub_.publish(msg);
    }
}

void SimNode::publish_true_zones(const emonav::core::Pose2& robot, const ros::Time& stamp) {
    visualization_msgs::MarkerArray zones;
    auto ring = [&](int id, const emonav::core::Vec2& c, double r, const std_msgs::ColorRGBA& colour) {
        visualization_msgs::Marker m;
        m.header.frame_id = params_.map_frame;
        m.header.stamp = stamp;
        m.ns = id < 0 ? "robot" : "true_zone";
        m.id = id;
        m.type = visualization_msgs::Marker::LINE_STRIP;
        m.pose.orientation.w = 1.0;
        m.scale.x = 0.04;
        m.color = colour;
        constexpr int kSegments = 64;
        for (int k = 0; k <= kSegments; ++k) {
            geometry_msgs::Point p;
            p.x = c.x() + r * std::cos(2.0 * M_PI * k / kSegments);
            p.y = c.y() + r * std::sin(2.0 * M_PI * k / kSegments);
            p.z = 0.05;
            m.points.push_back(p);
        }
        zones.markers.push_back(m);
    };
    const auto& people = world_->people();
    for (std::size_t i = 0; i < people.size(); ++i)
        ring(people[i].id, people[i].position, true_radius_[i], emotion_colour(people[i].emotion, 1.0f));
    std_msgs::ColorRGBA white;
    white.r = white.g = white.b = white.a = 1.0f;
    ring(-1, robot.position, scenario_.pepper.radius, white);
    zones_pub_.publish(zones);
}

void SimNode::publish_episode() {
    std_msgs::String msg;
    msg.data = emonav::metrics::to_json(recorder_->metrics(), -1);
    episode_pub_.publish(msg);
    ROS_INFO("emonav_sim: episode %s ended: %s", scenario_.name.c_str(), msg.data.substr(0, 200).c_str());
}

void SimNode::wait_for_command(unsigned long seen, const ros::WallTime& deadline) {
    while (ros::ok() && commands_ == seen && ros::WallTime::now() < deadline)
        ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.005));
}

int SimNode::run() {
    // The world's fixed parts: the map, the laser's mount, the goal.
    nav_msgs::OccupancyGrid map_msg;
    std::vector<std::int8_t> scratch;
    to_ros(world_->static_map(), params_.map_frame, ros::Time(0), scratch, map_msg);
    map_pub_.publish(map_msg);
    static_tf_.sendTransform(stamped(scenario_.laser.mount, params_.base_frame, params_.laser_frame, ros::Time(0)));

    geometry_msgs::PoseStamped goal;  // latched: a navigator started later still gets it
    goal.header.frame_id = params_.map_frame;
    goal.pose = to_pose_msg(scenario_.goal);
    goal_pub_.publish(goal);

    // In lockstep the episode starts when a navigator listens (its cmd_vel publisher is up).
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(kNavigatorWait);
    while (params_.lockstep && ros::ok() && cmd_sub_.getNumPublishers() == 0 && ros::WallTime::now() < give_up)
        ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    if (params_.lockstep && cmd_sub_.getNumPublishers() == 0)
        ROS_WARN("emonav_sim: no cmd_vel publisher after %.0f s: running without a navigator", kNavigatorWait);

    const double dt = scenario_.control_dt();
    const auto dt_ns = static_cast<std::uint64_t>(std::llround(dt * 1e9));
    const long ticks = static_cast<long>(std::ceil(scenario_.duration * scenario_.control_rate - 1e-9));
    bool ended = false;
    double ended_at = 0.0;
    ros::WallTime next_wall = ros::WallTime::now();

    for (long k = 0; ros::ok(); ++k) {
        const ros::Time stamp = ros::Time().fromNSec(static_cast<std::uint64_t>(k) * dt_ns);
        const double t = world_->time();
        rosgraph_msgs::Clock clock;
        clock.clock = stamp;
        publish_state(stamp);
        clock_pub_.publish(clock);

        if (!ended) {
            const emonav::core::Pose2 pose = world_->robot_pose();
            for (std::size_t i = 0; i < humans_.size(); ++i) {
                const sim::PersonState& ps = world_->people()[i];
                emonav::metrics::HumanState& h = humans_[i];
                h.id = ps.id;
                h.position = ps.position;
                h.velocity = ps.velocity;
                h.personal_distance = true_radius_[i];
                h.body_radius = scenario_.people[i].body.body_radius;
                h.emotion = ps.emotion;
                h.age = ps.age;
            }
            recorder_->record(t, pose, humans_);
            if ((pose.position - scenario_.goal.position).norm() <= scenario_.goal_tolerance || k >= ticks) {
                ended = true;
                ended_at = t;
                publish_episode();
            }
        }
        if (ended && params_.exit_after >= 0.0 && t - ended_at >= params_.exit_after) return 0;

        // The navigator's answer to this state, then one control period of physics.
        const unsigned long seen = commands_;
        const ros::WallTime now = ros::WallTime::now();
        if (params_.lockstep && !ended) wait_for_command(seen, now + ros::WallDuration(params_.lockstep_timeout));
        const double rate = ended ? 1.0 : params_.rate;  // after the episode: real time
        if (rate > 0.0) {
            next_wall += ros::WallDuration(dt / rate);
            while (ros::ok() && ros::WallTime::now() < next_wall)
                ros::getGlobalCallbackQueue()->callAvailable(next_wall - ros::WallTime::now());
            if (ros::WallTime::now() - next_wall > ros::WallDuration(1.0)) next_wall = ros::WallTime::now();
        } else {
            ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.0));
        }
        try {
            world_->step(ended ? emonav::core::Twist2{} : cmd_);
        } catch (const emonav::Error& e) {
            ROS_ERROR("emonav_sim: command rejected, stopping: %s", e.what());
            cmd_ = {};
            world_->step(cmd_);
        }
    }
    return 0;
}

}  // namespace emonav_ros
