// emonav::core_compiled: emonav/proxemics/impl/ compiled once (EMONAV_COMPILED, see emonav/core/inline.hpp).
#include "emonav/proxemics/impl/emotion_source.hpp"
