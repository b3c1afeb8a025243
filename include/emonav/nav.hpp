#pragma once
/// \file
/// Umbrella header of emonav::nav: the navigation loop as one library object.
#include "emonav/nav/manners.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/nav/recovery_ladder.hpp"
#include "emonav/nav/safety_check.hpp"
#include "emonav/nav/social_navigator.hpp"
#include "emonav/nav/walker_lanes.hpp"
