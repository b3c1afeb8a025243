# Three neutral adults stand talking in an F-formation right on the robot's straight line.
# Expected: the robot goes around the group (never between them), no contact, goal reached.
name: group_of_three
description: "a standing group of three on the robot's line"
seed: 4
duration: 60
world:
  bounds: [0, 0, 10, 7]
  walls: true
robot:
  start: [1.0, 3.5, 0.0]
  goal: [9.0, 3.5, 0.0]
laser: dense
people:
  - {id: 1, emotion: neutral, emotion_known: true, age: adult, behaviour: standing, start: [4.6, 3.3, 0.52]}
  - {id: 2, emotion: neutral, emotion_known: true, age: adult, behaviour: standing, start: [5.4, 3.3, 2.62]}
  - {id: 3, emotion: neutral, emotion_known: true, age: adult, behaviour: standing, start: [5.0, 4.0, -1.5708]}
expect:
  reached_goal: "true"
  max_collisions: "0"
  max_sii_below: "0.54"
