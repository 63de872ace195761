#!/usr/bin/env python3
"""One value per parameter: every key of the shipped yaml (config/*.yaml, as the launch files load
them) equals the default the nodelet's code falls back to, which each nodelet records under its
`defaults/` namespace (include/footpath_nav/ros/param_defaults.h). A yaml key the code does not
read fails too (a typo, or a parameter that was removed).

Observation sources (the Costmap's obstacles/<source>) are per-sensor settings over costmap_2d's
generic defaults, as in costmap_2d: they are not compared."""
import math
import os
import time
import unittest

import rospkg
import rospy
import rostest
import yaml

# Robot-specific keys with no default in code, as in costmap_2d (the footprint's fallback is a
# circle of robot_radius).
NO_DEFAULT = {'footprint'}

# (shipped yaml, the namespace the launch files load it into)
LOADED = [
    ('segmentation.yaml', '/footpath/segmentation'),
    ('cloud_to_scan.yaml', '/footpath/cloud_to_scan'),
    ('costmap.yaml', '/costmap'),
    ('footprint.yaml', '/costmap'),
    ('planner.yaml', '/planner'),
    ('footprint.yaml', '/planner'),
]


def same(a, b):
    if isinstance(a, bool) or isinstance(b, bool):
        return a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return a == b


# Namespaces whose sub-dicts are observation sources (named by a launch file's observation_sources).
SOURCES = {'/costmap/obstacles'}


def compare(values, ns, problems, yaml_name):
    for key, value in values.items():
        if key in NO_DEFAULT:
            continue
        if isinstance(value, dict):
            if ns in SOURCES:
                continue
            compare(value, ns + '/' + key, problems, yaml_name)
            continue
        default_name = ns + '/defaults/' + key
        if not rospy.has_param(default_name):
            problems.append('%s: %s/%s is not read by the code (no %s)' % (yaml_name, ns, key, default_name))
        elif not same(value, rospy.get_param(default_name)):
            problems.append('%s: %s/%s is %r, the code\'s default %r' % (
                yaml_name, ns, key, value, rospy.get_param(default_name)))


class ParamDefaults(unittest.TestCase):
    def test_shipped_yaml_equals_the_code_defaults(self):
        rospy.init_node('param_defaults_test')
        config = os.path.join(rospkg.RosPack().get_path('footpath_nav'), 'config')
        end = time.time() + 60
        while not all(rospy.has_param(ns + '/defaults') for _, ns in LOADED) and time.time() < end:
            time.sleep(0.2)
        problems = []
        for name, ns in LOADED:
            self.assertTrue(rospy.has_param(ns + '/defaults'), '%s never recorded its defaults' % ns)
            with open(os.path.join(config, name)) as f:
                compare(yaml.safe_load(f) or {}, ns, problems, name)
        self.assertEqual(problems, [], '\n' + '\n'.join(problems))


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'param_defaults', ParamDefaults)
