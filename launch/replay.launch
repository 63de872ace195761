<!-- A recorded bag with the robot's topics replayed through footpath_nav.launch on its own clock,
     with scripts/replay_monitor printing rates and latencies once a second and a summary at the
     end (`make replay BAG=... RATE=... LOOP=1 RVIZ=1`).

       roslaunch footpath_nav replay.launch bag:=$PWD/rosbags/sim_outdoor_grass.bag loop:=true rate:=4

     Only the robot's sensor topics are played (not the bag's /cmd_vel or ground truth). A bag
     without /tf_static needs the mounts from elsewhere (robot_state_publisher, or
     tf2_ros static_transform_publisher as test/rostest/replay.test tf_static:=false does). -->
<launch>
  <arg name="bag" doc="absolute path of the bag"/>
  <arg name="rate" default="1.0" doc="rosbag play's rate (0.1-5 tested)"/>
  <arg name="loop" default="false" doc="play the bag over and over (time jumps back at each loop)"/>
  <arg name="start_delay" default="4.0" doc="s after advertising before playing, so the nodelets are subscribed"/>
  <arg name="mode" default="fused" doc="fused | lidar_only | ss_only"/>
  <arg name="environment" default="outdoor" doc="outdoor | indoor: which shipped model"/>
  <arg name="model" default="$(find footpath_nav)/models/footpath_$(arg environment).onnx"/>
  <arg name="rviz" default="false" doc="start rviz with footpath_nav's displays"/>
  <arg name="duration" default="0" doc="wall s after which everything stops (0 = at the bag's end, or Ctrl-C)"/>
  <arg name="summary_file" default="" doc="where the monitor writes its summary as JSON (empty: none)"/>
  <arg name="topics" default="/clock /tf /tf_static /odom /camera/color/image_raw /camera/color/camera_info /camera/depth_registered/points /velodyne_points"
       doc="the bag's topics that are played"/>
  <arg name="manager" default="footpath_nav_manager"/>
  <arg name="heap_trim_period" default="5.0" doc="footpath_nav.launch's (0: the heap is not trimmed)"/>
  <arg name="heap_mmap_threshold" default="1048576" doc="footpath_nav.launch's (0: glibc's own)"/>
  <!-- The robot's topics in the bag (footpath_nav.launch's args; the Jackal's Velodyne is /mid/points). -->
  <arg name="image" default="/camera/color/image_raw"/>
  <arg name="points" default="/camera/depth_registered/points"/>
  <arg name="camera_info" default="/camera/color/camera_info"/>
  <arg name="velodyne_points" default="/velodyne_points"/>
  <arg name="odom" default="/odom"/>
  <!-- Played at R times its speed, a camera sends R times as many clouds a second, and each waits
       for its mask through the segmentation's latency (0.2-0.4 s of wall time seen at 4x on 2
       cores). MaskToCloud keeps only the clouds newer than the newest mask, so this is a bound:
       1 s of a 10 Hz camera's clouds at that rate, 40 at 4x. -->
  <arg name="sync_queue_size" default="$(eval max(5, int(round(10 * float(arg('rate'))))))"
       doc="clouds MaskToCloud keeps waiting for their mask"/>

  <arg name="loop_flag" value="$(eval '--loop' if arg('loop') else '')"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find footpath_nav)/launch/footpath_nav.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="heap_trim_period" value="$(arg heap_trim_period)"/>
    <arg name="heap_mmap_threshold" value="$(arg heap_mmap_threshold)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="environment" value="$(arg environment)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="sync_queue_size" value="$(arg sync_queue_size)"/>
    <arg name="image" value="$(arg image)"/>
    <arg name="points" value="$(arg points)"/>
    <arg name="camera_info" value="$(arg camera_info)"/>
    <arg name="velodyne_points" value="$(arg velodyne_points)"/>
    <arg name="odom" value="$(arg odom)"/>
  </include>

  <node pkg="rosbag" type="play" name="replay" required="$(eval not arg('loop') and arg('duration') == 0)"
        args="--clock --delay $(arg start_delay) --rate $(arg rate) $(arg loop_flag) --topics $(arg topics) --bags $(arg bag)"/>

  <node pkg="footpath_nav" type="replay_monitor" name="replay_monitor" output="screen"
        required="$(eval arg('duration') != 0)">
    <param name="manager" value="/$(arg manager)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="summary_file" value="$(arg summary_file)"/>
    <param name="topics/image" value="$(arg image)"/>
  </node>

  <include if="$(arg rviz)" file="$(find footpath_nav)/launch/rviz.launch"/>
</launch>
