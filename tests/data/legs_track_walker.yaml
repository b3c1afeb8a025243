# `emonav legs track` tests (tests/unit/cli/test_cli_legs_track.cpp, tests/unit/bag/test_bag_scans.cpp):
# a short recording (`emonav sim --record-scans`) of one adult walking across 2.5 m in front of the robot.
name: legs_track_walker
seed: 5
duration: 6
world:
  bounds: [0, 0, 8, 6]
  walls: true
robot:
  start: [1.0, 3.0, 0.0]
  goal: [7.0, 3.0, 0.0]
laser: dense
people:
  - id: 1
    age: adult
    behaviour: social_force
    start: [3.5, 1.0, 1.5707963]
    waypoints: [[3.5, 5.0]]
    speed: 0.8
