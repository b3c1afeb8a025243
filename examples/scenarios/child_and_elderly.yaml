# A happy child stands near the robot's line and an elderly neutral person walks slowly across further on.
# Expected: no contact with either, the goal reached, and the robot keeps outside both people's
# physical-safety distance (SII below 0.54).
name: child_and_elderly
description: "a standing child and a slowly crossing elderly person"
seed: 5
duration: 70
world:
  bounds: [0, 0, 11, 6]
  walls: true
robot:
  start: [1.0, 3.0, 0.0]
  goal: [10.0, 3.0, 0.0]
laser: dense
people:
  - id: 1
    emotion: happy
    emotion_known: true
    age: child
    behaviour: standing
    start: [3.5, 3.6, -1.5708]
  - id: 2
    emotion: neutral
    emotion_known: true
    age: elderly
    behaviour: waypoints
    start: [7.0, 5.3, -1.5708]
    waypoints: [[7.0, 0.7]]
    speed: 0.5
    start_delay: 4.0
expect:
  reached_goal: "true"
  max_collisions: "0"
  max_sii_below: "0.54"
