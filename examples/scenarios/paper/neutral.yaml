# The paper's case study "neutral": Pepper crosses a 8 x 5 m room from (1, 2) to (6.5, 2) and passes a
# standing neutral person at (3.75, 2.5), 0.5 m off the straight line (see docs/scenarios.md).
# emotion_known: true means the robot plans with the person's true zone.
name: neutral
description: "paper case study: a standing neutral person, emotion known"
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
    emotion: neutral
    emotion_known: true
    age: adult
    behaviour: standing
    start: [3.75, 2.5, 3.14159265]
expect:
  reached_goal: "true"
  max_collisions: "0"
  max_sii_below: "0.14"
