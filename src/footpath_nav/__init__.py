"""footpath_nav's Python side: the simulator and the tools around the nodelets.

Subpackages:
  sim                 the MuJoCo simulator of the Jackal, its RealSense and Velodyne (docs/simulator.md)
  segmentation_tools  dataset, training, export and evaluation of the footpath models (docs/training.md)
  navigation_tools    closed-loop trials, their tables and plots (docs/results.md)
  venv                finding the Python environment that has MuJoCo and the training libraries

Installed with catkin_python_setup() (setup.py); in the source tree the .venv made by
scripts/setup_python.sh has src/ on its path.
"""
