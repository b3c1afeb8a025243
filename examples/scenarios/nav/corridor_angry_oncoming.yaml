# A 4 m wide, 14 m long corridor; a known angry adult walks towards the robot along the corridor's
# centre line at 1.0 m/s under social forces. The angry zone (1.5 m) and the robot fit side by side only
# when both keep to their side early.
# Expected: goal reached, no contact, the closest approach at least the angry zone.
name: corridor_angry_oncoming
description: "4 m corridor, a known angry walker comes towards the robot at 1.0 m/s"
seed: 7
duration: 80
world:
  bounds: [0, 0, 14, 4]
  walls: true
robot:
  start: [1.0, 2.0, 0.0]
  goal: [13.0, 2.0, 0.0]
laser: dense
people:
  - id: 1
    emotion: angry
    emotion_known: true
    age: adult
    behaviour: social_force
    start: [13.0, 2.0, 3.14159265]
    waypoints: [[1.0, 2.0]]
    speed: 1.0
expect:
  reached_goal: "true"
  max_collisions: "0"
  min_center_distance_above: "1.5"
