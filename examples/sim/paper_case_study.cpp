// Runs the paper's angry-person case study twice, with the emotion known and unknown, and prints what
// the metrics judge: with the emotion unknown the robot plans with the neutral zone and enters the
// angry person's true 1.5 m zone (SII above 0.14). Writes the figures under ./paper_case_study/.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <emonav/sim.hpp>

int main() try {
    using namespace emonav;
    // The source tree: $EMONAV_SOURCE_DIR when set (ctest sets it), else the tree this was built from.
    const char* src = std::getenv("EMONAV_SOURCE_DIR");
    const std::string root = std::string(src ? src : EMONAV_EXAMPLE_SOURCE_DIR) + "/examples/scenarios/paper/";
    sim::Runner runner;  // the whole pipeline: leg detector + tracker on the scan, both costmaps, Dijkstra, DWA
    for (const char* name : {"angry_known", "angry_unknown"}) {
        const sim::Scenario sc = sim::load_scenario(root + name + ".yaml");
        const sim::RunResult r = runner.run(sc);
        sim::write_episode_outputs(r, std::string("paper_case_study/") + name);
        std::printf("%-14s goal %-3s path %.2f m  min distance %.2f m  max SII %.3f (threshold 0.14)  %.0fx real time\n",
                    name, r.reached_goal ? "yes" : "no", r.metrics.path_length_m, r.metrics.min_center_distance_m,
                    r.metrics.max_sii_true, r.real_time_factor);
    }
    return 0;
} catch (const emonav::Error& e) {
    std::fprintf(stderr, "paper_case_study: %s\n", e.what());
    return 1;
}
