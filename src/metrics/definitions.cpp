// emonav::core_compiled: emonav/metrics/impl/ compiled once (EMONAV_COMPILED, see emonav/core/inline.hpp).
#include "emonav/metrics/impl/social_indices.hpp"
#include "emonav/metrics/impl/statistics.hpp"
