<!-- The local costmap (and planner) in a nodelet manager, in one of the paper's three modes:
     fused = Velodyne + footpath scan (+ footpath points clearing), the paper's method;
     lidar_only = Velodyne only; ss_only = footpath scan (+ footpath points) only. -->
<launch>
  <arg name="mode" default="fused" doc="fused | lidar_only | ss_only"/>
  <arg name="manager" default="" doc="nodelet manager to join; empty starts /navigation_manager"/>
  <arg name="velodyne_points" default="/velodyne_points" doc="the Jackal publishes mid/points"/>
  <arg name="footpath_scan" default="/footpath/scan"/>
  <arg name="footpath_points" default="/footpath/footpath_points"/>
  <arg name="odom" default="/odom" doc="nav_msgs/Odometry for the current velocity (Jackal: /odometry/filtered)"/>
  <arg name="cmd_vel" default="/cmd_vel" doc="Jackal: /cmd_vel (twist_mux) or /jackal_velocity_controller/cmd_vel"/>

  <arg name="sources" value="$(eval {'fused': 'velodyne footpath_scan footpath_points',
                                      'lidar_only': 'velodyne',
                                      'ss_only': 'footpath_scan footpath_points'}[arg('mode')])"/>
  <arg name="own_manager" value="$(eval arg('manager') == '')"/>
  <arg name="manager_name" value="$(eval '/navigation_manager' if arg('manager') == '' else arg('manager'))"/>

  <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="navigation_manager" args="manager"
        output="screen"/>

  <node pkg="nodelet" type="nodelet" name="costmap" args="load footpath_nav/Costmap $(arg manager_name)"
        output="screen">
    <rosparam command="load" file="$(find footpath_nav)/config/costmap.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/footprint.yaml"/>
    <param name="obstacles/observation_sources" value="$(arg sources)"/>
    <param name="obstacles/velodyne/topic" value="$(arg velodyne_points)"/>
    <param name="obstacles/footpath_scan/topic" value="$(arg footpath_scan)"/>
    <param name="obstacles/footpath_points/topic" value="$(arg footpath_points)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="planner" args="load footpath_nav/Planner $(arg manager_name)"
        output="screen">
    <rosparam command="load" file="$(find footpath_nav)/config/planner.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/footprint.yaml"/>
    <remap from="costmap" to="costmap/costmap"/>
    <remap from="costmap_status" to="costmap/status"/>
    <remap from="costmap_reset" to="costmap/reset"/>
    <remap from="costmap_clear" to="costmap/clear"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
