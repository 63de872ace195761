# move_base itself: navfn over the rolling global costmap, base_local_planner, and the default
# recoveries made explicit so they clear our `obstacles` layer.
base_global_planner: navfn/NavfnROS
base_local_planner: base_local_planner/TrajectoryPlannerROS
controller_frequency: 10.0
planner_frequency: 2.0
planner_patience: 5.0
controller_patience: 5.0
oscillation_timeout: 10.0
oscillation_distance: 0.2
shutdown_costmaps: false
recovery_behavior_enabled: true
clearing_rotation_allowed: true
recovery_behaviors:
  - {name: conservative_reset, type: clear_costmap_recovery/ClearCostmapRecovery}
  - {name: rotate_recovery, type: rotate_recovery/RotateRecovery}
  - {name: aggressive_reset, type: clear_costmap_recovery/ClearCostmapRecovery}
conservative_reset:
  reset_distance: 3.0
  layer_names: [obstacles]
aggressive_reset:
  reset_distance: 0.0
  layer_names: [obstacles]
NavfnROS:
  allow_unknown: true              # no map: unseen cells are crossable
  default_tolerance: 0.2
