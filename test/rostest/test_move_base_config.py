#!/usr/bin/env python3
"""config/move_base/ and launch/move_base.launch, checked the way the real move_base would read
them (move_base is not packaged here, so the launch file is parsed, not run): the layer is named
`obstacles` and the clear-costmap recoveries clear it, the camera scan's +inf beams clear, both
costmaps roll in odom, and the footprint and topics agree with footpath_nav's own config."""
import os
import sys
import unittest

import roslaunch.config
import rostest
import yaml

SOURCE = sys.argv[sys.argv.index('--source-dir') + 1]


class MoveBaseConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        launch = os.path.join(SOURCE, 'launch', 'move_base.launch')
        cls.config = roslaunch.config.load_config_default([launch], None, verbose=False)
        cls.params = {k: v.value for k, v in cls.config.params.items()}
        with open(os.path.join(SOURCE, 'config', 'footprint.yaml')) as f:
            cls.footprint = yaml.safe_load(f)

    def p(self, name):
        self.assertIn(name, self.params)
        return self.params[name]

    def test_move_base_node_and_perception(self):
        types = {(n.package, n.type) for n in self.config.nodes}
        self.assertIn(('move_base', 'move_base'), types)
        self.assertIn('load footpath_nav/CloudToScan /perception_manager --no-bond',
                      [n.args for n in self.config.nodes if n.type == 'nodelet'])

    def test_layers_and_recoveries(self):
        for costmap in ('local_costmap', 'global_costmap'):
            names = [layer['name'] for layer in self.p('/move_base/%s/plugins' % costmap)]
            self.assertEqual(names, ['obstacles', 'inflation'])
            self.assertEqual(self.p('/move_base/%s/global_frame' % costmap), 'odom')
            self.assertTrue(self.p('/move_base/%s/rolling_window' % costmap))
            self.assertEqual(self.p('/move_base/%s/obstacles/observation_sources' % costmap), 'velodyne footpath_scan')
        for recovery in ('conservative_reset', 'aggressive_reset'):
            self.assertEqual(self.p('/move_base/%s/layer_names' % recovery), ['obstacles'])

    def test_camera_scan_clears_with_its_inf_beams(self):
        # The scan marks the footpath's edges and its +inf beams (use_inf) clear what they cross.
        self.assertTrue(self.p('/footpath/cloud_to_scan/use_inf'))
        for costmap in ('local_costmap', 'global_costmap'):
            src = '/move_base/%s/obstacles/footpath_scan/' % costmap
            self.assertEqual(self.p(src + 'topic'), '/footpath/scan')
            self.assertEqual(self.p(src + 'data_type'), 'LaserScan')
            self.assertTrue(self.p(src + 'inf_is_valid'))
            self.assertTrue(self.p(src + 'clearing') and self.p(src + 'marking'))
            self.assertLess(self.p(src + 'min_obstacle_height'), 0.0, 'the scan lies at z = 0')

    # costmap_2d's documented parameters (wiki.ros.org/costmap_2d, Costmap2DROS and the layers'
    # pages), by where they are read: a key elsewhere is silently ignored by the real move_base.
    COSTMAP_KEYS = {'global_frame', 'robot_base_frame', 'transform_tolerance', 'update_frequency',
                    'publish_frequency', 'rolling_window', 'always_send_full_costmap', 'width', 'height',
                    'resolution', 'origin_x', 'origin_y', 'track_unknown_space', 'footprint', 'footprint_padding',
                    'robot_radius', 'plugins'}
    OBSTACLE_LAYER_KEYS = {'enabled', 'observation_sources', 'track_unknown_space', 'combination_method',
                           'max_obstacle_height', 'footprint_clearing_enabled', 'obstacle_range', 'raytrace_range'}
    INFLATION_LAYER_KEYS = {'enabled', 'inflation_radius', 'cost_scaling_factor', 'inflate_unknown'}

    def test_every_key_is_where_costmap_2d_reads_it(self):
        for costmap in ('local_costmap', 'global_costmap'):
            prefix = '/move_base/%s/' % costmap
            keys = {k[len(prefix):] for k in self.params if k.startswith(prefix)}
            top = {k for k in keys if '/' not in k}
            self.assertEqual(top - self.COSTMAP_KEYS, set(), '%s: not costmap-level keys' % costmap)
            obstacles = {k.split('/')[1] for k in keys if k.startswith('obstacles/')}
            sources = set(self.p(prefix + 'obstacles/observation_sources').split())
            self.assertEqual(obstacles - self.OBSTACLE_LAYER_KEYS - sources, set(), '%s obstacles/' % costmap)
            inflation = {k.split('/')[1] for k in keys if k.startswith('inflation/')}
            self.assertEqual(inflation - self.INFLATION_LAYER_KEYS, set(), '%s inflation/' % costmap)

    def test_both_costmaps_start_unknown(self):
        # Costmap2DROS reads track_unknown_space at its own level to start the master grid unknown;
        # in the obstacle layer alone the master grid starts free (0 unknown cells, no map).
        for costmap in ('local_costmap', 'global_costmap'):
            self.assertIs(self.p('/move_base/%s/track_unknown_space' % costmap), True)
            self.assertIs(self.params.get('/move_base/%s/obstacles/track_unknown_space' % costmap, True), True)

    def test_footprint_matches_footpath_nav(self):
        for costmap in ('local_costmap', 'global_costmap'):
            self.assertEqual(self.p('/move_base/%s/footprint' % costmap), self.footprint['footprint'])
            self.assertEqual(self.p('/move_base/%s/footprint_padding' % costmap), self.footprint['footprint_padding'])

    def test_shipped_nodelets_load_without_a_bond(self):
        # A bonded nodelet is unloaded by its bond's callback while the manager's Loader is being
        # destroyed at exit, and the manager aborts on a destroyed mutex (docs/design.md).
        for name in ('footpath_nav.launch', 'navigation.launch', 'perception.launch', 'move_base.launch'):
            config = roslaunch.config.load_config_default([os.path.join(SOURCE, 'launch', name)], None,
                                                          verbose=False)
            loads = [n.args.split() for n in config.nodes if n.type == 'nodelet' and n.args.startswith('load ')]
            self.assertTrue(loads, name)
            for args in loads:
                self.assertIn('--no-bond', args, '%s: %s' % (name, ' '.join(args)))

    def test_velodyne_topic_arg(self):
        launch = os.path.join(SOURCE, 'launch', 'move_base.launch')
        config = roslaunch.config.load_config_default([(launch, ['velodyne_points:=/mid/points'])], None,
                                                      verbose=False)
        self.assertEqual(config.params['/move_base/local_costmap/obstacles/velodyne/topic'].value, '/mid/points')


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'move_base_config', MoveBaseConfig)
