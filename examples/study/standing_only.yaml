# The paper's setting only: standing people (one beside the line, a group, a person among furniture), the
# robot either knowing the emotion or not. No walkers, no noisy recogniser.
version: 1
episodes: 300
accuracies: [1.0]
families:
  passing_standing:
  group:
  cluttered_room:
