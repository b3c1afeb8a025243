# The replay page's browser test: a standing angry person whose emotion the robot does not know (it plans
# with the neutral zone, so it enters the true one: zone-entry events), a happy walker crossing the
# robot's line (velocity, moving zones), a table with chairs and a box (outlines).
name: replay_scene
description: "replay test: unknown angry person, crossing walker, furniture"
seed: 4
duration: 40
world:
  bounds: [0, 0, 10, 6]
  walls: true
  obstacles:
    - box: {center: [8.5, 5.5], size: [1.6, 0.6]}
  furniture:
    - {type: table, center: [2.6, 4.6], size: [1.2, 0.8]}
    - {type: chair, center: [2.1, 3.8]}
    - {type: chair, center: [3.1, 3.8]}
robot:
  start: [1.0, 2.5, 0.0]
  goal: [9.0, 2.5, 0.0]
laser: dense
people:
  - id: 1
    emotion: angry
    emotion_known: false
    age: adult
    behaviour: standing
    start: [4.2, 3.0, 3.14159265]
  - id: 2
    emotion: happy
    emotion_known: true
    age: child
    behaviour: social_force
    start: [6.8, 0.6, 1.5707963]
    waypoints: [[6.8, 5.4]]
    speed: 0.8
    start_delay: 3.0
