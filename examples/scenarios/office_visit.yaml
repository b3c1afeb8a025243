# The example office map (map_server YAML + PGM, 12 x 8 m): Pepper crosses the left room, passes a
# standing happy person, goes through the door in the partition wall at x = 8 m and meets a neutral
# walker in the right room. Every occupied map cell row-run becomes a static box. Expected: goal reached,
# no contact.
name: office_visit
description: "map_server office map, a door, a standing and a walking person"
seed: 7
duration: 90
world:
  map: ../maps/office.yaml
robot:
  start: [1.5, 4.0, 0.0]
  goal: [10.5, 3.0, 0.0]
laser: dense
people:
  - id: 1
    emotion: happy
    emotion_known: true
    age: adult
    behaviour: standing
    start: [5.0, 4.6, -1.5708]
  - id: 2
    emotion: neutral
    emotion_known: false
    age: adult
    behaviour: social_force
    start: [11.0, 6.5, 3.14159]
    waypoints: [[9.0, 1.5]]
    speed: 0.8
    start_delay: 5.0
expect:
  reached_goal: "true"
  max_collisions: "0"
