<?xml version="1.0"?>
<package format="3">
  <name>footpath_nav</name>
  <version>0.1.0</version>
  <description>
    Map-less urban navigation that keeps a Jackal on the footpath: a U-Net footpath segmentation
    turns the registered RGB-D cloud into an obstacle cloud and a LaserScan of the footpath's
    edges, fused with the Velodyne in a move_base-style local costmap. All stages are nodelets
    that pass boost::shared_ptr messages in one manager.
  </description>
  <maintainer email="maintainers@footpath-nav.dev">footpath_nav maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <buildtool_depend>python3-catkin-pkg</buildtool_depend>
  <build_depend>message_generation</build_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>message_filters</depend>
  <depend>image_transport</depend>
  <depend>cv_bridge</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <!-- The simulator and tools (src/footpath_nav); MuJoCo and segmentation_models_pytorch have no
       rosdep key: requirements-sim.txt and requirements-train.txt pin them (make sim-setup). -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>clang-format</test_depend>
  <test_depend>python3-flake8</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>pcl_ros</test_depend>
  <test_depend>pcl_conversions</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
