<?xml version="1.0"?>
<package format="2">
  <name>emonav_ros</name>
  <version>0.1.0</version>
  <description>ROS 1 nodes around emonav: emonav_navigator (the library's SocialNavigator on scan, odometry,
    tf and a people topic with emotions) and emonav_sim (the Box2D world as a ROS world), the
    EmotionPerson/EmotionPeople messages, launch files and rostests.</description>
  <maintainer email="dev@emonav.invalid">emonav developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>emonav</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
</package>
