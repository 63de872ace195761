<!-- The real move_base (ROS Noetic: apt install ros-noetic-move-base ros-noetic-navfn
     ros-noetic-base-local-planner ros-noetic-clear-costmap-recovery ros-noetic-rotate-recovery)
     fed by footpath_nav's perception chain, for users who prefer it to footpath_nav's own
     Costmap and Planner nodelets. Not packaged on Debian 12: there, use footpath_nav.launch.

       roslaunch footpath_nav move_base.launch velodyne_points:=/mid/points -->
<launch>
  <arg name="perception" default="true" doc="start the perception chain (camera -> footpath/scan)"/>
  <arg name="manager" default="" doc="nodelet manager for perception (e.g. the camera's)"/>
  <arg name="environment" default="outdoor" doc="outdoor | indoor: which shipped model"/>
  <arg name="model" default="$(find footpath_nav)/models/footpath_$(arg environment).onnx"/>
  <arg name="input_width" default="224"/>
  <arg name="input_height" default="160"/>
  <arg name="image" default="/camera/color/image_raw"/>
  <arg name="points" default="/camera/depth_registered/points"/>
  <arg name="velodyne_points" default="/velodyne_points" doc="Jackal: /mid/points"/>
  <arg name="odom" default="/odom"/>
  <arg name="cmd_vel" default="/cmd_vel"/>

  <include if="$(arg perception)" file="$(find footpath_nav)/launch/perception.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="input_width" value="$(arg input_width)"/>
    <arg name="input_height" value="$(arg input_height)"/>
    <arg name="image" value="$(arg image)"/>
    <arg name="points" value="$(arg points)"/>
  </include>

  <node pkg="move_base" type="move_base" name="move_base" output="screen" respawn="false">
    <rosparam command="load" file="$(find footpath_nav)/config/move_base/costmap_common_params.yaml" ns="local_costmap"/>
    <rosparam command="load" file="$(find footpath_nav)/config/move_base/costmap_common_params.yaml" ns="global_costmap"/>
    <rosparam command="load" file="$(find footpath_nav)/config/move_base/local_costmap_params.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/move_base/global_costmap_params.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/move_base/base_local_planner_params.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/move_base/move_base_params.yaml"/>
    <param name="local_costmap/obstacles/velodyne/topic" value="$(arg velodyne_points)"/>
    <param name="global_costmap/obstacles/velodyne/topic" value="$(arg velodyne_points)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
