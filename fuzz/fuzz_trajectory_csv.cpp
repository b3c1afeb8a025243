// Fuzz target: the trajectory CSV reader and the offline evaluation of what it accepts.
// Only emonav::Error may come out.
#include <cstdint>
#include <sstream>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/metrics/trajectory_csv.hpp"

namespace em = emonav::metrics;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    em::Trajectory trajectory;
    try {
        trajectory = em::parse_trajectory_csv(in, "fuzz.csv");
    } catch (const emonav::Error&) {
        return 0;
    }
    for (std::size_t i = 1; i < trajectory.steps.size(); ++i)
        if (!(trajectory.steps[i].t > trajectory.steps[i - 1].t)) __builtin_trap();
    try {
        (void)em::evaluate_trajectory(trajectory, em::EpisodeParams{});
    } catch (const emonav::Error&) {
    }
    // What was read writes back and reads again to the same steps.
    std::stringstream round;
    em::write_trajectory_csv(round, trajectory);
    const em::Trajectory again = em::parse_trajectory_csv(round, "round-trip");
    if (again.steps.size() != trajectory.steps.size()) __builtin_trap();
    return 0;
}
