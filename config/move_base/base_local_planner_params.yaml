# base_local_planner (TrajectoryPlannerROS) with Jackal's limits (jackal_navigation), rotation
# capped at 1 rad/s so the camera's segmentation keeps up with turns (as the paper found).
TrajectoryPlannerROS:
  max_vel_x: 0.5
  min_vel_x: 0.1
  max_vel_theta: 1.0
  min_in_place_vel_theta: 0.314
  escape_vel: -0.1
  acc_lim_x: 10.0
  acc_lim_y: 0.0
  acc_lim_theta: 20.0
  holonomic_robot: false
  sim_time: 1.5
  vx_samples: 8
  vtheta_samples: 20
  meter_scoring: true
  path_distance_bias: 32.0
  goal_distance_bias: 24.0
  occdist_scale: 0.02
  dwa: true
  xy_goal_tolerance: 0.25
  yaw_goal_tolerance: 3.14         # the paper's goals are positions
  latch_xy_goal_tolerance: true
