// Real-time factor of the whole closed loop (laser, people source, costmaps, Dijkstra, controller,
// physics, metrics) per scenario on one core, and the cost of one dense laser scan.
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "emonav/sim.hpp"
#include "harness.hpp"

int main(int argc, char** argv) {
    using namespace emonav;
    const bench::Options opt = bench::parse_options(argc, argv);
    const std::string root = std::string(EMONAV_SOURCE_DIR) + "/examples/scenarios/";
    std::vector<std::string> names = {"paper/happy_known", "paper/happy_unknown", "paper/angry_known",
                                      "paper/angry_unknown", "paper/neutral", "corridor_oncoming", "crossing",
                                      "group_of_three", "child_and_elderly", "cluttered_room"};
    if (opt.smoke) names.resize(2);
    const int repeats = opt.smoke ? 1 : 5;
    // The detector's forest: trained on the wider scenarios' labelled scans (20 trees).
    std::vector<sim::Scenario> training;
    for (const char* n : {"corridor_oncoming", "crossing", "group_of_three", "child_and_elderly", "cluttered_room"})
        training.push_back(sim::load_scenario(root + n + ".yaml"));
    const perception::RandomForest forest = sim::train_leg_forest(opt.smoke ? std::vector<sim::Scenario>{training[2]} : training, 20);
    for (const bool detector : {false, true}) {
        for (const auto& n : names) {
            const sim::Scenario sc = sim::load_scenario(root + n + ".yaml");
            sim::Runner runner = detector ? sim::Runner({}, forest) : sim::Runner();
            double sim_time = 0.0;
            double cpu_total = 0.0;
            int runs = 0;
            const double ns = bench::median_ns(
                [&] {
                    const std::clock_t c0 = std::clock();
                    sim_time = runner.run(sc).sim_time_s;
                    cpu_total += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
                    ++runs;
                },
                repeats, opt.smoke ? 0 : 1);
            // rtf: simulated / median wall time; rtf_cpu: simulated / mean process CPU time (robust to a
            // machine shared with other jobs).
            char extra[160];
            std::snprintf(extra, sizeof extra, "sim_s=%.1f rtf=%.0f rtf_cpu=%.0f", sim_time, sim_time / (ns * 1e-9),
                          sim_time / (cpu_total / runs));
            std::string id = std::string(detector ? "sim_loop_detector_" : "sim_loop_truth_") + n;
            for (char& c : id)
                if (c == '/') c = '_';
            bench::report(id, ns, "", 0.0, extra);
        }
    }
    for (const char* preset : {"dense", "pepper"}) {
        sim::Scenario sc = sim::load_scenario(root + "cluttered_room.yaml");
        sc.laser = sim::LaserParams::from_preset(preset);
        sim::World world(sc);
        core::LaserScan scan;
        sim::BeamLabels labels;
        const double ns = bench::median_ns([&] { world.laser_scan(scan, &labels); }, opt.smoke ? 3 : 201);
        bench::report(std::string("sim_laser_scan_") + preset, ns, "", 0.0, "beams=" + std::to_string(scan.size()));
    }
    return 0;
}
