<!-- A paper case study as a ROS system: emonav_sim (the scenario's world, /clock) + emonav_navigator
     (+ RViz). From the source tree:
       roslaunch emonav_ros paper_case_study.launch case:=angry_unknown rviz:=true
     Cases: happy_known, happy_unknown, neutral, angry_known, angry_unknown (examples/scenarios/paper/);
     scenario:=FILE runs any other scenario. rate:=0 runs as fast as the navigator answers. -->
<launch>
  <arg name="case" default="angry_known"/>
  <arg name="scenario" default="$(find emonav_ros)/../examples/scenarios/paper/$(arg case).yaml"/>
  <arg name="rate" default="1.0"/>
  <arg name="rviz" default="false"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="emonav_ros" type="emonav_sim" name="emonav_sim" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="lockstep" value="true"/>
  </node>
  <node pkg="emonav_ros" type="emonav_navigator" name="emonav_navigator" output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find emonav_ros)/rviz/emonav.rviz"/>
</launch>
