<!-- The perception chain: camera image -> footpath mask -> obstacle cloud -> footpath scan.
     Starts its own nodelet manager, or joins the one named by manager:=/some_manager
     (e.g. the camera's, so the colour image and cloud are not copied either). -->
<launch>
  <arg name="manager" default="" doc="nodelet manager to join; empty starts /perception_manager"/>
  <arg name="environment" default="outdoor" doc="outdoor | indoor: which shipped model (models/README.md)"/>
  <arg name="model" default="$(find footpath_nav)/models/footpath_$(arg environment).onnx"
       doc="ONNX segmentation model; input_width/height must be its export size"/>
  <arg name="input_width" default="224" doc="the shipped models' export size"/>
  <arg name="input_height" default="160"/>
  <arg name="footpath_class" default="1"/>
  <arg name="threshold" default="0.5"/>
  <arg name="backend" default="default" doc="OpenCV DNN backend: default, opencv, cuda, ..."/>
  <arg name="target" default="cpu" doc="OpenCV DNN target: cpu, opencl, cuda, cuda_fp16, ..."/>
  <arg name="threads" default="2"/>
  <arg name="image" default="/camera/color/image_raw"/>
  <arg name="points" default="/camera/depth_registered/points"/>
  <arg name="camera_info" default="/camera/color/camera_info"
       doc="intrinsics of the cloud's pixels, for putting background pixels without depth (glass) on the ground"/>
  <arg name="fill_holes_on_ground" default="true"/>
  <arg name="bridge_ground_seams" default="true" doc="narrow background seams on the ground between footpath are footpath"/>
  <arg name="approximate_sync" default="false"/>
  <arg name="sync_queue_size" default="5"
       doc="clouds (and masks) MaskToCloud keeps waiting for their partner: at least the cloud rate times the segmentation's latency"/>
  <arg name="scan_frame" default="base_link"/>
  <arg name="min_height" default="-0.2" doc="height band of the scan in scan_frame, metres"/>
  <arg name="max_height" default="1.0"/>
  <arg name="range_max" default="8.0"/>
  <arg name="standalone" default="false"
       doc="run each stage as its own node (serialized between processes) instead of as nodelets"/>

  <arg name="own_manager" value="$(eval arg('manager') == '' and not arg('standalone'))"/>
  <arg name="manager_name" value="$(eval '/perception_manager' if arg('manager') == '' else arg('manager'))"/>

  <node if="$(arg own_manager)" pkg="nodelet" type="nodelet" name="perception_manager" args="manager"
        output="screen"/>

  <group ns="footpath">
    <node pkg="$(eval 'footpath_nav' if arg('standalone') else 'nodelet')" name="segmentation"
          type="$(eval 'segmentation_node' if arg('standalone') else 'nodelet')"
          args="$(eval '' if arg('standalone') else 'load footpath_nav/Segmentation ' + arg('manager_name') + ' --no-bond')" output="screen">
      <remap from="image" to="$(arg image)"/>
      <rosparam command="load" file="$(find footpath_nav)/config/segmentation.yaml"/>
      <param name="model" value="$(arg model)"/>
      <param name="input_width" value="$(arg input_width)"/>
      <param name="input_height" value="$(arg input_height)"/>
      <param name="footpath_class" value="$(arg footpath_class)"/>
      <param name="threshold" value="$(arg threshold)"/>
      <param name="backend" value="$(arg backend)"/>
      <param name="target" value="$(arg target)"/>
      <param name="threads" value="$(arg threads)"/>
    </node>

    <node pkg="$(eval 'footpath_nav' if arg('standalone') else 'nodelet')" name="mask_to_cloud"
          type="$(eval 'mask_to_cloud_node' if arg('standalone') else 'nodelet')"
          args="$(eval '' if arg('standalone') else 'load footpath_nav/MaskToCloud ' + arg('manager_name') + ' --no-bond')" output="screen">
      <remap from="points" to="$(arg points)"/>
      <remap from="camera_info" to="$(arg camera_info)"/>
      <param name="approximate_sync" value="$(arg approximate_sync)"/>
      <param name="fill_holes_on_ground" value="$(arg fill_holes_on_ground)"/>
      <param name="bridge_ground_seams" value="$(arg bridge_ground_seams)"/>
      <param name="ground_frame" value="$(arg scan_frame)"/>
      <param name="queue_size" value="$(arg sync_queue_size)"/>
    </node>

    <node pkg="$(eval 'footpath_nav' if arg('standalone') else 'nodelet')" name="cloud_to_scan"
          type="$(eval 'cloud_to_scan_node' if arg('standalone') else 'nodelet')"
          args="$(eval '' if arg('standalone') else 'load footpath_nav/CloudToScan ' + arg('manager_name') + ' --no-bond')" output="screen">
      <remap from="cloud_in" to="obstacle_points"/>
      <rosparam command="load" file="$(find footpath_nav)/config/cloud_to_scan.yaml"/>
      <param name="target_frame" value="$(arg scan_frame)"/>
      <param name="min_height" value="$(arg min_height)"/>
      <param name="max_height" value="$(arg max_height)"/>
      <param name="range_max" value="$(arg range_max)"/>
    </node>
  </group>
</launch>
