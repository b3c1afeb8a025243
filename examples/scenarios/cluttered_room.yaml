# A 10 x 8 m room with a cabinet, two tables and six chairs (their thin legs are what a leg detector must
# reject) and one angry person standing between the furniture. Expected: no contact, goal reached.
name: cluttered_room
description: "furniture (tables, chairs) and one standing person"
seed: 6
duration: 90
world:
  bounds: [0, 0, 10, 8]
  walls: true
  obstacles:
    - box: {center: [5.0, 7.6], size: [2.0, 0.6]}
    - polygon: [[8.2, 0.0], [10.0, 0.0], [10.0, 1.6]]
  furniture:
    - {type: table, center: [3.5, 2.2], size: [1.2, 0.8]}
    - {type: chair, center: [3.0, 1.4]}
    - {type: chair, center: [4.0, 1.4]}
    - {type: chair, center: [3.5, 3.0], yaw: 3.14159}
    - {type: table, center: [6.5, 5.5], size: [1.6, 0.8], yaw: 0.3}
    - {type: chair, center: [6.0, 4.6]}
    - {type: chair, center: [7.2, 4.8]}
    - {type: chair, center: [6.9, 6.5], yaw: 3.14159}
robot:
  start: [1.0, 1.0, 0.0]
  goal: [9.0, 7.0, 1.5708]
laser: dense
people:
  - id: 1
    emotion: angry
    emotion_known: true
    age: adult
    behaviour: standing
    start: [5.2, 3.6, 3.14159]
expect:
  reached_goal: "true"
  max_collisions: "0"
