# footpath_nav/Costmap: costmap_2d's parameter names and meaning. navigation.launch picks the
# observation_sources by mode (fused / lidar_only / ss_only).
global_frame: odom
robot_base_frame: base_link
rolling_window: true
width: 10.0               # m, a window around the robot: there is no map
height: 10.0
resolution: 0.05
update_frequency: 5.0
publish_frequency: 2.0
transform_tolerance: 0.3
# footprint / footprint_padding: config/footprint.yaml (shared with the planner)

obstacles:
  velodyne:               # HDL-32E, Jackal mid/points
    topic: /velodyne_points
    data_type: PointCloud2
    marking: true
    clearing: true
    obstacle_range: 5.0
    raytrace_range: 6.0
    min_obstacle_height: 0.1   # ground returns (lawn included) are not obstacles to a LiDAR
    max_obstacle_height: 1.0
    expected_update_rate: 2.0  # Hz at least; the Velodyne runs at 10
  footpath_scan:          # the camera's footpath edges (footpath_nav/CloudToScan)
    topic: footpath/scan
    data_type: LaserScan
    marking: true
    clearing: true
    inf_is_valid: true         # a beam with no background along it clears
    obstacle_range: 5.0
    raytrace_range: 6.0
    min_obstacle_height: -0.5  # the scan lies in base_link's z = 0 plane
    max_obstacle_height: 1.0
    expected_update_rate: 2.0
    decay_time: 0.0
    # Only the camera may clear the camera's edges: the Velodyne cannot tell lawn from footpath,
    # and its rays to a tree across the lawn would erase the edge they pass over.
    cleared_by: footpath_scan footpath_points
  footpath_points:        # camera rays through footpath pixels clear what they cross and hit
    topic: footpath/footpath_points
    data_type: PointCloud2
    marking: false
    clearing: true
    clear_endpoints: true
    raytrace_range: 6.0
    min_obstacle_height: -0.5
    max_obstacle_height: 0.3

inflation:
  inflation_radius: 0.5
  cost_scaling_factor: 5.0
  # With no map most of the window is unknown (a LiDAR clears only along its rays to obstacles):
  # inflate into unknown cells too, or the planner sees no cost gradient there and hugs obstacles.
  inflate_unknown: true
