# The built-in default study of `emonav study` written out (tests check that this file and the built-in
# defaults agree). Every key but version is optional; docs/study.md describes each one.
version: 1                   # the study file format (required)
episodes: 200
seed: 1
duration: 40                 # [s] episode time limit
map_resolution: 0.05         # [m] planner grid
laser: dense                 # dense | pepper
people_source: ground_truth  # ground_truth (noisy, within the laser's view) | detector (shipped leg model)
local_planner: follower      # follower | dwa
# leg_model: ../../models/legs_default.forest   # for people_source detector (default: the shipped model)
bootstrap_resamples: 2000
accuracies: [1.0, 0.85, 0.6] # 1.0 = aware; each value below 1 adds a noisy-recogniser condition; blind always runs
emotions: [happy, neutral, angry]
ages: {child: 0.2, adult: 0.6, elderly: 0.2}
walker_speed: [0.6, 1.3]     # [m/s] drawn per episode, scaled by the age group's default speed
laser_noise: [0.005, 0.02]   # [m] laser range noise std, drawn per episode
families:
  passing_standing:
    weight: 1
    length: [8, 12]           # [m] start-to-goal distance
    width: [4, 6]             # [m] room width
    person_distance: [3.5, 6] # [m] from the start along the line
    lateral_offset: [0.2, 0.9]  # [m] off the line, random side
  corridor_oncoming:
    weight: 1
    length: [8, 12]
    width: [2.6, 3.4]
    lateral_offset: [0.0, 0.3]  # walker's offset from the centre line
  crossing:
    weight: 1
    length: [8, 12]
    width: [6, 8]
    person_distance: [3.5, 6]   # crossing point
    timing_jitter: [-2, 2]      # [s] walker's arrival at the crossing point relative to the robot's
  group:
    weight: 1
    length: [8, 12]
    width: [5, 7]
    person_distance: [4, 6]
    lateral_offset: [0.3, 1.5]  # group centre
    group_size: [2, 4]
    group_radius: [0.45, 0.65]
  cluttered_room:
    weight: 1
    length: [8, 12]
    width: [6, 8]
    person_distance: [3.5, 6]
    lateral_offset: [0.2, 0.9]
    furniture: [3, 6]           # tables and chairs
