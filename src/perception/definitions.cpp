// emonav::core_compiled: emonav/perception/impl/ compiled once (EMONAV_COMPILED, see emonav/core/inline.hpp).
#include "emonav/perception/impl/leg_detector.hpp"
#include "emonav/perception/impl/leg_features.hpp"
#include "emonav/perception/impl/people_tracker.hpp"
#include "emonav/perception/impl/random_forest.hpp"
#include "emonav/perception/impl/segmentation.hpp"
