// Labelled scans and odometry from a ROS 1 bag (bag_scans.hpp).
#include "bag_scans.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <geometry_msgs/PoseArray.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include "emonav/core/error.hpp"

namespace emonav::bag {

namespace {

using Centres = std::vector<core::Vec2>;

std::string file_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string normalised(const std::string& topic) { return topic.empty() || topic[0] == '/' ? topic : "/" + topic; }

void open_bag(rosbag::Bag& bag, const std::string& path) {
    try {
        bag.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
        throw Error(path + ": not a readable ROS bag: " + e.what());
    }
}

std::set<std::string> bag_topics(const rosbag::Bag& bag) {
    std::set<std::string> topics;
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) topics.insert(c->topic);
    return topics;
}

// `topic` with a leading slash; throws naming the bag's topics when the bag does not have it.
std::string require_topic(const std::string& path, const std::set<std::string>& topics, const std::string& topic) {
    const std::string t = normalised(topic);
    if (topics.count(t)) return t;
    std::string list;
    for (const auto& name : topics) list += (list.empty() ? "" : ", ") + name;
    throw Error(path + ": no topic " + t + " (the bag has: " + (list.empty() ? "none" : list) + ")");
}

double yaw_of(const geometry_msgs::Quaternion& q) {
    return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// Every PoseArray on the positions topic, by header stamp [ns].
std::map<std::uint64_t, Centres> read_centres(const rosbag::Bag& bag, const std::string& topic) {
    std::map<std::uint64_t, Centres> out;
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
        const auto poses = m.instantiate<geometry_msgs::PoseArray>();
        if (!poses) continue;
        Centres& c = out[poses->header.stamp.toNSec()];
        c.clear();
        for (const auto& p : poses->poses) c.emplace_back(p.position.x, p.position.y);
    }
    return out;
}

// The centres listed for a scan stamped `stamp`: the same stamp, else the latest before it.
const Centres* centres_for(const std::map<std::uint64_t, Centres>& all, std::uint64_t stamp) {
    auto it = all.upper_bound(stamp);
    if (it == all.begin()) return nullptr;
    return &std::prev(it)->second;
}

void label(const core::LaserScan& scan, const Centres* centres, double radius, std::vector<std::int8_t>& labels) {
    labels.assign(scan.size(), perception::kBeamUnknown);
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_valid(i)) continue;
        labels[i] = perception::kBeamNotLeg;
        if (!centres) continue;
        const double a = scan.angle(i), r = scan.ranges[i];
        const core::Vec2 p(r * std::cos(a), r * std::sin(a));
        for (const core::Vec2& c : *centres)
            if ((p - c).norm() <= radius) {
                labels[i] = perception::kBeamLeg;
                break;
            }
    }
}

}  // namespace

void BagScanParams::validate() const {
    constexpr std::string_view self = "BagScanParams";
    require(!scan_topic.empty(), self, "scan_topic", scan_topic, "is required (--topic)");
    require(std::isfinite(match_radius) && match_radius > 0.0, self, "match_radius", match_radius,
            "must be finite and > 0");
}

std::vector<perception::LabelledScan> read_bag_scans(const std::string& path, const BagScanParams& params) {
    params.validate();
    rosbag::Bag bag;
    open_bag(bag, path);
    try {
        const std::set<std::string> topics = bag_topics(bag);
        const std::string scan_topic = require_topic(path, topics, params.scan_topic);
        const std::string positions_topic = normalised(params.positions_topic);
        const bool labelled = !positions_topic.empty() && topics.count(positions_topic);
        const auto centres = labelled ? read_centres(bag, positions_topic) : std::map<std::uint64_t, Centres>{};

        std::vector<perception::LabelledScan> out;
        rosbag::View view(bag, rosbag::TopicQuery(scan_topic));
        for (const rosbag::MessageInstance& m : view) {
            const auto msg = m.instantiate<sensor_msgs::LaserScan>();
            if (!msg)
                throw Error(path + ": topic " + scan_topic + " holds " + m.getDataType() +
                            ", not sensor_msgs/LaserScan");
            perception::LabelledScan s;
            s.dataset = "bag";
            s.file = file_name(path);
            s.topic = scan_topic;
            s.scan_id = static_cast<long long>(out.size());
            s.stamp = msg->header.stamp.toSec();
            s.scan.angle_min = msg->angle_min;
            s.scan.angle_increment = msg->angle_increment;
            s.scan.time_increment = msg->time_increment;
            s.scan.scan_time = msg->scan_time;
            s.scan.range_min = msg->range_min;
            s.scan.range_max = msg->range_max;
            s.scan.ranges.assign(msg->ranges.begin(), msg->ranges.end());
            s.scan.validate(path + ": " + scan_topic + " scan " + std::to_string(out.size()));
            label(s.scan, labelled ? centres_for(centres, msg->header.stamp.toNSec()) : nullptr, params.match_radius,
                  s.labels);
            out.push_back(std::move(s));
        }
        return out;
    } catch (const rosbag::BagException& e) {
        throw Error(path + ": " + e.what());
    }
}

