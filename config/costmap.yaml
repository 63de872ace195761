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
    expected_update_rate: 0.5  # s between readings at most, as costmap_2d; the Velodyne runs at 10 Hz
    track_motion: true         # extension: pedestrians tracked in its points (moving_obstacles)
  footpath_scan:          # the camera's footpath edges (footpath_nav/CloudToScan)
    topic: footpath/scan
    data_type: LaserScan
    marking: true
    clearing: true
    inf_is_valid: true         # a beam with no background along it clears
    obstacle_range: 5.0
    raytrace_range: 6.0
    # The camera (0.4 m up at x = 0.2 m, pitched 15 degrees down, 42 degrees of vertical view) sees
    # no floor within 0.75-0.84 m of base_link, and a beam's clearing erases an edge the robot
    # faces close up. 0.85 kept those edges but left the robot facing them with no room to turn
    # (docs/design.md): 0 (costmap_2d's rule) until the planner has a way out of that.
    raytrace_min_range: 0.0
    min_obstacle_height: -0.5  # the scan lies in base_link's z = 0 plane
    max_obstacle_height: 1.0
    expected_update_rate: 0.5  # s
    decay_time: 0.0
    # Only the camera may clear the camera's edges: the Velodyne cannot tell lawn from footpath,
    # and its rays to a tree across the lawn would erase the edge they pass over.
    cleared_by: footpath_scan footpath_points
  footpath_obstacles:     # the obstacle cloud the footpath scan is flattened from (MaskToCloud)
    topic: footpath/obstacle_points
    data_type: PointCloud2
    # The scan keeps the nearest background point per bearing only, so lawn behind a nearer edge
    # is never marked: a bend's inner corner, seen across the first leg's edge, is unmarked when
    # the robot turns round it, too close for the camera to see. Every background point marks.
    # A source of fused mode outdoors only (navigation.launch's mark_obstacle_cloud): indoors,
    # floor seen through a glass pane is background too.
    marking: true
    clearing: false
    obstacle_range: 5.0
    min_obstacle_height: -0.2  # the scan's height band (perception.launch)
    max_obstacle_height: 1.0
    expected_update_rate: 0.5  # s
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

# Extension (no costmap_2d equivalent): moving clusters in the track_motion sources' points are
# tracked; the cells each will cross over the next prediction_time cost `cost` (not lethal: the
# planner checks walkers in space and time itself), so global plans go round their way.
moving_obstacles:
  cluster_cell: 0.1        # m: points in touching cells of this size are one object
  min_points: 4
  max_radius: 0.6          # m: larger clusters (walls, hedges, parked things) are not tracked
  max_speed: 2.5           # m/s
  min_speed: 0.35          # m/s: slower is static
  history: 1.0             # s of positions the velocity is fitted over
  min_history: 0.4         # s
  track_timeout: 0.6       # s
  turn_memory: 30.0        # s a place where a walker turned back is remembered (pacers turn there again)
  first_stand: 6.0         # s a stopped walker is expected to set off back, before it was seen to stand
  turn_window: 0.35        # s of the latest positions that show a turn back early (0: off)
  prediction_time: 3.0     # s ahead that is marked
  prediction_step: 0.1     # s
  padding: 0.2             # m around each walker's disc (the disc is its body, so this is all the margin)
  cost: 200                # of a swept cell (1..252)

inflation:
  inflation_radius: 0.5
  cost_scaling_factor: 5.0
  # With no map most of the window is unknown (a LiDAR clears only along its rays to obstacles):
  # inflate into unknown cells too, or the planner sees no cost gradient there and hugs obstacles.
  inflate_unknown: true
