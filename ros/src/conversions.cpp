// Conversions between ROS 1 messages and emonav's types (include/emonav_ros/conversions.hpp).
#include "emonav_ros/conversions.hpp"

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/costmap/occupancy_grid.hpp"

namespace emonav_ros {

namespace {

double yaw_of(double x, double y, double z, double w) {
    return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
    geometry_msgs::Quaternion q;
    q.z = std::sin(0.5 * yaw);
    q.w = std::cos(0.5 * yaw);
    return q;
}

// "person_12" -> 12; -1 when the name does not end in '_' and digits.
int id_from_name(const std::string& name) {
    const auto underscore = name.find_last_of('_');
    if (underscore == std::string::npos || underscore + 1 >= name.size()) return -1;
    const std::string digits = name.substr(underscore + 1);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return -1;
    return std::atoi(digits.c_str());
}

visualization_msgs::Marker marker(const std::string& ns, int id, int type, const std::string& frame,
                                  const ros::Time& stamp) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    return m;
}

}  // namespace

void to_emonav(const sensor_msgs::LaserScan& in, en::core::LaserScan& out) {
    out.angle_min = in.angle_min;
    out.angle_increment = in.angle_increment;
    out.time_increment = in.time_increment;
    out.scan_time = in.scan_time;
    out.range_min = in.range_min;
    out.range_max = in.range_max;
    out.ranges.assign(in.ranges.begin(), in.ranges.end());
    out.intensities.assign(in.intensities.begin(), in.intensities.end());
}

void to_ros(const en::core::LaserScan& in, sensor_msgs::LaserScan& out) {
    out.angle_min = static_cast<float>(in.angle_min);
    out.angle_increment = static_cast<float>(in.angle_increment);
    out.angle_max = static_cast<float>(in.angle_max());
    out.time_increment = static_cast<float>(in.time_increment);
    out.scan_time = static_cast<float>(in.scan_time);
    out.range_min = static_cast<float>(in.range_min);
    out.range_max = static_cast<float>(in.range_max);
    out.ranges.assign(in.ranges.begin(), in.ranges.end());
    out.intensities.assign(in.intensities.begin(), in.intensities.end());
}

en::core::Pose2 to_pose2(const geometry_msgs::Pose& p) {
    const auto& q = p.orientation;
    return {p.position.x, p.position.y, yaw_of(q.x, q.y, q.z, q.w)};
}

en::core::Pose2 to_pose2(const geometry_msgs::Transform& t) {
    const auto& q = t.rotation;
    return {t.translation.x, t.translation.y, yaw_of(q.x, q.y, q.z, q.w)};
}

geometry_msgs::Pose to_pose_msg(const en::core::Pose2& p) {
    geometry_msgs::Pose out;
    out.position.x = p.position.x();
    out.position.y = p.position.y();
    out.orientation = yaw_quaternion(p.yaw);
    return out;
}

geometry_msgs::Transform to_transform_msg(const en::core::Pose2& p) {
    geometry_msgs::Transform out;
    out.translation.x = p.position.x();
    out.translation.y = p.position.y();
    out.rotation = yaw_quaternion(p.yaw);
    return out;
}

void to_ros(const en::costmap::Costmap2D& map, const std::string& frame, const ros::Time& stamp,
            std::vector<std::int8_t>& scratch, nav_msgs::OccupancyGrid& out) {
    en::costmap::to_occupancy_grid(map, scratch);
    out.header.frame_id = frame;
    out.header.stamp = stamp;
    out.info.map_load_time = stamp;
    out.info.resolution = static_cast<float>(map.resolution());
    out.info.width = map.size_x();
    out.info.height = map.size_y();
    out.info.origin = geometry_msgs::Pose();
    out.info.origin.position.x = map.origin().x();
    out.info.origin.position.y = map.origin().y();
    out.info.origin.orientation.w = 1.0;
    out.data.assign(scratch.begin(), scratch.end());
}

en::costmap::Costmap2D from_occupancy_grid(const nav_msgs::OccupancyGrid& grid, bool track_unknown) {
    constexpr std::string_view what = "nav_msgs/OccupancyGrid";
    const auto& info = grid.info;
    en::require(info.width > 0, what, "info.width", info.width, "must be > 0");
    en::require(info.height > 0, what, "info.height", info.height, "must be > 0");
    en::require(std::isfinite(info.resolution) && info.resolution > 0.0f, what, "info.resolution", info.resolution,
                "must be finite and > 0");
    const std::size_t cells = static_cast<std::size_t>(info.width) * info.height;
    en::require(grid.data.size() == cells, what, "data", grid.data.size(), "must hold width * height values");
    const en::core::Pose2 origin = to_pose2(info.origin);
    en::require(std::abs(origin.yaw) < 1e-6, what, "info.origin.orientation", origin.yaw,
                "must be axis-aligned (yaw 0): emonav grids are not rotated");
    en::costmap::Costmap2D map(info.width, info.height, info.resolution, origin.position);
    for (unsigned y = 0; y < info.height; ++y)
        for (unsigned x = 0; x < info.width; ++x)
            map.set_cost(x, y,
                         en::costmap::published_occupancy_to_cost(grid.data[y * info.width + x], true, track_unknown));
    return map;
}

