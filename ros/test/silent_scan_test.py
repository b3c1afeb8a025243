#!/usr/bin/python3
"""rostest: the test plays a robot standing in an empty 10 m x 10 m map (map, tf, odometry, a 10 Hz scan
of the walls) with a goal 3 m ahead. While scans come, emonav_navigator drives; when the scan topic falls
silent it must command a stop within the navigator's scan_timeout (0.5 s) plus a few ticks and report
sensor_timeout as an ERROR in /diagnostics: first with people from its leg detector, then with people
from the people topic, which goes on publishing while the scan is silent."""
import math
import sys
import threading
import time
import unittest

import rospy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from emonav_ros.msg import EmotionPeople, EmotionPerson

STOP_WITHIN = 1.5  # [s] after the last scan: scan_timeout 0.5 s, the 10 Hz ticks, a loaded machine


def transform(parent, child, x, stamp):
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = parent, stamp, child
    t.transform.translation.x = x
    t.transform.rotation.w = 1.0
    return t


class SilentScan(unittest.TestCase):
    def setUp(self):
        rospy.init_node("silent_scan_test")
        self.lock = threading.Lock()
        self.cmds = []    # (wall time, |v|)
        self.diags = []   # (wall time, level, message)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diag)
        self.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=5)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=5)
        self.tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=5)
        self.people_pub = rospy.Publisher("people", EmotionPeople, queue_size=5)
        self.scanning = True
        self.people = False

    def on_cmd(self, msg):
        with self.lock:
            self.cmds.append((time.monotonic(), math.hypot(msg.linear.x, msg.linear.y) + abs(msg.angular.z)))

    def on_diag(self, msg):
        with self.lock:
            for s in msg.status:
                if s.name.startswith("emonav_navigator"):
                    self.diags.append((time.monotonic(), s.level, s.message))

    def world(self):
        """Map, goal, then 10 Hz tf, odometry, scans (while scanning) and people (when on)."""
        grid = OccupancyGrid()
        grid.header.frame_id = "map"
        grid.info.resolution, grid.info.width, grid.info.height = 0.05, 200, 200
        grid.info.origin.position.x = grid.info.origin.position.y = -5.0
        grid.info.origin.orientation.w = 1.0
        grid.data = [0] * (200 * 200)
        self.map_pub.publish(grid)
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.pose.position.x = 3.0
        goal.pose.orientation.w = 1.0
        rate = rospy.Rate(10)
        goal_sent = False
        while not rospy.is_shutdown() and not self.done:
            now = rospy.Time.now()
            self.tf_pub.publish(TFMessage([transform("map", "odom", 0.0, now), transform("odom", "base_link", 0.0, now),
                                           transform("base_link", "base_laser", 0.0, now)]))
            odom = Odometry()
            odom.header.stamp, odom.header.frame_id, odom.child_frame_id = now, "odom", "base_link"
            odom.pose.pose.orientation.w = 1.0
            self.odom_pub.publish(odom)
            if self.scanning:
                self.scan_pub.publish(self.scan(now))
            if self.people:
                people = EmotionPeople()
                people.header.stamp, people.header.frame_id = now, "map"
                people.people = [EmotionPerson(name="person_7", reliability=1.0, emotion="happy",
                                               emotion_confidence=1.0, age_group="adult")]
                people.people[0].position.x, people.people[0].position.y = -3.0, 3.0
                self.people_pub.publish(people)
            if not goal_sent and self.cmds:
                self.goal_pub.publish(goal)
                goal_sent = True
            rate.sleep()

    def scan(self, stamp):
        """A 360-beam scan of the square's walls at +-4.5 m seen from the origin."""
        s = LaserScan()
        s.header.stamp, s.header.frame_id = stamp, "base_laser"
        s.angle_min, s.angle_increment = -math.pi, 2 * math.pi / 360
        s.angle_max = s.angle_min + 359 * s.angle_increment
        s.range_min, s.range_max, s.scan_time = 0.05, 10.0, 0.1
        s.ranges = [4.5 / max(abs(math.cos(s.angle_min + i * s.angle_increment)),
                              abs(math.sin(s.angle_min + i * s.angle_increment))) for i in range(360)]
        return s

    def wait_moving(self, since, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self.lock:
                if any(t > since and v > 0.05 for t, v in self.cmds):
                    return True
            time.sleep(0.05)
        return False

    def check_stop(self, silent_at, source):
        time.sleep(STOP_WITHIN + 1.0)
        with self.lock:
            after = [(t - silent_at, v) for t, v in self.cmds if t > silent_at + STOP_WITHIN]
            diag = [(t - silent_at, l, m) for t, l, m in self.diags if t > silent_at]
        self.assertTrue(after, "no command after the scan fell silent")
        self.assertTrue(all(v == 0.0 for _, v in after), "moving on stale data (%s): %s" % (source, after[:5]))
        errors = [d for d in diag if d[1] == DiagnosticStatus.ERROR and "sensor_timeout" in d[2]]
        self.assertTrue(errors, "no sensor_timeout diagnostic (%s): %s" % (source, diag[-3:]))
        self.assertIn(source, errors[0][2])
        self.assertLess(errors[0][0], STOP_WITHIN + 0.5)
        print("%s: stopped, diagnostic after %.2f s: %s" % (source, errors[0][0], errors[0][2]), flush=True)

    def test_a_silent_scan_stops_the_robot_with_a_diagnostic(self):
        self.done = False
        world = threading.Thread(target=self.world, daemon=True)
        world.start()
        try:
            # 1. People from the navigator's own leg detector.
            self.assertTrue(self.wait_moving(0.0, 30.0), "the navigator never drove while scans came")
            self.scanning = False
            self.check_stop(time.monotonic(), "leg detector")
            # 2. People from the people topic, which stays live while the scan is silent.
            self.people = True
            self.scanning = True
            self.assertTrue(self.wait_moving(time.monotonic(), 10.0), "no drive again once scans came back")
            self.scanning = False
            self.check_stop(time.monotonic(), "people topic")
        finally:
            self.done = True
            world.join(5.0)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("emonav_ros", "silent_scan", SilentScan, sys.argv)
