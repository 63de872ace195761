<!-- The MuJoCo simulator of the Jackal, its RealSense and its Velodyne (docs/simulator.md).
     Publishes /clock (use_sim_time is set), the camera and LiDAR topics, /odom and tf;
     takes /cmd_vel. Ground truth on /footpath_sim/ground_truth (JSON) and ~ground_truth_odom. -->
<launch>
  <arg name="world" default="outdoor_grass" doc="scenario name in worlds/, a path to a world .yaml, or random_outdoor_N / random_indoor_N (a generated world)"/>
  <arg name="pedestrians" default="true"/>
  <arg name="walkers" default="world" doc="world (each pedestrian's reactive key) | scripted (blind to the robot) | reactive (social force)"/>
  <arg name="width" default="424" doc="camera width: 424 or 640"/>
  <arg name="height" default="240" doc="camera height: 240 or 480"/>
  <arg name="camera_rate" default="10.0"/>
  <arg name="lidar_rate" default="10.0"/>
  <arg name="real_time_factor" default="1.0" doc="target sim/wall speed; 0 runs as fast as it can"/>
  <arg name="seed" default="0"/>
  <arg name="randomize" default="false" doc="randomise textures and lighting by seed"/>
  <arg name="noise" default="true"/>
  <arg name="assist_timeout" default="20.0" doc="s without progress before an assist; 0 disables"/>
  <arg name="max_duration" default="0.0" doc="stop after this much sim time; 0 runs until shutdown"/>
  <arg name="trial_log" default="" doc="JSON file for the trial's ground truth and metrics"/>
  <arg name="stop_at_goal" default="false"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="footpath_nav" type="sim_node" name="footpath_sim" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="pedestrians" value="$(arg pedestrians)"/>
    <param name="walkers" value="$(arg walkers)"/>
    <param name="width" value="$(arg width)"/>
    <param name="height" value="$(arg height)"/>
    <param name="camera_rate" value="$(arg camera_rate)"/>
    <param name="lidar_rate" value="$(arg lidar_rate)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="randomize" value="$(arg randomize)"/>
    <param name="noise" value="$(arg noise)"/>
    <param name="assist_timeout" value="$(arg assist_timeout)"/>
    <param name="max_duration" value="$(arg max_duration)"/>
    <param name="trial_log" value="$(arg trial_log)"/>
    <param name="stop_at_goal" value="$(arg stop_at_goal)"/>
  </node>
</launch>
