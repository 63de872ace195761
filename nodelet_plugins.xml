<library path="lib/libfootpath_nav_nodelets">
  <class name="footpath_nav/Segmentation" type="footpath_nav::SegmentationNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Camera image -> footpath mask (mono8, 255 = footpath) with an ONNX U-Net run by OpenCV DNN; tinted overlay for rviz while subscribed.</description>
  </class>
  <class name="footpath_nav/MaskToCloud" type="footpath_nav::MaskToCloudNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Footpath mask + pixel-registered organized cloud -> obstacle_points (background pixels) and footpath_points (footpath pixels).</description>
  </class>
  <class name="footpath_nav/CloudToScan" type="footpath_nav::CloudToScanNodelet"
         base_class_type="nodelet::Nodelet">
    <description>PointCloud2 -> LaserScan with pointcloud_to_laserscan's parameters, transforming points on the fly.</description>
  </class>
  <class name="footpath_nav/Costmap" type="footpath_nav::CostmapNodelet" base_class_type="nodelet::Nodelet">
    <description>Rolling-window local costmap (costmap_2d's obstacle and inflation layers and parameters) from LaserScan and PointCloud2 sources; ~costmap, ~footprint, ~status, ~clear.</description>
  </class>
  <class name="footpath_nav/Planner" type="footpath_nav::PlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>move_base's interfaces (action, move_base_simple/goal, cmd_vel, ~plan, ~local_plan) over the rolling costmap: A*, trajectory rollout, recoveries, zero velocity on stale data.</description>
  </class>
  <class name="footpath_nav/HeapTrim" type="footpath_nav::HeapTrimNodelet" base_class_type="nodelet::Nodelet">
    <description>Gives the manager's freed heap pages back to the kernel every ~period s (glibc malloc_trim), so that its resident set follows what the nodelets hold.</description>
  </class>
</library>
