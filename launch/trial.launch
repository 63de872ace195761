<!-- One trial of the paper's experiment: the simulator, the robot's nodelets (footpath_nav.launch,
     one manager) and scripts/trial_runner, which sends the goal relative to the start, records
     the ground truth and ends the launch. scripts/run_trial starts it on its own ROS master.

       roslaunch -p 11999 footpath_nav trial.launch world:=outdoor_grass mode:=fused out:=/tmp/t -->
<launch>
  <arg name="world" default="outdoor_grass"/>
  <arg name="mode" default="fused" doc="fused | lidar_only | ss_only"/>
  <arg name="pedestrians" default="false"/>
  <arg name="walkers" default="world" doc="world | scripted | reactive (sim.launch)"/>
  <arg name="seed" default="0"/>
  <arg name="randomize" default="false" doc="random textures and lighting by seed"/>
  <arg name="environment" default="$(eval 'indoor' if arg('world').startswith(('indoor', 'random_indoor')) else 'outdoor')"
       doc="which shipped segmentation model"/>
  <arg name="model" default="$(find footpath_nav)/models/footpath_$(arg environment).onnx"/>
  <arg name="input_width" default="224"/>
  <arg name="input_height" default="160"/>
  <arg name="out" doc="folder for trial.json, camera_strip.png"/>
  <arg name="time_limit" default="150" doc="s of sim time after the goal"/>
  <arg name="record" default="false" doc="also record out/trial.bag to look into a failure"/>
  <arg name="costmap_params" default="" doc="a YAML file of costmap overrides (navigation.launch)"/>
  <arg name="planner_params" default="" doc="a YAML file of planner overrides (navigation.launch)"/>

  <include file="$(find footpath_nav)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="pedestrians" value="$(arg pedestrians)"/>
    <arg name="walkers" value="$(arg walkers)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="randomize" value="$(arg randomize)"/>
    <arg name="trial_log" value="$(arg out)/sim_log.json"/>
  </include>
  <include file="$(find footpath_nav)/launch/footpath_nav.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="environment" value="$(arg environment)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="input_width" value="$(arg input_width)"/>
    <arg name="input_height" value="$(arg input_height)"/>
    <arg name="costmap_params" value="$(arg costmap_params)"/>
    <arg name="planner_params" value="$(arg planner_params)"/>
  </include>
  <node pkg="footpath_nav" type="trial_runner" name="trial_runner" output="screen" required="true">
    <param name="out" value="$(arg out)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
  </node>
  <node if="$(arg record)" pkg="rosbag" type="record" name="trial_record"
        args="-O $(arg out)/trial.bag /cmd_vel /odom /tf /costmap/costmap /costmap/moving_obstacles
              /planner/plan /planner/local_plan /footpath/scan /costmap/status"/>
</launch>
