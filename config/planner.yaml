# footpath_nav/Planner: move_base's names (move_base, global_planner, base_local_planner).
global_frame: odom
robot_base_frame: base_link
controller_frequency: 10.0
planner_frequency: 2.0
costmap_timeout: 1.0          # s: an older costmap stops the robot (safety)
planner_patience: 5.0
controller_patience: 5.0
oscillation_timeout: 10.0
oscillation_distance: 0.2
recovery_behavior_enabled: true

GlobalPlanner:
  allow_unknown: true         # there is no map: unseen cells are not walls
  neutral_cost: 50
  cost_factor: 3.0
  min_exit_distance: 0.5      # m: a goal beyond the window is planned past an exit this near the robot

TrajectoryPlannerROS:         # Jackal limits; rotation capped so the camera's view keeps up
  max_vel_x: 0.5
  min_vel_x: 0.0
  max_vel_theta: 1.0
  min_in_place_vel_theta: 0.314
  acc_lim_x: 10.0
  acc_lim_theta: 20.0
  sim_time: 1.5
  vx_samples: 8
  vtheta_samples: 20
  path_distance_bias: 32.0
  goal_distance_bias: 24.0
  occdist_scale: 0.02
  xy_goal_tolerance: 0.1      # Jackal 0.25; goals are relative to the start in odom, which drifts
                              # (turns in place): 0.25 m in odom ended 0.51 m from the true goal
  yaw_goal_tolerance: 3.14159265358979  # any yaw: the paper's goals are positions
  # Extension: samples held this long against the costmap's moving obstacles (walkers); one
  # passing nearer than walker_clearance is dropped, standing still (yielding) is a candidate, and
  # when even standing still would be walked into, the sample keeping most clearance is driven.
  dynamic_sim_time: 3.0
  # A walker's disc is its body: the tracker infers the far side the LiDAR does not see. Both
  # are measured from the padded footprint (footprint_padding 0.1): change them with it, keeping
  # the same gap to the body (0.55 / 1.05 m); with a wider padding and these unchanged the robot
  # stands or wedges among indoor_corners' chairs.
  walker_clearance: 0.45      # m, from the padded footprint (0.55 from the body's sides)
  walker_comfort: 0.95        # m, likewise
  # For walker_comfort, each walker's disc widened by this many standard deviations of its
  # predicted place (the tracker's fit; growing with the horizon); the veto (walker_clearance)
  # keeps the disc alone. 0: the disc alone.
  walker_uncertainty: 1.0
  walker_lane_bias: 48.0      # following a walker: out of its lane (it may turn back unforeseen)
  walker_lane_range: 5.0
  # A walker walking away across the robot's way, no turn known ahead, may turn back now: samples
  # are held this long against that too, so the robot waits clear of its wake until it could not
  # be back that soon (the whole dynamic_sim_time waited out a far-pacing walker for 30 s).
  walker_turn_back_time: 1.5  # s; 0: off
  pacer_sim_time: 6.0         # s: samples held against pacers, stopping at their end or driving through
  forward_point_distance: 0.325  # m: turns in place beside a walker face the path (dwa_local_planner's)
  # Backing away from a walker while standing would be walked into: reversing samples at this
  # speed, only over cells the sensors have seen and not lethal (the LiDAR sees all round, the
  # camera only ahead). 0: never reverse.
  escape_vel: -0.1            # m/s (base_local_planner's)
