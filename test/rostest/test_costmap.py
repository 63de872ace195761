#!/usr/bin/env python3
"""The Costmap nodelet on synthetic sensor data: the lethal cells sit where the geometry puts
them, in fused mode a footpath edge seen only by the camera is lethal while in lidar_only mode it
is not, so is the lawn behind it that the scan cannot show, empty camera rays clear, and bad input
is reported without stopping the costmap."""
import math
import sys
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import OccupancyGrid
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan, PointCloud2
from std_msgs.msg import Header
from std_srvs.srv import Empty
from visualization_msgs.msg import Marker, MarkerArray

import perception_test_tools as tools  # noqa: E402

MODE = sys.argv[sys.argv.index('--mode') + 1]
EDGE = 0.75            # the footpath's lawn edges, y = +-0.75 m (seen only by the camera)
POLE = (2.0, -0.3)     # a pole both sensors see


def footpath_scan(stamp, frame='base_link', edge=EDGE, nan_beams=False):
    """What CloudToScan gives for a straight path: returns on the lawn edges, inf straight ahead."""
    scan = LaserScan(angle_min=-0.8, angle_max=0.8, angle_increment=0.01, range_min=0.1, range_max=8.0)
    scan.header.stamp, scan.header.frame_id = stamp, frame
    n = int(round((scan.angle_max - scan.angle_min) / scan.angle_increment)) + 1
    for i in range(n):
        a = scan.angle_min + i * scan.angle_increment
        r = edge / abs(math.sin(a)) if abs(math.sin(a)) > 1e-6 else float('inf')
        pole = math.atan2(POLE[1], POLE[0])
        if abs(a - pole) < 0.04:
            r = min(r, math.hypot(*POLE))
        scan.ranges.append(r if r <= 4.0 else float('inf'))
        if nan_beams and i % 5 == 0:
            scan.ranges[-1] = float('nan')
    return scan


def obstacle_cloud(stamp, frame='base_link', edge=EDGE):
    """What MaskToCloud gives with that scan (CloudToScan's input): a 0.3 m band of lawn beyond
    each edge on the ground (z = 0), 1-4 m ahead (the walker tests' lawn stays clear), and the pole."""
    pts = [(x * 0.05, side * (edge + k * 0.05), 0.0) for x in range(20, 81) for side in (1, -1)
           for k in range(7)]
    pts += [(POLE[0], POLE[1], z) for z in (0.2, 0.5, 0.8)]
    return point_cloud2.create_cloud_xyz32(Header(stamp=stamp, frame_id=frame), pts)


def footpath_points(stamp, frame='base_link', edge=EDGE):
    """MaskToCloud's footpath points: the ground between the edges, 1-4 m ahead, every 5 cm."""
    pts = [(x * 0.05, y * 0.05, 0.0) for x in range(20, 81) for y in range(-int(edge / 0.05) + 1, int(edge / 0.05))]
    return point_cloud2.create_cloud_xyz32(Header(stamp=stamp, frame_id=frame), pts)


def velodyne_cloud(stamp, frame='velodyne', walker=None):
    """The pole as LiDAR points (the sensor 0.4 m up), plus ground returns the height band drops;
    with walker=(x, y), the near half of a person (radius 0.25 m) there too."""
    pts = [(POLE[0] + dx, POLE[1] + dy, z - 0.4) for z in (0.2, 0.5, 0.8) for dx in (-0.02, 0.02)
           for dy in (-0.02, 0.02)]
    if walker:
        towards = math.atan2(-walker[1], -walker[0])
        pts += [(walker[0] + 0.25 * math.cos(a), walker[1] + 0.25 * math.sin(a), z - 0.4)
                for a in (towards + math.pi * (k / 11.0 - 0.5) for k in range(12)) for z in (0.3, 0.6, 0.9)]
    pts += [(x * 0.5, y * 0.5, -0.4) for x in range(1, 8) for y in range(-4, 5)]  # ground, z = 0
    return point_cloud2.create_cloud_xyz32(Header(stamp=stamp, frame_id=frame), pts)


class CostmapTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('costmap_test')
        cls.rosout = tools.RosoutWatcher()
        cls.grids = tools.Collector('/costmap/costmap', OccupancyGrid)
        cls.status = tools.Collector('/costmap/status', DiagnosticStatus)
        cls.moving = tools.Collector('/costmap/moving_obstacles', MarkerArray)
        cls.scan_pub = rospy.Publisher('/footpath/scan', LaserScan, queue_size=5)
        cls.obstacle_pub = rospy.Publisher('/footpath/obstacle_points', PointCloud2, queue_size=5)
        cls.footpath_pub = rospy.Publisher('/footpath/footpath_points', PointCloud2, queue_size=5)
        cls.cloud_pub = rospy.Publisher('/velodyne_points', PointCloud2, queue_size=5)
        tools.wait_for(lambda: cls.grids.count() > 0, 60, 'the costmap')

    def camera(self, stamp, edge=EDGE, footpath=False, **scan_args):
        """The camera's scan and the obstacle cloud it was flattened from; with footpath, its
        footpath points too."""
        self.scan_pub.publish(footpath_scan(stamp, edge=edge, **scan_args))
        self.obstacle_pub.publish(obstacle_cloud(stamp, edge=edge))
        if footpath:
            self.footpath_pub.publish(footpath_points(stamp, edge=edge))

    def feed(self, seconds=1.5, **scan_args):
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end:
            stamp = rospy.Time.now()
            self.camera(stamp, **scan_args)
            self.cloud_pub.publish(velodyne_cloud(stamp))
            rospy.sleep(0.1)
        n = self.grids.count()
        tools.wait_for(lambda: self.grids.count() > n, 5, 'a new costmap')
        return self.grids.messages[-1]

    @classmethod
    def near(cls, grid, x, y):
        """The highest cost within a cell of (x, y): a point on a cell boundary may land either side."""
        r = grid.info.resolution
        return max(cls.cell(grid, x + dx * r, y + dy * r) for dx in (-1, 0, 1) for dy in (-1, 0, 1))

    @staticmethod
    def cell(grid, x, y):
        mx = int(math.floor((x - grid.info.origin.position.x) / grid.info.resolution))
        my = int(math.floor((y - grid.info.origin.position.y) / grid.info.resolution))
        return grid.data[my * grid.info.width + mx]

    def test_a2_inflation_changes_at_run_time(self):
        """inflation_radius lowered in rqt_reconfigure shrinks the inflated ring from the next update."""
        from dynamic_reconfigure.client import Client
        client = Client('costmap/inflation', timeout=30)
        described = {p['name']: p['default'] for p in client.get_parameter_descriptions()}
        recorded = rospy.get_param('costmap/inflation/defaults')
        for name, value in described.items():       # one default: the .cfg's is the nodelet's
            self.assertEqual(recorded[name], value, name)

        def inflated(grid):  # above the unseen footpath's 39 (fused), below inscribed (99)
            return sum(1 for v in grid.data if 39 < v < 99)
        before = inflated(self.feed())
        try:
            kept = client.update_configuration({'inflation_radius': 0.25})
            self.assertAlmostEqual(kept['inflation_radius'], 0.25)
            self.feed(0.5)
            after = inflated(self.feed())
            self.assertGreater(before, 0)
            self.assertLess(after, 0.7 * before)
        finally:
            client.update_configuration({'inflation_radius': 0.5})
            self.feed(0.5)

    def test_a_lethal_cells_where_the_geometry_puts_them(self):
        grid = self.feed()
        self.assertEqual((grid.header.frame_id, grid.info.width, grid.info.height), ('odom', 200, 200))
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)
        pole = self.cell(grid, *POLE)
        if MODE == 'ss_only':
            self.assertEqual(pole, 100, 'the camera sees the pole too')
        else:
            self.assertEqual(pole, 100)
        # Inflation: inscribed (99) next to the pole, decaying further out, free far away.
        self.assertEqual(self.cell(grid, POLE[0] - 0.15, POLE[1]), 99)
        far = self.cell(grid, POLE[0] - 0.45, POLE[1])
        self.assertTrue(0 <= far < 99 or (MODE == 'lidar_only' and far == -1), far)

    def test_b_camera_only_edge_is_lethal_in_fused_mode_only(self):
        grid = self.feed()
        edge_cells = [self.near(grid, x, side * EDGE) for x in (1.5, 2.5, 3.0) for side in (1, -1)
                      if not (side < 0 and x > 1.9)]  # the pole hides the right edge beyond it
        if MODE == 'lidar_only':
            self.assertTrue(all(c < 99 for c in edge_cells), 'LiDAR alone must not see the lawn: %s' % edge_cells)
        else:
            self.assertTrue(all(c == 100 for c in edge_cells), edge_cells)
        # The footpath between the edges is no obstacle in any mode that sees it (with the camera,
        # cells its scan cleared but no footpath point landed on cost unseen_footpath_cost: 100,
        # 39 in the OccupancyGrid; this test feeds no footpath points).
        centre = self.cell(grid, 3.0, 0.2)
        self.assertIn(centre, (39,) if MODE != 'lidar_only' else (0, -1))

    def test_b2_lawn_behind_the_edge_is_lethal_in_fused_mode_only(self):
        # The scan holds the nearest background per bearing: the edge. The lawn 0.2 m beyond it
        # (a bend's inner corner, seen across the first leg's edge) is in the obstacle cloud only.
        grid = self.feed()
        behind = [self.cell(grid, x, side * (EDGE + 0.2)) for x in (2.0, 3.0) for side in (1, -1)]
        if MODE == 'fused':
            self.assertTrue(all(c == 100 for c in behind), behind)
        else:  # lidar_only: no camera; ss_only: the paper's camera-only system, the scan alone
            self.assertTrue(all(c < 100 for c in behind), behind)

    def test_c_empty_rays_clear_and_clear_service(self):
        if MODE == 'lidar_only':
            self.skipTest('no camera scan in lidar_only')
        self.feed()
        # The edge moves out (a wider path): rays with no return and the footpath seen there now
        # clear the old edge cells and the lawn behind them (where no beam passes, the footpath
        # points do: the obstacle cloud marked every lawn cell in view).
        grid = self.feed(edge=1.5, footpath=True)
        self.assertLess(self.near(grid, 2.5, EDGE), 99)
        self.assertEqual(self.near(grid, 2.5, 1.5), 100)
        rospy.ServiceProxy('/costmap/clear', Empty)()
        n = self.grids.count()
        tools.wait_for(lambda: self.grids.count() > n + 1, 5, 'a costmap after clearing')

    def test_d_status_says_current(self):
        self.feed(0.5)
        self.assertEqual(self.status.messages[-1].level, DiagnosticStatus.OK, self.status.messages[-1].message)

    def test_d2_a_silent_sensor_is_stale_after_expected_update_rate_seconds(self):
        # costmap.yaml: 0.5 s for both sources, in seconds as costmap_2d (read as Hz, 0.5 would
        # allow 2 s). The Velodyne (a marking source in every mode that has it) falls silent 1 s.
        if MODE == 'ss_only':
            self.skipTest('no Velodyne in ss_only')
        self.feed(0.5)
        t0 = rospy.Time.now()
        while (rospy.Time.now() - t0).to_sec() < 1.0:
            self.camera(rospy.Time.now())
            rospy.sleep(0.1)
        self.assertEqual(self.status.messages[-1].level, DiagnosticStatus.ERROR, self.status.messages[-1].message)
        self.assertIn('velodyne', self.status.messages[-1].message)
        self.feed(0.5)
        self.assertEqual(self.status.messages[-1].level, DiagnosticStatus.OK, self.status.messages[-1].message)

    def test_e_nan_ranges_and_unknown_frames_do_not_stop_it(self):
        if MODE == 'lidar_only':
            self.skipTest('no camera scan in lidar_only')
        self.feed(nan_beams=True)
        for _ in range(8):  # past the tf filter's queue, which drops (and reports) the oldest
            self.scan_pub.publish(footpath_scan(rospy.Time.now(), frame='nowhere'))
            rospy.sleep(0.1)
        tools.wait_for(lambda: self.rosout.matching("no transform from 'nowhere' to 'odom'"), 10, 'the tf error')
        grid = self.feed()
        self.assertEqual(self.near(grid, 2.5, EDGE), 100, 'still updating')

    def test_f_a_walker_marks_where_it_is_going(self):
        if MODE == 'ss_only':
            self.skipTest('the walker tracker runs on the LiDAR')
        # A pedestrian crossing 2.5 m ahead at 1.2 m/s (+y): the cells it will cross in the next
        # seconds cost moving_obstacles/cost (200: 77 in the OccupancyGrid) before it gets
        # there, the same cells beside its line do not, and the static pole is no walker.
        # It walks on until a costmap newer than its arrow is in: a costmap stamped after the last
        # scan would show its last marks where the test expects it already gone on. It starts at
        # y = -3.2 so that by then it is short of the pole's shadow (y > -0.7), where the Velodyne
        # flattened into one scan (costmap_velodyne_scan) sees only its part beside the pole.
        t0 = rospy.Time.now()
        walker_y = lambda t: -3.2 + 1.2 * (t - t0).to_sec()  # noqa: E731
        arrows = lambda: [m for m in self.moving.messages[-1].markers if m.action == Marker.ADD]  # noqa: E731
        found = grid = None
        while grid is None:
            self.assertLess((rospy.Time.now() - t0).to_sec(), 4.0, 'no moving obstacle and a costmap after it in 4 s')
            stamp = rospy.Time.now()
            self.cloud_pub.publish(velodyne_cloud(stamp, walker=(2.5, walker_y(stamp))))
            self.camera(stamp)
            rospy.sleep(0.1)
            if found is None and (rospy.Time.now() - t0).to_sec() >= 1.4 and self.moving.count() and arrows():
                found = arrows()
            if found and self.grids.messages[-1].header.stamp >= found[0].header.stamp:
                grid = self.grids.messages[-1]  # one from before may hold a younger track's shorter sweep
        self.assertEqual(len(found), 1, 'the pole is static')
        a = found[0]
        self.assertEqual((a.type, a.header.frame_id), (Marker.ARROW, 'odom'))
        p, q = a.points
        # The walker itself, though the LiDAR sees its near side only (its points' middle lies
        # 0.1 m short and their far ends 0.35 m from it: arrows 0.6-0.8 m wide before cluster()
        # inferred the far side).
        self.assertAlmostEqual(p.x, 2.5, delta=0.08)
        self.assertAlmostEqual(p.y, walker_y(a.header.stamp), delta=0.15)
        self.assertAlmostEqual(q.x - p.x, 0.0, delta=0.25)  # m in 1 s: the velocity
        self.assertAlmostEqual(q.y - p.y, 1.2, delta=0.25)
        self.assertAlmostEqual(a.scale.x, 0.5, delta=0.08)  # as wide as the walker
        y = walker_y(grid.header.stamp)
        self.assertTrue(-1.6 < y < -0.5, y)  # from -1.52 (its arrow at 1.4 s) on, short of the lawn edge's reach
        # Beyond y = 0.3 the lawn edge's own cost (fused mode) would pass for the walker's.
        for ahead in (0.5, 1.0) + ((2.4,) if MODE == 'lidar_only' else ()):
            self.assertGreaterEqual(self.cell(grid, 2.5, y + ahead), 77, 'the walker will be %.1f m on' % ahead)
        self.assertLess(self.cell(grid, 3.5, y + 1.0), 77, 'only its own lane')
        # Where it walked 1 s ago its marks are gone (no ray in this test crosses them).
        self.assertLess(self.cell(grid, 2.5, y - 1.0), 99, 'the trail behind the walker is cleared')

    def publish_without_walker(self, seconds):
        t0 = rospy.Time.now()
        while (rospy.Time.now() - t0).to_sec() < seconds:
            stamp = rospy.Time.now()
            self.cloud_pub.publish(velodyne_cloud(stamp))
            self.camera(stamp)
            rospy.sleep(0.1)

    def test_g_a_pacing_walker_is_predicted_to_turn_back(self):
        if MODE == 'ss_only':
            self.skipTest('the walker tracker runs on the LiDAR')
        # indoor_glass's pacer: across 2.5 m ahead between y = -0.8 and 0.8 at 0.8 m/s. Once it
        # has turned at both ends, its arrow comes with a walker_turns marker (same id) holding
        # both ends, which the Planner reads to predict its turns.
        self.publish_without_walker(1.0)  # any earlier track times out

        def pacer_y(t):
            u = (0.8 * (t - t0).to_sec()) % 3.2
            return -0.8 + u if u < 1.6 else 0.8 - (u - 1.6)

        def turns():
            if not self.moving.count():
                return None
            markers = [m for m in self.moving.messages[-1].markers if m.action == Marker.ADD]
            arrows = [m for m in markers if m.type == Marker.ARROW]
            spheres = [m for m in markers if m.ns == 'walker_turns']
            return (arrows, spheres) if arrows and spheres and len(spheres[0].points) == 2 else None
        t0 = rospy.Time.now()
        found = None
        while not found and (rospy.Time.now() - t0).to_sec() < 12.0:  # turns at 2, 4, 6... s
            stamp = rospy.Time.now()
            self.cloud_pub.publish(velodyne_cloud(stamp, walker=(2.5, pacer_y(stamp))))
            self.camera(stamp)
            rospy.sleep(0.1)
            found = turns()
        self.assertTrue(found, "no walker_turns marker with both ends beside the pacer's arrow in 12 s")
        arrows, spheres = found
        self.assertEqual(len(spheres), 1)
        self.assertEqual(spheres[0].type, Marker.SPHERE_LIST)
        self.assertIn(spheres[0].id, [a.id for a in arrows], 'the same id as its arrow')
        ends = sorted(p.y for p in spheres[0].points)
        self.assertAlmostEqual(ends[0], -0.8, delta=0.25)
        self.assertAlmostEqual(ends[1], 0.8, delta=0.25)
        for p in spheres[0].points:
            self.assertAlmostEqual(p.x, 2.5, delta=0.2)

    def test_h_a_walker_that_stood_before_is_expected_to_stand_as_long(self):
        if MODE == 'ss_only':
            self.skipTest('the walker tracker runs on the LiDAR')
        # indoor_glass's pacer: across 2.5 m ahead, 2 s walking (0.8 m/s) and 4 s standing at
        # each end. After its first stand, its next stands come with a walker_wait marker (same id
        # as its arrow, "waits T s") counting down the 4 s it stood before, less the fit's 1 s.
        # Once seen to stand, it also comes with a walker_turn_wait marker ("stands T s at turns").
        # Four stands, so that a track lost once (unseen for track_timeout, 0.6 s of scans) still
        # shows it later. Its beat (y 0 to 1.6 m) keeps it clear of the pole's bearing: walking
        # behind the pole, the pole takes the beams of some of its points in the Velodyne
        # flattened to a scan, the rest can fall into two clusters, the track splits and its
        # stands are learnt a beat later.
        self.publish_without_walker(1.0)  # any earlier track times out

        def pacer_y(t):
            u = (t - t0).to_sec() % 12.0
            if u < 2.0:
                return 0.8 * u
            if u < 6.0:
                return 1.6
            if u < 8.0:
                return 1.6 - 0.8 * (u - 6.0)
            return 0.0
        t0 = rospy.Time.now()
        waits, turn_waits, arrows_seen = [], [], {}
        while (rospy.Time.now() - t0).to_sec() < 24.0:  # stands 2-6, 8-12, 14-18 and 20-24 s
            stamp = rospy.Time.now()
            self.cloud_pub.publish(velodyne_cloud(stamp, walker=(2.5, pacer_y(stamp))))
            self.camera(stamp)
            rospy.sleep(0.1)
            if self.moving.count():
                msg = self.moving.messages[-1]
                markers = [m for m in msg.markers if m.action == Marker.ADD]
                arrows = [m.id for m in markers if m.type == Marker.ARROW]
                seen = (msg.markers[0].header.stamp - t0).to_sec()
                for a in arrows:
                    arrows_seen.setdefault(a, [seen, seen])[1] = seen  # first and last seen
                for m in markers:
                    if m.ns == 'walker_wait':
                        self.assertEqual(m.type, Marker.TEXT_VIEW_FACING)
                        self.assertIn(m.id, arrows, 'the same id as its arrow')
                        waits.append(((m.header.stamp - t0).to_sec(), float(m.text.split()[1])))
                    if m.ns == 'walker_turn_wait':  # "stands T s at turns": it will stand at its ends too
                        self.assertEqual(m.type, Marker.TEXT_VIEW_FACING)
                        self.assertIn(m.id, arrows, 'the same id as its arrow')
                        turn_waits.append(((m.header.stamp - t0).to_sec(), float(m.text.split()[1])))
        tracks = ', '.join('id %d %.1f-%.1f s' % (a, f, l) for a, (f, l) in sorted(arrows_seen.items()))
        self.assertTrue(waits, 'no walker_wait marker in its second, third or fourth stand; arrows seen: ' + tracks)
        ends = {}
        for t, w in waits:
            self.assertGreater(t, 8.0, 'none in its first stand (not yet seen to stand)')
            end = 6.0 * math.ceil((t - 0.5) / 6.0)  # the stand it is in (the fit sees it late)
            self.assertLessEqual(t + w, end + 0.2,
                                 'expected to stand past when it sets off (stand ending %.0f s)' % end)
            ends[end] = max(ends.get(end, 0.0), t + w)
        for end, latest in ends.items():
            self.assertGreater(latest, end - 2.0, 'expected to stand most of its 4 s (stand ending %.0f s)' % end)
        self.assertTrue(turn_waits, 'no walker_turn_wait marker after its first stand; arrows seen: ' + tracks)
        for t, w in turn_waits:
            self.assertGreater(t, 6.0, 'none before its first stand ended')
            self.assertLess(abs(w - 3.0), 0.6,
                            'its 4 s stands, less the fit 1 s, at each end (at %.1f s: %.2f s)' % (t, w))


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'costmap_' + MODE, CostmapTest)
