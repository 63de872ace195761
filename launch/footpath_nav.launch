<!-- The robot's entry point: perception and navigation in ONE nodelet manager, so that
     camera -> cloud -> mask -> obstacle cloud -> scan -> costmap -> planner passes shared
     pointers only. With realsense:=true the RealSense driver and its registration nodelets
     (realsense2_camera's rs_rgbd.launch) are loaded into the same manager too.

       roslaunch footpath_nav footpath_nav.launch                      # camera already running
       roslaunch footpath_nav footpath_nav.launch realsense:=true      # camera in the manager
       roslaunch footpath_nav footpath_nav.launch mode:=lidar_only     # the paper's baseline

     Jackal topics: the Velodyne is mid/points, odometry /jackal_velocity_controller/odom (the
     paper used wheel encoders only) or /odometry/filtered, velocities /cmd_vel (twist_mux). -->
<launch>
  <arg name="manager" default="footpath_nav_manager" doc="the one nodelet manager (started here)"/>
  <arg name="num_worker_threads" default="4"
       doc="the manager's callback threads; nodelet's default is one per core, and on 2 cores the segmentation and the costmap then hold both while the short callbacks' one-deep queues overflow"/>
  <arg name="heap_trim_period" default="5.0" doc="wall s between giving the manager's free heap pages back (0: never)"/>
  <arg name="heap_mmap_threshold" default="1048576" doc="bytes from which a block gets pages of its own, back at free() (0: glibc's own)"/>
  <arg name="mode" default="fused" doc="fused | lidar_only | ss_only (see navigation.launch)"/>

  <!-- camera -->
  <arg name="realsense" default="false" doc="load realsense2_camera's rs_rgbd.launch into the manager"/>
  <arg name="camera" default="camera" doc="the RealSense's namespace"/>
  <arg name="image" default="/$(arg camera)/color/image_raw"/>
  <arg name="points" default="/$(arg camera)/depth_registered/points"/>
  <arg name="camera_info" default="/$(arg camera)/color/camera_info" doc="the colour camera's intrinsics"/>
  <arg name="color_width" default="640"/>
  <arg name="color_height" default="480"/>
  <arg name="fps" default="15"/>

  <!-- segmentation -->
  <arg name="environment" default="outdoor" doc="outdoor | indoor: which shipped model (models/README.md), and mark_obstacle_cloud's default"/>
  <arg name="mark_obstacle_cloud" default="$(eval arg('environment') == 'outdoor')"
       doc="fused: every obstacle-cloud point marks (navigation.launch); default: outdoors only"/>
  <arg name="model" default="$(find footpath_nav)/models/footpath_$(arg environment).onnx"
       doc="ONNX segmentation model; input_width/height must be its export size"/>
  <arg name="input_width" default="224" doc="the shipped models' export size"/>
  <arg name="input_height" default="160"/>
  <arg name="footpath_class" default="1"/>
  <arg name="backend" default="default" doc="OpenCV DNN backend: default, opencv, cuda"/>
  <arg name="target" default="cpu" doc="OpenCV DNN target: cpu, opencl, cuda, cuda_fp16"/>
  <arg name="threads" default="2"/>
  <arg name="sync_queue_size" default="5" doc="clouds waiting for their mask (perception.launch)"/>

  <!-- navigation -->
  <arg name="velodyne_points" default="/velodyne_points" doc="Jackal: /mid/points"/>
  <arg name="velodyne_as_scan" default="false"/>
  <arg name="bridge_ground_seams" default="true" doc="narrow background seams on the ground between footpath are footpath"/>
  <arg name="odom" default="/odom" doc="Jackal: /jackal_velocity_controller/odom or /odometry/filtered"/>
  <arg name="cmd_vel" default="/cmd_vel"/>
  <arg name="costmap_params" default="" doc="a YAML file loaded into the costmap last (navigation.launch)"/>
  <arg name="planner_params" default="" doc="a YAML file loaded into the planner last (navigation.launch)"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
  <!-- The manager's freed heap pages back to the kernel now and then, and clouds mapped on their
       own: without it glibc keeps tens of MB of freed cloud buffers mapped, rising and falling
       with fragmentation. -->
  <node if="$(eval arg('heap_trim_period') > 0)" pkg="nodelet" type="nodelet" name="heap_trim"
        args="load footpath_nav/HeapTrim $(arg manager) --no-bond">
    <param name="period" value="$(arg heap_trim_period)"/>
    <param name="mmap_threshold" value="$(arg heap_mmap_threshold)"/>
  </node>

  <include if="$(arg realsense)" file="$(find realsense2_camera)/launch/rs_rgbd.launch">
    <arg name="external_manager" value="true"/>
    <arg name="manager" value="/$(arg manager)"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="color_width" value="$(arg color_width)"/>
    <arg name="color_height" value="$(arg color_height)"/>
    <arg name="color_fps" value="$(arg fps)"/>
    <arg name="depth_fps" value="$(arg fps)"/>
  </include>

  <include file="$(find footpath_nav)/launch/perception.launch">
    <arg name="manager" value="/$(arg manager)"/>
    <arg name="environment" value="$(arg environment)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="input_width" value="$(arg input_width)"/>
    <arg name="input_height" value="$(arg input_height)"/>
    <arg name="footpath_class" value="$(arg footpath_class)"/>
    <arg name="backend" value="$(arg backend)"/>
    <arg name="target" value="$(arg target)"/>
    <arg name="threads" value="$(arg threads)"/>
    <arg name="image" value="$(arg image)"/>
    <arg name="points" value="$(arg points)"/>
    <arg name="camera_info" value="$(arg camera_info)"/>
    <arg name="bridge_ground_seams" value="$(arg bridge_ground_seams)"/>
    <arg name="sync_queue_size" value="$(arg sync_queue_size)"/>
  </include>

  <include file="$(find footpath_nav)/launch/navigation.launch">
    <arg name="manager" value="/$(arg manager)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="environment" value="$(arg environment)"/>
    <arg name="mark_obstacle_cloud" value="$(arg mark_obstacle_cloud)"/>
    <arg name="velodyne_points" value="$(arg velodyne_points)"/>
    <arg name="velodyne_as_scan" value="$(arg velodyne_as_scan)"/>
    <arg name="odom" value="$(arg odom)"/>
    <arg name="cmd_vel" value="$(arg cmd_vel)"/>
    <arg name="costmap_params" value="$(arg costmap_params)"/>
    <arg name="planner_params" value="$(arg planner_params)"/>
  </include>
</launch>
