# move_base's local costmap: a rolling window in odom around base_link (no map).
local_costmap:
  global_frame: odom
  robot_base_frame: base_link
  rolling_window: true
  width: 10.0
  height: 10.0
  resolution: 0.05
  update_frequency: 5.0
  publish_frequency: 2.0
  transform_tolerance: 0.3
  plugins:
    - {name: obstacles, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation, type: "costmap_2d::InflationLayer"}
