"""The goal of a trial as the robot is given it: relative to its start pose."""
import math


def relative_goal(truth):
    """The world goal expressed in the start pose's frame (= odom at the start)."""
    dx, dy = truth["goal"][0] - truth["x"], truth["goal"][1] - truth["y"]
    c, s = math.cos(truth["yaw"]), math.sin(truth["yaw"])
    return c * dx + s * dy, -s * dx + c * dy
