"""footpath_nav's MuJoCo simulator of a Jackal with a RealSense and a Velodyne (see docs/simulator.md)."""
import os

os.environ.setdefault("MUJOCO_GL", "egl")  # headless; must be set before mujoco is imported

from .world import WorldError, known_scenarios, load_world, parse_world, random_world  # noqa: E402,F401
