# A 12 x 8 m hall; a group of three neutral adults walks together across the robot's line at 0.9 m/s
# (social forces), a fourth walks the other way; the robot crosses the hall.
# Expected: goal reached, no contact the robot causes.
name: group_of_walkers
description: "a group of three walkers and a counter-walker cross the robot's line"
seed: 13
duration: 80
world:
  bounds: [0, 0, 12, 8]
  walls: true
robot:
  start: [1.0, 4.0, 0.0]
  goal: [11.0, 4.0, 0.0]
laser: dense
people:
  - {id: 1, emotion: neutral, behaviour: social_force, start: [6.0, 0.8, 1.5707963], waypoints: [[6.0, 7.4]], speed: 0.9, start_delay: 3.0}
  - {id: 2, emotion: happy, behaviour: social_force, start: [6.6, 0.6, 1.5707963], waypoints: [[6.6, 7.2]], speed: 0.9, start_delay: 3.0}
  - {id: 3, emotion: angry, behaviour: social_force, start: [6.3, 1.4, 1.5707963], waypoints: [[6.3, 7.6]], speed: 0.9, start_delay: 3.0}
  - {id: 4, emotion: neutral, behaviour: social_force, start: [8.0, 7.4, -1.5707963], waypoints: [[8.0, 0.6]], speed: 1.1, start_delay: 1.0}
expect:
  reached_goal: "true"
  max_robot_caused_contacts: "0"
