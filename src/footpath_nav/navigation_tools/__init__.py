"""Shared code of the closed-loop trials (scripts/run_trial, scripts/evaluate_navigation and
make demo). Each trial is launch/trial.launch on its own ROS master and simulator.

Modules:
  trial   run one trial (roslaunch on a free port, wall-clock guard), read its result
  plot    the top-down trajectory plot of a trial                                  [mujoco]
  tables  the paper's tables (success %, duration, unsafe time, collisions, assists)
"""
