cmake_minimum_required(VERSION 3.10)
project(footpath_nav)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib sensor_msgs std_msgs geometry_msgs message_filters image_transport cv_bridge
  tf2 tf2_ros tf2_eigen tf2_sensor_msgs tf2_geometry_msgs nav_msgs std_srvs diagnostic_msgs actionlib move_base_msgs visualization_msgs
  dynamic_reconfigure message_generation)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn imgcodecs)
find_package(Eigen3 REQUIRED)

# The Python package src/footpath_nav (simulator and tools), before the generated cfg modules join it.
catkin_python_setup()

# Run-time parameters (rqt_reconfigure): the generated footpath_nav/*Config.h.
generate_dynamic_reconfigure_options(cfg/CloudToScan.cfg cfg/Planner.cfg cfg/CostmapInflation.cfg)

# Costmap -> Planner: the exact costs and the tracked walkers.
add_message_files(FILES Walker.msg WalkerArray.msg CostGrid.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES footpath_nav_memory footpath_nav_perception footpath_nav_costmap footpath_nav_planning footpath_nav_nodelets
  CATKIN_DEPENDS roscpp nodelet sensor_msgs message_filters image_transport cv_bridge tf2_ros visualization_msgs
                 dynamic_reconfigure message_runtime std_msgs geometry_msgs nav_msgs
  DEPENDS OpenCV)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# ROS-free cores: plain C++17 with OpenCV and Eigen.
add_library(footpath_nav_perception
  src/perception/segmentation_io.cpp
  src/perception/segmenter.cpp src/perception/onnx_input_shape.cpp
  src/perception/ground_ray_fill.cpp src/perception/ground_seam_bridge.cpp
  src/perception/mask_cloud_splitter.cpp
  src/perception/scan_flattener.cpp)
target_link_libraries(footpath_nav_perception ${OpenCV_LIBS})

# Process-wide memory housekeeping (glibc), for the nodelet manager.
add_library(footpath_nav_memory src/memory/heap_trim.cpp)

# The local costmap (costmap_2d's layers, ROS-free) and the planners on it.
add_library(footpath_nav_costmap
  src/costmap/costmap_grid.cpp
  src/costmap/footprint.cpp
  src/costmap/obstacle_layer.cpp src/costmap/layered_costmap.cpp
  src/costmap/inflation_layer.cpp src/costmap/footpath_prior.cpp
  src/costmap/moving_obstacle_tracker.cpp src/costmap/predicted_motion_layer.cpp src/costmap/walker_motion.cpp)
target_link_libraries(footpath_nav_costmap ${OpenCV_LIBS})

add_library(footpath_nav_planning
  src/planning/global_planner.cpp
  src/planning/trajectory_rollout.cpp src/planning/trajectory_critics.cpp src/planning/walker_policy.cpp
  src/planning/navigation_supervisor.cpp)
target_link_libraries(footpath_nav_planning footpath_nav_costmap)

# Thin nodelet wrappers: params, topics, tf, logging.
add_library(footpath_nav_nodelets
  src/nodelets/point_cloud2_view.cpp
  src/nodelets/config_error_reminder.cpp
  src/nodelets/tf_listener.cpp
  src/nodelets/segmentation_nodelet.cpp
  src/nodelets/mask_to_cloud_nodelet.cpp
  src/nodelets/cloud_to_scan_nodelet.cpp
  src/nodelets/observations.cpp
  src/nodelets/footprint_param.cpp
  src/nodelets/walker_markers.cpp
  src/nodelets/walker_array.cpp
  src/nodelets/cost_grid.cpp
  src/nodelets/costmap_nodelet.cpp
  src/nodelets/planner_nodelet.cpp
  src/nodelets/heap_trim_nodelet.cpp)
target_link_libraries(footpath_nav_nodelets footpath_nav_memory footpath_nav_perception footpath_nav_costmap footpath_nav_planning
                      ${catkin_LIBRARIES})
