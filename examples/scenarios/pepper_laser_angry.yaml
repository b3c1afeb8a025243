# The paper's angry_known case with Pepper's own merged laser (61 beams, 240 deg, 0.1-3.0 m) instead of the
# dense scanner. A leg 2 m away returns at most one or two of the 61 beams, below any leg detector's minimum
# cluster size, so with the default leg detector the robot never sees the person and enters the zone. With
# --people-source ground_truth (visible only within the laser's 3 m) it keeps out of it (both tested;
# docs/scenarios.md).
name: pepper_laser_angry
description: "angry_known with Pepper's own sparse 61-beam laser"
seed: 1
duration: 60
world:
  bounds: [0, 0, 8, 5]
  walls: true
robot:
  start: [1.0, 2.0, 0.0]
  goal: [6.5, 2.0, 0.0]
  goal_tolerance: 0.25
laser: pepper
people:
  - id: 1
    emotion: angry
    emotion_known: true
    age: adult
    behaviour: standing
    start: [3.75, 2.5, 3.14159265]
expect:
  reached_goal: "true"
  max_collisions: "0"
  max_sii_above: "0.14"
