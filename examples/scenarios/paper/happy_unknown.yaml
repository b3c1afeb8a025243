# The paper's case study "happy_unknown": Pepper crosses a 8 x 5 m room from (1, 2) to (6.5, 2) and passes a
# standing happy person at (3.75, 2.5), 0.5 m off the straight line (see docs/scenarios.md).
# emotion_known: false means the robot plans with the neutral zone (emotion unknown).
name: happy_unknown
description: "paper case study: a standing happy person, emotion unknown"
seed: 1
duration: 60
world:
  bounds: [0, 0, 8, 5]
  walls: true
robot:
  start: [1.0, 2.0, 0.0]
  goal: [6.5, 2.0, 0.0]
  goal_tolerance: 0.25
laser: dense
people:
  - id: 1
    emotion: happy
    emotion_known: false
    age: adult
    behaviour: standing
    start: [3.75, 2.5, 3.14159265]
expect:
  reached_goal: "true"
  max_collisions: "0"
