<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>emonav</name>
  <version>0.1.0</version>
  <description>Social robot navigation with emotion-adaptive proxemics: leg detection, layered costmaps with
    a social layer, Dijkstra and holonomic DWA planners, SII metrics, and a Box2D simulator. Plain CMake,
    no ROS dependency; builds unchanged in a colcon workspace.</description>
  <maintainer email="dev@emonav.invalid">emonav developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>libfcl-dev</depend>
  <depend>libccd-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>box2d</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>libcli11-dev</build_depend>
  <test_depend>catch2</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
