# launch_overrides.test: a shipped key (config/costmap.yaml) and one set by navigation.launch's mode.
resolution: 0.1
unseen_footpath_cost: 40
