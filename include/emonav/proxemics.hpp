#pragma once
/// \file
/// Umbrella header of emonav::proxemics.
#include "emonav/proxemics/config.hpp"
#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/proxemics/person.hpp"
#include "emonav/proxemics/policy.hpp"
