# A 10 x 8 m hall; a neutral adult walks across the robot's straight line at 0.8 m/s, ignoring the robot
# (waypoints), starting after 4 s. It reaches the line y = 4 at t = 8.0 s; the robot, at full speed, reaches
# the crossing point x = 5.5 at about t = 8.7 s.
# Expected: no contact the robot causes, goal reached.
name: crossing_adult_d4
description: "a neutral adult crosses the robot's line at 0.8 m/s after 4 s"
seed: 5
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
    emotion: neutral
    emotion_known: true
    age: adult
    behaviour: waypoints
    start: [5.5, 0.8, 1.5707963]
    waypoints: [[5.5, 7.6]]
    speed: 0.8
    start_delay: 4
expect:
  reached_goal: "true"
  max_robot_caused_contacts: "0"
