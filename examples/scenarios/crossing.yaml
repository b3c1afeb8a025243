# A 10 x 8 m hall; a happy adult crosses the robot's line from right to left at 1.0 m/s.
# Expected: no contact, goal reached.
name: crossing
description: "a walker crosses the robot's path"
seed: 3
duration: 60
world:
  bounds: [0, 0, 10, 8]
  walls: true
robot:
  start: [1.0, 4.0, 0.0]
  goal: [9.0, 4.0, 0.0]
laser: dense
people:
  - id: 1
    emotion: happy
    emotion_known: true
    age: adult
    behaviour: social_force
    start: [5.5, 0.8, 1.5707963]
    waypoints: [[5.5, 7.2]]
    speed: 1.0
    start_delay: 2.0
expect:
  reached_goal: "true"
  max_collisions: "0"
  min_center_distance_above: "0.6"
