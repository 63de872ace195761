# The real move_base (ROS Noetic, costmap_2d) with footpath_nav's camera scan: the layers and
# sources both costmaps share. Loaded into local_costmap/ and global_costmap/ by move_base.launch.
# Jackal: 0.508 x 0.430 m, as config/footprint.yaml.
footprint: [[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]
footprint_padding: 0.1
# There is no map: unseen is not free. costmap_2d reads this key at the costmap's level, where it
# makes the master grid start unknown; the obstacle layer inherits it.
track_unknown_space: true

# Named `obstacles`: move_base's default clear_costmap_recovery clears the layer of that name.
obstacles:
  observation_sources: velodyne footpath_scan
  track_unknown_space: true        # as the costmap's (costmap_2d's default for the layer)
  combination_method: 1            # maximum
  velodyne:                        # HDL-32E (Jackal: mid/points)
    topic: /velodyne_points
    data_type: PointCloud2
    sensor_frame: velodyne
    marking: true
    clearing: true
    obstacle_range: 5.0
    raytrace_range: 6.0
    min_obstacle_height: 0.1       # ground returns (lawn too) are not obstacles to a LiDAR
    max_obstacle_height: 1.0
    expected_update_rate: 0.5      # s between readings at most (costmap_2d counts in seconds)
    observation_persistence: 0.0
  footpath_scan:                   # footpath_nav/CloudToScan: the footpath's edges seen by the camera
    topic: /footpath/scan
    data_type: LaserScan
    marking: true
    clearing: true
    # CloudToScan publishes use_inf: true (config/cloud_to_scan.yaml): a beam with no background
    # along it is +inf; inf_is_valid makes such beams clear out to raytrace_range, so a wrongly
    # marked shadow is cleared once the camera sees footpath there.
    inf_is_valid: true
    obstacle_range: 5.0
    raytrace_range: 6.0
    min_obstacle_height: -0.5      # the scan lies in base_link's z = 0 plane
    max_obstacle_height: 1.0
    expected_update_rate: 0.5
    observation_persistence: 0.0

inflation:
  inflation_radius: 0.5
  cost_scaling_factor: 5.0
  inflate_unknown: true            # with no map most cells are unknown: keep the gradient there
