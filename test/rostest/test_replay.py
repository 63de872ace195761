#!/usr/bin/env python3
"""rosbags/sim_outdoor_grass.bag looped by rosbag play --clock through footpath_nav.launch: time
jumps back at each loop, and every loop (or every --group-seconds of wall time, at rates where
the segmentation drops most frames) must bring obstacle clouds, footpath scans and a costmap with
both lawn edges of the 1.6 m path lethal."""
import argparse
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs.msg import LaserScan, PointCloud2

import perception_test_tools as tools  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument('--source-dir')
ap.add_argument('--loops', type=int, default=3)
ap.add_argument('--group-seconds', type=float, default=0.0)
ARGS, _ = ap.parse_known_args(rospy.myargv()[1:])

HALF_WIDTH = 0.8  # worlds/outdoor_grass.yaml: the path is 1.6 m wide along y = 0
EDGE_XS = np.arange(4.5, 6.01, 0.25)  # ahead of the robot (x 4.0-5.25 m in odom) in every loop


class Arrivals(object):
    """Wall arrival times of a topic's messages (and the messages, if keep)."""

    def __init__(self, topic, msg_type, keep=False):
        self.arrivals, self.keep = [], keep
        self.lock = threading.Lock()
        rospy.Subscriber(topic, msg_type, self._cb, queue_size=20, buff_size=2 ** 24)

    def _cb(self, msg):
        with self.lock:
            self.arrivals.append((time.time(), msg if self.keep else None))

    def between(self, a, b):
        with self.lock:
            return [(t, m) for t, m in self.arrivals if a <= t < b]


def edges_found(grid_msg):
    grid = tools.Grid(grid_msg)
    return [float(np.mean([grid.lethal_near(x, side * HALF_WIDTH, 0.1) for x in EDGE_XS])) for side in (1, -1)]


class Replay(unittest.TestCase):
    def test_every_loop_brings_scans_and_lethal_edges(self):
        rospy.init_node('replay_test')
        starts, last = [], [None]  # wall times at which a loop began (the first clock, then each jump back)

        def clock_cb(msg):
            if last[0] is None or msg.clock < last[0]:
                starts.append(time.time())
            last[0] = msg.clock
        rospy.Subscriber('/clock', Clock, clock_cb, queue_size=200)
        rosout = tools.RosoutWatcher()
        obstacles = Arrivals('/footpath/obstacle_points', PointCloud2)
        scans = Arrivals('/footpath/scan', LaserScan)
        grids = Arrivals('/costmap/costmap', OccupancyGrid, keep=True)

        # Group loops so that each group spans group_seconds of wall time at least.
        def groups():
            out, begin = [], None
            for a, b in zip(starts, starts[1:]):
                begin = a if begin is None else begin
                if b - begin >= ARGS.group_seconds:
                    out.append((begin, b))
                    begin = None
            return out
        tools.wait_for(lambda: len(groups()) >= ARGS.loops, 200, '%d loops of the bag' % ARGS.loops)
        for k, (a, b) in enumerate(groups()[:ARGS.loops]):
            grids_in = [m for _, m in grids.between(a, b)]
            best = max((edges_found(g) for g in grids_in), key=min, default=None)
            n_obs, n_scan = len(obstacles.between(a, b)), len(scans.between(a, b))
            print('loop group %d: %.1f s wall, %d obstacle clouds, %d scans, %d costmaps, lawn edges lethal at %s '
                  'of x %.1f-%.1f m' % (k, b - a, n_obs, n_scan, len(grids_in), best, EDGE_XS[0], EDGE_XS[-1]),
                  flush=True)
            self.assertGreater(n_obs, 0, 'no obstacle cloud in loop group %d' % k)
            self.assertGreater(n_scan, 0, 'no footpath scan in loop group %d' % k)
            self.assertIsNotNone(best, 'no costmap in loop group %d' % k)
            self.assertGreaterEqual(min(best), 0.5, 'loop group %d: lawn edges (y = +-0.8 m) lethal at only %s of '
                                                    'the x checked' % (k, best))
        # Each jump is said, but throttled: a bag looping every 2.5 s must not fill the log (the
        # Costmap and, while it has a goal, the Planner: at most one warning each per 10 s).
        span = starts[-1] - starts[0]
        warned = rosout.matching('moved backwards', Log.WARN) + rosout.matching('jump back in time', Log.WARN)
        print('%d warnings about time going back in %.0f s of %d loops' % (len(warned), span, len(starts) - 1),
              flush=True)
        self.assertLessEqual(len(warned), 2 * (span // 10 + 1), [m.msg for m in warned])


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'replay', Replay)