void BagOdometryParams::validate() const {
    constexpr std::string_view self = "BagOdometryParams";
    require(!odom_topic.empty(), self, "odom_topic", odom_topic, "is required (--odom-topic)");
    require(!scan_topic.empty(), self, "scan_topic", scan_topic, "is required (--scan-topic)");
}

std::vector<perception::OdometrySample> read_bag_odometry(const std::string& path, const BagOdometryParams& params) {
    params.validate();
    rosbag::Bag bag;
    open_bag(bag, path);
    try {
        const std::set<std::string> topics = bag_topics(bag);
        const std::string scan_topic = require_topic(path, topics, params.scan_topic);
        const std::string odom_topic = require_topic(path, topics, params.odom_topic);

        std::string scan_frame;
        for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(scan_topic))) {
            const auto msg = m.instantiate<sensor_msgs::LaserScan>();
            if (!msg)
                throw Error(path + ": topic " + scan_topic + " holds " + m.getDataType() +
                            ", not sensor_msgs/LaserScan");
            scan_frame = msg->header.frame_id;
            break;
        }
        if (scan_frame.empty()) throw Error(path + ": topic " + scan_topic + ": no scan with a frame_id");

        // Each static frame's parent and its pose there.
        std::map<std::string, std::pair<std::string, core::Pose2>> parent;
        const std::string tf_topic = normalised(params.tf_static_topic);
        if (!tf_topic.empty() && topics.count(tf_topic))
            for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(tf_topic)))
                if (const auto tf = m.instantiate<tf2_msgs::TFMessage>())
                    for (const auto& t : tf->transforms)
                        parent[t.child_frame_id] = {t.header.frame_id,
                                                    core::Pose2(t.transform.translation.x, t.transform.translation.y,
                                                                yaw_of(t.transform.rotation))};

        // The scan frame in an odometry child frame, through the static transforms.
        std::map<std::string, core::Pose2> mounts;
        auto mount = [&](const std::string& child) {
            if (auto it = mounts.find(child); it != mounts.end()) return it->second;
            core::Pose2 pose;  // the scan frame in `frame`
            std::string frame = scan_frame;
            for (std::size_t hops = 0; frame != child; ++hops) {
                const auto up = parent.find(frame);
                if (up == parent.end() || hops > parent.size())
                    throw Error(path + ": no static transform from odometry child frame '" + child +
                                "' to scan frame '" + scan_frame + "' on " + tf_topic);
                pose = up->second.second.compose(pose);
                frame = up->second.first;
            }
            return mounts[child] = pose;
        };

        std::vector<perception::OdometrySample> out;
        for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(odom_topic))) {
            const auto msg = m.instantiate<nav_msgs::Odometry>();
            if (!msg)
                throw Error(path + ": topic " + odom_topic + " holds " + m.getDataType() + ", not nav_msgs/Odometry");
            const auto& p = msg->pose.pose;
            const core::Pose2 base(p.position.x, p.position.y, yaw_of(p.orientation));
            out.push_back({msg->header.stamp.toSec(), base.compose(mount(msg->child_frame_id))});
        }
        return out;
    } catch (const rosbag::BagException& e) {
        throw Error(path + ": " + e.what());
    }
}

}  // namespace emonav::bag
