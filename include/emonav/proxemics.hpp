#pragma once
/// \file
/// Umbrella header of emonav::proxemics.
#include "emonav/proxemics/person.hpp"
