#pragma once
/// \file
/// Conversions between ROS 1 messages and emonav's types. Pure functions: no node handle, no tf, no
/// parameter server; each reuses the caller's output object so that a node converting every scan keeps
/// its buffers' capacity. REP-103 units and frames on both sides.

#include <cstdint>
#include <string>
#include <vector>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/nav/social_navigator.hpp"
#include "emonav/planning/path.hpp"
#include "emonav/proxemics/person.hpp"
#include "emonav_ros/EmotionPeople.h"

namespace emonav_ros {

namespace en = emonav;

/// Copies a sensor_msgs/LaserScan into `out` (same fields; NaN, inf and out-of-range ranges stay beams
/// without a return). Does not validate: the navigator does (and throws emonav::Error naming the field).
void to_emonav(const sensor_msgs::LaserScan& in, en::core::LaserScan& out);
/// The inverse of to_emonav (header left to the caller).
void to_ros(const en::core::LaserScan& in, sensor_msgs::LaserScan& out);

/// The planar pose (x, y, yaw about z) of a 3D pose or transform; roll and pitch are dropped.
en::core::Pose2 to_pose2(const geometry_msgs::Pose& p);
en::core::Pose2 to_pose2(const geometry_msgs::Transform& t);
/// A 3D pose or transform at z = 0 with the yaw as a rotation about z.
geometry_msgs::Pose to_pose_msg(const en::core::Pose2& p);
geometry_msgs::Transform to_transform_msg(const en::core::Pose2& p);

/// A costmap as nav_msgs/OccupancyGrid with costmap_2d's publisher table (0 -> 0, 1..252 -> 1..98,
/// 253 -> 99, 254 -> 100, 255 -> -1; emonav::costmap::to_occupancy_grid), row 0 at the origin.
/// `scratch` is reused between calls.
void to_ros(const en::costmap::Costmap2D& map, const std::string& frame, const ros::Time& stamp,
            std::vector<std::int8_t>& scratch, nav_msgs::OccupancyGrid& out);
/// A map_server map as an emonav static map, cell by cell with costmap_2d's static-layer reading
/// (trinary; -1 unknown, or free when `track_unknown` is false; >= 100 lethal). The grid's origin must be
/// axis-aligned (yaw 0): throws emonav::Error naming the field otherwise, or when width, height or
/// resolution is zero or the data size is not width * height.
en::costmap::Costmap2D from_occupancy_grid(const nav_msgs::OccupancyGrid& grid, bool track_unknown);

/// A path (map frame) as nav_msgs/Path; `out.poses` keeps its capacity.
void to_ros(const std::vector<en::core::Pose2>& poses, const std::string& frame, const ros::Time& stamp,
            nav_msgs::Path& out);

/// People from an EmotionPeople message (positions in its header's frame, taken as the map frame by the
/// caller) into `out` (cleared first). Track ids come from the names ("person_<id>": the number after
/// the last '_'), or the index when a name has none. Throws emonav::Error naming the person and field on
/// an unknown emotion or age group, a non-finite position or velocity, or a confidence outside [0, 1];
/// `out` is then left empty.
void to_emonav(const EmotionPeople& in, std::vector<en::proxemics::Person>& out);
/// One person as an EmotionPerson ("person_<id>").
EmotionPerson to_msg(const en::proxemics::Person& p);

/// RGBA of an emotion's zone marker: happy green, neutral blue, angry red, unknown grey.
std_msgs::ColorRGBA emotion_colour(en::proxemics::Emotion e, float alpha);

/// The navigator's people as markers (namespace "people": a body cylinder per person coloured by
/// emotion; "planned_zone": a flat disc of the planned radius; "kept_zone": a ring of the effective
/// radius kept this tick; "label": the emotion and radius as text). Ids are stable per person; markers of
/// people no longer seen are deleted (DELETEALL first). `out.markers` keeps its capacity.
void people_markers(const std::vector<en::nav::PlannedPerson>& people, const std::string& frame, const ros::Time& stamp,
                    visualization_msgs::MarkerArray& out);

}  // namespace emonav_ros
