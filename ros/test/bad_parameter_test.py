#!/usr/bin/python3
"""rostest: emonav_navigator started with a malformed parameter exits with status 1 and the library's
message naming the parameter and its value, within seconds (never runs on a bad value)."""
import subprocess
import sys
import unittest

import roslib.packages
import rospy

CASES = [
    # (parameter under the node's namespace, value, words the message must contain)
    ("dwa/max_vel_trans", -1.0, ["DwaParams", "max_vel_trans", "-1"]),
    ("proxemics/angry_radius", 0.0, ["ProxemicsParams", "angry_radius"]),
    ("controller_frequency", 0.0, ["NodeParams", "controller_frequency"]),
    ("goal_tolerance", "far", ["~goal_tolerance", "far", "expected a number"]),
    ("local_controller", "teleport", ["local_controller", "teleport"]),
    ("dwa/max_vel_tran", 0.5, ["~dwa/max_vel_tran", "unknown parameter"]),
]


class BadParameter(unittest.TestCase):
    def test_each_malformed_parameter_stops_the_node_with_its_message(self):
        rospy.init_node("bad_parameter_test")
        node = roslib.packages.find_node("emonav_ros", "emonav_navigator")[0]
        for i, (name, value, words) in enumerate(CASES):
            ns = "/bad_nav_%d" % i
            rospy.set_param(ns + "/" + name, value)
            try:
                run = subprocess.run([node, "__name:=bad_nav_%d" % i], stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, timeout=20, text=True)
            finally:
                rospy.delete_param(ns)
            print("%s=%r -> exit %d: %s" % (name, value, run.returncode, run.stdout.strip().splitlines()[-1:]))
            self.assertEqual(run.returncode, 1, "%s=%r: %s" % (name, value, run.stdout))
            for w in words:
                self.assertIn(w, run.stdout, "%s=%r" % (name, value))


if __name__ == "__main__":
    import rostest
    rostest.rosrun("emonav_ros", "bad_parameter", BadParameter, sys.argv)
