# One person with the emotion the robot plans with, close to people_msgs/Person (name, position, velocity,
# reliability) plus the emotion, its confidence and the age group. Positions and velocities are in the
# frame of the enclosing EmotionPeople header (REP-105: usually map).
string name                 # a stable id: "person_<id>" (the number after the last '_' is the track id)
geometry_msgs/Point position  # [m] body centre (z ignored)
geometry_msgs/Point velocity  # [m/s] (z ignored)
float64 reliability         # [0, 1] track confidence
string emotion              # "happy" | "neutral" | "angry" | "unknown"
float64 emotion_confidence  # [0, 1] the recogniser's confidence in `emotion`
string age_group            # "child" | "adult" | "elderly"
