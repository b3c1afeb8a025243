#!/usr/bin/python3
"""rostest: the episode of a paper case study, driven through ROS topics alone, meets the scenario's
`expect:` block as `emonav sim` checks it: the goal reached, no collision, and the SII against the comfort
threshold 0.14 (below: the zone kept, no entry into the true personal zone; above: the zone entered)."""
import json
import sys
import unittest

import rospy
import yaml
from std_msgs.msg import String


class PaperCase(unittest.TestCase):
    def test_episode_meets_the_scenario_expectations(self):
        rospy.init_node("paper_case_test")
        with open(rospy.get_param("~scenario")) as f:
            expect = yaml.safe_load(f).get("expect", {})
        msg = rospy.wait_for_message("/emonav_sim/episode", String, timeout=180.0)
        m = json.loads(msg.data)
        entries = m["true_personal_zone"]["entries"]
        print("episode: reached_goal=%s collisions=%s max_sii=%.3f true_zone_entries=%d time_s=%.1f"
              % (m["reached_goal"], m["collisions"], m["max_sii"], entries, m["time_s"]), flush=True)
        if "reached_goal" in expect:
            self.assertEqual(m["reached_goal"], expect["reached_goal"] == "true")
        if "max_collisions" in expect:
            self.assertLessEqual(m["collisions"], int(expect["max_collisions"]))
        if "max_sii_below" in expect:
            self.assertLess(m["max_sii"], float(expect["max_sii_below"]))
            self.assertEqual(entries, 0, "the robot entered the true zone it knew")
        if "max_sii_above" in expect:
            self.assertGreater(m["max_sii"], float(expect["max_sii_above"]))
            self.assertGreater(entries, 0, "the robot did not enter the zone it did not know")


if __name__ == "__main__":
    import rostest
    rostest.rosrun("emonav_ros", "paper_case", PaperCase, sys.argv)
