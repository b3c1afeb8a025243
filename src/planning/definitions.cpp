// emonav::core_compiled: emonav/planning/impl/ compiled once (EMONAV_COMPILED, see emonav/core/inline.hpp).
#include "emonav/planning/impl/dijkstra_path.hpp"
#include "emonav/planning/impl/dijkstra_planner.hpp"
#include "emonav/planning/impl/dwa_fields.hpp"
#include "emonav/planning/impl/dwa_grids.hpp"
#include "emonav/planning/impl/dwa_params.hpp"
#include "emonav/planning/impl/dwa_planner.hpp"
#include "emonav/planning/impl/dwa_rollout.hpp"
#include "emonav/planning/impl/dwa_sampling.hpp"
