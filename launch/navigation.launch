<!-- The local costmap (and planner) in a nodelet manager, in one of the paper's three modes:
     fused = Velodyne + footpath scan (+ footpath points clearing), the paper's method, outdoors with
     every point of the obstacle cloud marking too;
     lidar_only = Velodyne only; ss_only = footpath scan (+ footpath points) only. -->
<launch>
  <arg name="mode" default="fused" doc="fused | lidar_only | ss_only"/>
  <arg name="manager" default="" doc="nodelet manager to join; empty starts /navigation_manager"/>
  <arg name="velodyne_points" default="/velodyne_points" doc="the Jackal publishes mid/points"/>
  <arg name="velodyne_as_scan" default="false"
       doc="flatten the Velodyne cloud into a LaserScan (a second CloudToScan) instead of marking its points"/>
  <arg name="footpath_scan" default="/footpath/scan"/>
  <arg name="footpath_points" default="/footpath/footpath_points"/>
  <arg name="footpath_obstacles" default="/footpath/obstacle_points"
       doc="the camera's obstacle cloud, for mark_obstacle_cloud"/>
  <arg name="environment" default="outdoor" doc="outdoor | indoor: sets mark_obstacle_cloud's default"/>
  <arg name="mark_obstacle_cloud" default="$(eval arg('environment') == 'outdoor')"
       doc="fused: every point of the camera's obstacle cloud marks, not only the footpath scan's nearest per
            bearing (outdoors the background is lawn; indoors floor seen through a glass pane is background too)"/>
  <arg name="odom" default="/odom" doc="nav_msgs/Odometry for the current velocity (Jackal: /odometry/filtered)"/>
  <arg name="cmd_vel" default="/cmd_vel" doc="Jackal: /cmd_vel (twist_mux) or /jackal_velocity_controller/cmd_vel"/>
  <arg name="costmap_params" default="" doc="a YAML file loaded into the costmap last: overrides of config/costmap.yaml"/>
  <arg name="planner_params" default="" doc="a YAML file loaded into the planner last: overrides of config/planner.yaml"/>

  <arg name="sources" value="$(eval {'fused': 'velodyne footpath_scan footpath_points' + (' footpath_obstacles' if arg('mark_obstacle_cloud') else ''),
                                      'lidar_only': 'velodyne',
                                      'ss_only': 'footpath_scan footpath_points'}[arg('mode')])"/>
  <arg name="own_manager" value="$(eval arg('manager') == '')"/>
  <arg name="manager_name" value="$(eval '/navigation_manager' if arg('manager') == '' else arg('manager'))"/>

  <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="navigation_manager" args="manager"
        output="screen"/>

  <!-- The Velodyne as a 360 deg scan of its 0.1..1.0 m band in base_link (as a Jackal's
       pointcloud_to_laserscan would make it), for users whose costmaps take scans only. -->
  <node if="$(eval arg('velodyne_as_scan') and arg('mode') != 'ss_only')" pkg="nodelet" type="nodelet"
        name="velodyne_to_scan" args="load footpath_nav/CloudToScan $(arg manager_name) --no-bond" output="screen">
    <remap from="cloud_in" to="$(arg velodyne_points)"/>
    <remap from="scan" to="/velodyne/scan"/>
    <param name="target_frame" value="base_link"/>
    <param name="transform_tolerance" value="0.05"/>
    <param name="min_height" value="0.1"/>
    <param name="max_height" value="1.0"/>
    <param name="angle_min" value="-3.14159265"/>
    <param name="angle_max" value="3.14159265"/>
    <param name="angle_increment" value="0.00349066"/>
    <param name="scan_time" value="0.1"/>
    <param name="range_min" value="0.5"/>
    <param name="range_max" value="30.0"/>
    <param name="use_inf" value="true"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="costmap" args="load footpath_nav/Costmap $(arg manager_name) --no-bond"
        output="screen">
    <rosparam command="load" file="$(find footpath_nav)/config/costmap.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/footprint.yaml"/>
    <param name="obstacles/observation_sources" value="$(arg sources)"/>
    <!-- With the camera: free cells it has not seen as footpath cost 100, so plans keep to the
         footpath it has seen (the lawn beside and behind the robot is otherwise as free as the
         path). lidar_only: off, as costmap_2d. -->
    <param name="unseen_footpath_cost" value="$(eval 0 if arg('mode') == 'lidar_only' else 100)"/>
    <param name="obstacles/velodyne/topic" value="$(eval '/velodyne/scan' if arg('velodyne_as_scan') else arg('velodyne_points'))"/>
    <param if="$(arg velodyne_as_scan)" name="obstacles/velodyne/data_type" value="LaserScan"/>
    <param if="$(arg velodyne_as_scan)" name="obstacles/velodyne/min_obstacle_height" value="-0.5"/>
    <param if="$(arg velodyne_as_scan)" name="obstacles/velodyne/inf_is_valid" value="true"/>
    <param name="obstacles/footpath_scan/topic" value="$(arg footpath_scan)"/>
    <param name="obstacles/footpath_points/topic" value="$(arg footpath_points)"/>
    <param name="obstacles/footpath_obstacles/topic" value="$(arg footpath_obstacles)"/>
  </node>
  <!-- After the node, not inside it: roslaunch sets a node's <param>s after its <rosparam>s. -->
  <rosparam if="$(eval arg('costmap_params') != '')" ns="costmap" command="load" file="$(arg costmap_params)"/>

  <node pkg="nodelet" type="nodelet" name="planner" args="load footpath_nav/Planner $(arg manager_name) --no-bond"
        output="screen">
    <rosparam command="load" file="$(find footpath_nav)/config/planner.yaml"/>
    <rosparam command="load" file="$(find footpath_nav)/config/footprint.yaml"/>
    <!-- With the camera, free cells are footpath it has seen (its footpath points clear them):
         make unseen cells 10x dearer than those so paths keep to the footpath (measured in the
         simulator's outdoor_grass, 2026-12-13, e3161e8: 2.4 s unsafe time instead of 12.9 s). The LiDAR alone frees
         only the cells along its rays to obstacles; there a high price would herd paths into
         those rays, so it keeps the default. -->
    <param name="GlobalPlanner/unknown_cost" value="$(eval 20 if arg('mode') == 'lidar_only' else 150)"/>
    <remap from="costs" to="costmap/costs"/>
    <remap from="costmap_status" to="costmap/status"/>
    <remap from="costmap_reset" to="costmap/reset"/>
    <remap from="costmap_clear" to="costmap/clear"/>
    <remap from="walkers" to="costmap/walkers"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
  <rosparam if="$(eval arg('planner_params') != '')" ns="planner" command="load" file="$(arg planner_params)"/>
</launch>
