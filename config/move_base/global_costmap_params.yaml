# move_base's global costmap: no map exists, so it is a larger rolling window in odom too; goals
# beyond it are planned towards as the window moves (navfn allow_unknown).
global_costmap:
  global_frame: odom
  robot_base_frame: base_link
  rolling_window: true
  width: 30.0
  height: 30.0
  resolution: 0.1
  update_frequency: 2.0
  publish_frequency: 1.0
  transform_tolerance: 0.5
  plugins:
    - {name: obstacles, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation, type: "costmap_2d::InflationLayer"}
