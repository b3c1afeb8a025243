# The default study on the paper's whole pipeline: the shipped leg model + tracker instead of ground-truth
# people, and DWA instead of the carrot follower. About 2-3x slower per episode (docs/performance.md, Study).
version: 1
people_source: detector
local_planner: dwa
