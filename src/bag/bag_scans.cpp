// Labelled scans from a ROS 1 bag (bag_scans.hpp).
#include "bag_scans.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <geometry_msgs/PoseArray.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include "emonav/core/error.hpp"

namespace emonav::bag {

namespace {

using Centres = std::vector<core::Vec2>;

std::string file_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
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
    try {
        bag.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
        throw Error(path + ": not a readable ROS bag: " + e.what());
    }
    try {
        std::set<std::string> topics;
        {
            rosbag::View all(bag);
            for (const rosbag::ConnectionInfo* c : all.getConnections()) topics.insert(c->topic);
        }
        auto normalised = [](const std::string& t) { return t.empty() || t[0] == '/' ? t : "/" + t; };
        const std::string scan_topic = normalised(params.scan_topic);
        if (!topics.count(scan_topic)) {
            std::string list;
            for (const auto& t : topics) list += (list.empty() ? "" : ", ") + t;
            throw Error(path + ": no topic " + scan_topic + " (the bag has: " + (list.empty() ? "none" : list) + ")");
        }
        const std::string positions_topic = normalised(params.positions_topic);
        const bool labelled = !positions_topic.empty() && topics.count(positions_topic);
        const auto centres = labelled ? read_centres(bag, positions_topic) : std::map<std::uint64_t, Centres>{};

        std::vector<perception::LabelledScan> out;
        rosbag::View view(bag, rosbag::TopicQuery(scan_topic));
        for (const rosbag::MessageInstance& m : view) {
            const auto msg = m.instantiate<sensor_msgs::LaserScan>();
            if (!msg)
                throw Error(path + ": topic " + scan_topic + " holds " + m.getDataType() + ", not sensor_msgs/LaserScan");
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

}  // namespace emonav::bag
