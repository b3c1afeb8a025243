#pragma once
/// \file
/// Where the shipped leg-detector model (models/legs_default.forest) is found at run time. Compiled: link
/// emonav::io.

#include <string>
#include <vector>

namespace emonav::perception {

/// The places default_leg_model_path() looks, in order: the file named by the environment variable
/// EMONAV_LEG_MODEL (when set and non-empty; then nothing else), the copy installed beside the running
/// program (<program dir>/../share/emonav/models/legs_default.forest, so that a relocated install finds
/// its own), the installed copy of the prefix the library was configured for
/// (<datadir>/emonav/models/legs_default.forest) and the source tree's models/legs_default.forest (for
/// builds used in place).
std::vector<std::string> default_leg_model_candidates();

/// The first candidate of default_leg_model_candidates() that is a readable file. Throws emonav::Error
/// listing every place it looked when none is (EMONAV_LEG_MODEL set to a missing file is an error too,
/// rather than a silent fall-back). Thread-safe (reads the environment only).
std::string default_leg_model_path();

}  // namespace emonav::perception
