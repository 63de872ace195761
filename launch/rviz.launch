<!-- rviz with footpath_nav's displays: footprint, costmap, footpath scan, Velodyne and obstacle
     clouds, the segmentation overlay, global and local plans, the goal, TF (fixed frame odom).
     Starts rviz only; run perception.launch / navigation.launch (or the robot) beside it. -->
<launch>
  <arg name="config" default="$(find footpath_nav)/config/rviz/footpath_nav.rviz"
       doc="rviz config file (.rviz)"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)" required="true"/>
</launch>