add_dependencies(footpath_nav_nodelets ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg
                 ${PROJECT_NAME}_generate_messages_cpp)

# Each nodelet also as a standalone node.
foreach(node segmentation:Segmentation mask_to_cloud:MaskToCloud cloud_to_scan:CloudToScan)
  string(REPLACE ":" ";" parts ${node})
  list(GET parts 0 name)
  list(GET parts 1 type)
  add_executable(${name}_node src/nodes/nodelet_node.cpp)
  target_compile_definitions(${name}_node PRIVATE NODE_NAME="${name}" NODELET_TYPE="footpath_nav/${type}")
  target_link_libraries(${name}_node ${catkin_LIBRARIES})
  install(TARGETS ${name}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS footpath_nav_memory footpath_nav_perception footpath_nav_costmap footpath_nav_planning footpath_nav_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config models worlds DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
  REGEX "/models/test($|/)" EXCLUDE)

# The simulator and the tools (rosrun footpath_nav NAME); MuJoCo and the training libraries come
# from the venv of scripts/setup_python.sh (src/footpath_nav/venv.py finds it).
catkin_install_python(PROGRAMS scripts/sim_node scripts/make_dataset scripts/trial_runner scripts/replay_monitor
  scripts/run_trial scripts/evaluate_navigation scripts/make_sim_bags
  scripts/train_segmentation scripts/export_onnx scripts/evaluate_segmentation
  scripts/extract_frames scripts/import_labels scripts/prelabel_frames scripts/make_photo_textures
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Benchmarks (`make bench`): our cores against a straightforward PCL path in the same run. Not
# installed: they read the source tree's models.
find_package(PCL QUIET COMPONENTS common)
find_package(pcl_conversions QUIET)
if(PCL_FOUND AND pcl_conversions_FOUND)
  add_executable(perception_bench bench/perception_bench.cpp)
  target_include_directories(perception_bench PRIVATE ${PCL_INCLUDE_DIRS} ${pcl_conversions_INCLUDE_DIRS})
  target_link_libraries(perception_bench footpath_nav_nodelets footpath_nav_perception ${PCL_LIBRARIES}
                        ${catkin_LIBRARIES})
  target_compile_definitions(perception_bench PRIVATE
    FOOTPATH_NAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/costmap_bench.cpp)
  add_executable(costmap_bench bench/costmap_bench.cpp)
  target_link_libraries(costmap_bench footpath_nav_costmap)
endif()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  # A nodelet manager with the zero-copy probe built in (perception_chain.test); not installed.
  add_executable(zero_copy_probe_manager test/nodelets/zero_copy_probe_manager.cpp)
  target_link_libraries(zero_copy_probe_manager ${catkin_LIBRARIES})
  set(TEST_DATA_DEFS FOOTPATH_NAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  catkin_add_gtest(test_segmentation_io test/unit/test_segmentation_io.cpp)
  target_link_libraries(test_segmentation_io gtest_main footpath_nav_perception)

  catkin_add_gtest(test_segmenter test/unit/test_segmenter.cpp)
  target_link_libraries(test_segmenter gtest_main footpath_nav_perception)
  target_compile_definitions(test_segmenter PRIVATE ${TEST_DATA_DEFS})

  catkin_add_gtest(test_mask_cloud_splitter test/unit/test_mask_cloud_splitter.cpp)
  target_link_libraries(test_mask_cloud_splitter gtest_main footpath_nav_perception)
  catkin_add_gtest(test_ground_ray_fill test/unit/test_ground_ray_fill.cpp test/unit/test_ground_seam_bridge.cpp)
  target_link_libraries(test_ground_ray_fill gtest_main footpath_nav_perception)

  catkin_add_gtest(test_stamp_pairer test/unit/test_stamp_pairer.cpp)
  target_link_libraries(test_stamp_pairer gtest_main ${catkin_LIBRARIES})
  catkin_add_gtest(test_time_jump_detector test/unit/test_time_jump_detector.cpp)
  target_link_libraries(test_time_jump_detector gtest_main)

  catkin_add_gtest(test_heap_trim test/unit/test_heap_trim.cpp)
  target_link_libraries(test_heap_trim gtest_main footpath_nav_memory)

  catkin_add_gtest(test_scan_flattener test/unit/test_scan_flattener.cpp)
  target_link_libraries(test_scan_flattener gtest_main footpath_nav_perception)

  catkin_add_gtest(test_costmap test/unit/test_costmap_grid.cpp test/unit/test_footprint.cpp
    test/unit/test_obstacle_layer.cpp test/unit/test_inflation_layer.cpp test/unit/test_footpath_prior.cpp
    test/unit/test_moving_obstacles.cpp test/unit/test_layered_costmap.cpp)
  target_link_libraries(test_costmap gtest_main footpath_nav_costmap)

  catkin_add_gtest(test_planning test/unit/test_global_planner.cpp test/unit/test_trajectory_rollout.cpp
    test/unit/test_navigation_supervisor.cpp test/unit/test_navigation_loop.cpp test/unit/test_trajectory_critics.cpp)
  target_link_libraries(test_planning gtest_main footpath_nav_planning)
  target_compile_definitions(test_planning PRIVATE ${TEST_DATA_DEFS})  # the shipped config/*.yaml

  catkin_add_gtest(test_ros_adapters test/unit/test_point_cloud2_view.cpp test/unit/test_observations.cpp
    test/unit/test_walker_markers.cpp test/unit/test_walker_array.cpp test/unit/test_cost_grid.cpp)
  target_link_libraries(test_ros_adapters gtest_main footpath_nav_nodelets)

  # The test nodes (test/rostest/*.py) are found in the package's source folder: nothing is installed.
  add_rostest(test/rostest/perception_chain.test)
  add_rostest(test/rostest/perception_nodes.test)
  add_rostest(test/rostest/lazy_subscription.test)
  add_rostest(test/rostest/bad_input.test)
  add_rostest(test/rostest/costmap_fused.test)
  add_rostest(test/rostest/costmap_lidar_only.test)
  add_rostest(test/rostest/planner.test)
  add_rostest(test/rostest/unload.test)
  add_rostest(test/rostest/footpath_nav_launch.test)
  add_rostest(test/rostest/move_base_config.test)
  add_rostest(test/rostest/nav_bad_config.test)
  add_rostest(test/rostest/launch_overrides.test)
  add_rostest(test/rostest/sim.test)
  add_rostest(test/rostest/time_jump.test)
  add_rostest(test/rostest/param_defaults.test)
  add_rostest(test/rostest/cloud_to_scan_reconfigure.test)
  add_rostest(test/rostest/cloud_to_scan_reconfigure.test ARGS standalone:=true)
  add_rostest(test/rostest/replay.test)
  # At 4x on 2 cores the fused costmap cannot keep up with 20 Velodyne raytracing updates a second
  # (1.6-2.4 costmaps a second instead of 8): the camera chain alone is checked at that rate.
  add_rostest(test/rostest/replay.test ARGS rate:=4 group_seconds:=5 loops:=3 mode:=ss_only)
  add_rostest(test/rostest/replay.test ARGS tf_static:=false)
  add_rostest(test/rostest/costmap_velodyne_scan.test)
  add_rostest(test/rostest/sim_bag_costmap.test)
  add_rostest(test/rostest/shipped_models.test)
  add_rostest(test/rostest/shipped_models.test ARGS bag:=indoor_glass environment:=indoor)
  add_rostest(test/rostest/glass_door.test)
  add_rostest(test/rostest/glass_door.test ARGS mode:=lidar_only)
  add_rostest(test/rostest/seam_bridge.test)
  add_rostest(test/rostest/closed_loop.test)
  add_rostest(test/rostest/closed_loop_lidar_only.test)
endif()