void to_ros(const std::vector<en::core::Pose2>& poses, const std::string& frame, const ros::Time& stamp,
            nav_msgs::Path& out) {
    out.header.frame_id = frame;
    out.header.stamp = stamp;
    out.poses.resize(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        out.poses[i].header = out.header;
        out.poses[i].pose = to_pose_msg(poses[i]);
    }
}

void to_emonav(const EmotionPeople& in, std::vector<en::proxemics::Person>& out) {
    out.clear();
    out.reserve(in.people.size());
    for (std::size_t i = 0; i < in.people.size(); ++i) {
        const EmotionPerson& m = in.people[i];
        const std::string where = "EmotionPeople.people[" + std::to_string(i) + "] (" + m.name + ")";
        en::proxemics::Person p;
        const int id = id_from_name(m.name);
        p.id = id >= 0 ? id : static_cast<int>(i);
        p.position = en::core::Vec2(m.position.x, m.position.y);
        p.velocity = en::core::Vec2(m.velocity.x, m.velocity.y);
        try {
            p.emotion = en::proxemics::parse_emotion(m.emotion, where + ".emotion");
            p.age = en::proxemics::parse_age_group(m.age_group.empty() ? "adult" : m.age_group, where + ".age_group");
            p.emotion_confidence = m.emotion_confidence;
            p.track_confidence = m.reliability;
            p.validate(where);
        } catch (...) {
            out.clear();
            throw;
        }
        out.push_back(p);
    }
}

EmotionPerson to_msg(const en::proxemics::Person& p) {
    EmotionPerson m;
    m.name = "person_" + std::to_string(p.id);
    m.position.x = p.position.x();
    m.position.y = p.position.y();
    m.velocity.x = p.velocity.x();
    m.velocity.y = p.velocity.y();
    m.reliability = p.track_confidence;
    m.emotion = std::string(en::proxemics::to_string(p.emotion));
    m.emotion_confidence = p.emotion_confidence;
    m.age_group = std::string(en::proxemics::to_string(p.age));
    return m;
}

std_msgs::ColorRGBA emotion_colour(en::proxemics::Emotion e, float alpha) {
    const auto rgba = [alpha](float r, float g, float b) {
        std_msgs::ColorRGBA c;
        c.r = r;
        c.g = g;
        c.b = b;
        c.a = alpha;
        return c;
    };
    switch (e) {
        case en::proxemics::Emotion::happy: return rgba(0.1f, 0.75f, 0.2f);
        case en::proxemics::Emotion::neutral: return rgba(0.2f, 0.4f, 0.9f);
        case en::proxemics::Emotion::angry: return rgba(0.9f, 0.1f, 0.1f);
        case en::proxemics::Emotion::unknown: break;
    }
    return rgba(0.55f, 0.55f, 0.55f);
}

void people_markers(const std::vector<en::nav::PlannedPerson>& people, const std::string& frame, const ros::Time& stamp,
                    visualization_msgs::MarkerArray& out) {
    out.markers.clear();
    visualization_msgs::Marker clear;
    clear.header.frame_id = frame;
    clear.header.stamp = stamp;
    clear.action = visualization_msgs::Marker::DELETEALL;
    out.markers.push_back(clear);
    for (const en::nav::PlannedPerson& pp : people) {
        const en::proxemics::Person& p = pp.person;
        auto body = marker("people", p.id, visualization_msgs::Marker::CYLINDER, frame, stamp);
        body.pose.position.x = p.position.x();
        body.pose.position.y = p.position.y();
        body.pose.position.z = 0.85;
        body.scale.x = body.scale.y = 0.4;
        body.scale.z = 1.7;
        body.color = emotion_colour(p.emotion, 0.9f);
        out.markers.push_back(body);

        auto zone = marker("planned_zone", p.id, visualization_msgs::Marker::CYLINDER, frame, stamp);
        zone.pose.position = body.pose.position;
        zone.pose.position.z = 0.01;
        zone.scale.x = zone.scale.y = 2.0 * pp.planned_radius;
        zone.scale.z = 0.02;
        zone.color = emotion_colour(p.emotion, 0.35f);
        out.markers.push_back(zone);

        auto ring = marker("kept_zone", p.id, visualization_msgs::Marker::LINE_STRIP, frame, stamp);
        ring.scale.x = 0.03;
        ring.color = emotion_colour(p.emotion, 1.0f);
        constexpr int kSegments = 48;
        ring.points.resize(kSegments + 1);
        for (int k = 0; k <= kSegments; ++k) {
            const double a = 2.0 * M_PI * k / kSegments;
            ring.points[static_cast<std::size_t>(k)].x = p.position.x() + pp.effective_radius * std::cos(a);
            ring.points[static_cast<std::size_t>(k)].y = p.position.y() + pp.effective_radius * std::sin(a);
            ring.points[static_cast<std::size_t>(k)].z = 0.03;
        }
        out.markers.push_back(ring);

        auto label = marker("label", p.id, visualization_msgs::Marker::TEXT_VIEW_FACING, frame, stamp);
        label.pose.position = body.pose.position;
        label.pose.position.z = 2.0;
        label.scale.z = 0.25;
        label.color = emotion_colour(p.emotion, 1.0f);
        char text[64];
        std::snprintf(text, sizeof text, "%s %.2f m", std::string(en::proxemics::to_string(p.emotion)).c_str(),
                      pp.planned_radius);
        label.text = text;
        out.markers.push_back(label);
    }
}

}  // namespace emonav_ros
