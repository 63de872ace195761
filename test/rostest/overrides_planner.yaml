# launch_overrides.test: a shipped key (config/planner.yaml) and one set by navigation.launch's mode.
TrajectoryPlannerROS:
  walker_uncertainty: 0.5
GlobalPlanner:
  unknown_cost: 77
