# A 3.0 m wide, 12 m long corridor; a neutral adult walks towards the robot under social forces.
# Expected: both pass each other without contact and the robot reaches the far end. The corridor is
# narrow for the walker's 1.0 m neutral zone plus the robot: the robot keeps to one side (centre
# distance > 0.6 m, no contact); a short comfort violation is possible.
name: corridor_oncoming
description: "corridor, oncoming social-force walker"
seed: 2
duration: 80
world:
  bounds: [0, 0, 12, 3.0]
  walls: true
robot:
  start: [1.0, 1.5, 0.0]
  goal: [11.0, 1.5, 0.0]
laser: dense
people:
  - id: 1
    emotion: neutral
    emotion_known: true
    age: adult
    behaviour: social_force
    start: [11.0, 1.6, 3.14159265]
    waypoints: [[1.0, 1.6]]
    speed: 1.0
expect:
  reached_goal: "true"
  max_collisions: "0"
  min_center_distance_above: "0.6"
