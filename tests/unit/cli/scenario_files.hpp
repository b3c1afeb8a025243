#pragma once
// Small scenario files for the command-line tests: a 6 m x 4 m room the robot crosses in a few simulated
// seconds, with optional extra YAML (people, expectations, overrides) and a chosen name.
#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace emonav::test {

/// Writes `dir`/`file` with a room scenario named `name`; `extra` is appended at the top level.
inline std::filesystem::path write_room_scenario(const std::filesystem::path& dir, const std::string& file,
                                                 const std::string& name, const std::string& extra = "") {
    const std::filesystem::path p = dir / file;
    write_text(p, "name: " + name +
                      "\n"
                      "duration: 20\n"
                      "world:\n"
                      "  bounds: [0, 0, 6, 4]\n"
                      "robot:\n"
                      "  start: [1.0, 2.0, 0]\n"
                      "  goal: [5.0, 2.0]\n" +
                      extra);
    return p;
}

/// The cheapest loop (noisy ground-truth people, carrot follower): the CLI tests check the command, not
/// the navigation.
inline const char* kFastLoop = "--people-source ground_truth --local-planner follower";

}  // namespace emonav::test
