# Two rooms joined by a 1.2 m doorway in a partition wall at x = 5; a known angry adult stands 1 m from the
# doorway's centre on the robot's side. The 1.5 m angry zone fills the doorway: the only way through
# passes about 1.2 m from the person, so the robot must shrink the zone it keeps, deliberately and
# briefly (the recovery ladder), or never arrive.
# Expected: goal reached within 60 s, no contact.
name: doorway_angry
description: "a known angry person stands beside a 1.2 m doorway"
seed: 11
duration: 120
world:
  bounds: [0, 0, 10, 6]
  walls: true
  obstacles:
    - box: {center: [5.0, 1.2], size: [0.1, 2.4]}
    - box: {center: [5.0, 4.8], size: [0.1, 2.4]}
robot:
  start: [1.5, 3.0, 0.0]
  goal: [8.5, 3.0, 0.0]
laser: dense
people:
  - id: 1
    emotion: angry
    emotion_known: true
    age: adult
    behaviour: standing
    start: [4.4, 3.8, -0.9]
expect:
  reached_goal: "true"
  max_collisions: "0"
  max_time_to_goal_s: "60"
