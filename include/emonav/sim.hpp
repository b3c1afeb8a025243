#pragma once
/// \file
/// Umbrella header of emonav::sim.
