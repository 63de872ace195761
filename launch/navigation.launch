<!-- The local costmap (and planner) in a nodelet manager, in one of the paper's three modes:
     fused = Velodyne + footpath scan (+ footpath points clearing), the paper's method;
     lidar_only = Velodyne only; ss_only = footpath scan (+ footpath points) only. -->
<launch>
  <arg name="mode" default="fused" doc="fused | lidar_only | ss_only"/>
  <arg name="manager" default="" doc="nodelet manager to join; empty starts /navigation_manager"/>
  <arg name="velodyne_points" default="/velodyne_points" doc="the Jackal publishes mid/points"/>
  <arg name="footpath_scan" default="/footpath/scan"/>
  <arg name="footpath_points" default="/footpath/footpath_points"/>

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
    <param name="obstacles/observation_sources" value="$(arg sources)"/>
    <param name="obstacles/velodyne/topic" value="$(arg velodyne_points)"/>
    <param name="obstacles/footpath_scan/topic" value="$(arg footpath_scan)"/>
    <param name="obstacles/footpath_points/topic" value="$(arg footpath_points)"/>
  </node>
</launch>
