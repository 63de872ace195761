# Installs src/footpath_nav (the simulator and the tools) through catkin_python_setup(); not for pip.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=["footpath_nav", "footpath_nav.sim", "footpath_nav.segmentation_tools", "footpath_nav.navigation_tools"],
    package_dir={"": "src"},
))
