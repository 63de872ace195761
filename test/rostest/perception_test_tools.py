"""Shared helpers of the perception rostests: bag replay, output capture, rosout and master checks."""
import os
import threading
import time

import numpy as np
import rosbag
import rosgraph
import rospy
from rosgraph_msgs.msg import Log

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, '..', '..'))
BAG = os.path.join(SOURCE_DIR, 'rosbags', 'footpath_scene.bag')


def wait_for(condition, timeout, what, poll=0.05):
    end = time.time() + timeout
    while time.time() < end and not rospy.is_shutdown():
        if condition():
            return True
        time.sleep(poll)
    raise AssertionError('timed out after %.0f s waiting for %s' % (timeout, what))


class Collector(object):
    """Keeps every message of a topic."""

    def __init__(self, topic, msg_type):
        self.messages = []
        self._lock = threading.Lock()
        self.sub = rospy.Subscriber(topic, msg_type, self._cb, queue_size=50, buff_size=2 ** 26)

    def _cb(self, msg):
        with self._lock:
            self.messages.append(msg)

    def count(self):
        with self._lock:
            return len(self.messages)

    def unregister(self):
        self.sub.unregister()


class RosoutWatcher(object):
    """Collects /rosout lines, to check what a user would read in the log."""

    def __init__(self):
        self.lines = []
        self._lock = threading.Lock()
        rospy.Subscriber('/rosout', Log, self._cb, queue_size=1000)

    def _cb(self, msg):
        with self._lock:
            self.lines.append(msg)

    def matching(self, text, min_level=Log.ERROR):
        with self._lock:
            return [m for m in self.lines if text in m.msg and m.level >= min_level]


class BagReplay(object):
    """Publishes a bag's messages, frame by frame, keeping their stamps (so no sim time is needed)."""

    def __init__(self, path=BAG):
        with rosbag.Bag(path) as bag:
            self.messages = [(topic, msg) for topic, msg, _ in bag.read_messages()]
        self.pubs = {}
        for topic, msg in self.messages:
            if topic not in self.pubs:
                self.pubs[topic] = rospy.Publisher(topic, type(msg), queue_size=20, latch=(topic == '/tf_static'))

    def frames(self, topic='/camera/color/image_raw'):
        return [m for t, m in self.messages if t == topic]

    def wait_connected(self, topics, timeout=20.0):
        wait_for(lambda: all(self.pubs[t].get_num_connections() > 0 for t in topics), timeout,
                 'subscribers of %s' % ', '.join(topics))

    def play(self, rate=5.0, on_frame=None):
        """Publishes everything; waits 1/rate after each camera frame (on_frame(i) may wait instead)."""
        frame = 0
        for topic, msg in self.messages:
            self.pubs[topic].publish(msg)
            if topic == '/camera/depth_registered/points':
                if on_frame:
                    on_frame(frame)
                else:
                    time.sleep(1.0 / rate)
                frame += 1


def manager_subscriptions(manager='/perception_manager'):
    """Topics the manager node subscribes to, from the master."""
    _, subscribers, _ = rosgraph.Master('/perception_test').getSystemState()
    return set(topic for topic, nodes in subscribers if manager in nodes)


class Grid(object):
    """An OccupancyGrid's cells, looked up by position in its frame."""

    def __init__(self, msg):
        self.cells = np.array(msg.data, dtype=np.int16).reshape(msg.info.height, msg.info.width)
        self.res, self.ox, self.oy = msg.info.resolution, msg.info.origin.position.x, msg.info.origin.position.y

    def index(self, x, y):
        return int((x - self.ox) / self.res), int((y - self.oy) / self.res)

    def lethal_near(self, x, y, tol):
        i0, j0 = self.index(x - tol, y - tol)
        i1, j1 = self.index(x + tol, y + tol)
        return bool((self.cells[j0:j1 + 1, i0:i1 + 1] == 100).any())
