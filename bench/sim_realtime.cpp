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
    std::vector<std::string> names = {
        "paper/happy_known", "paper/happy_unknown", "paper/angry_known", "paper/angry_unknown",
        "paper/neutral",     "corridor_oncoming",   "crossing",          "group_of_three",
        "child_and_elderly", "cluttered_room"};
    if (opt.smoke) names.resize(2);
    const int repeats = opt.smoke ? 1 : 5;
    // Three loops: the default whole pipeline (shipped 100-tree leg model + tracker, DWA); ground-truth
    // people with DWA; ground-truth people with the carrot follower (the cheapest loop).
    struct Loop {
        const char* id;
        sim::PeopleSource people;
        sim::LocalPlanner planner;
    };
    const Loop loops[] = {{"sim_loop_", sim::PeopleSource::detector, sim::LocalPlanner::dwa},
                          {"sim_loop_truth_dwa_", sim::PeopleSource::ground_truth, sim::LocalPlanner::dwa},
                          {"sim_loop_truth_follower_", sim::PeopleSource::ground_truth, sim::LocalPlanner::follower}};
    for (const Loop& loop : loops) {
        sim::RunnerParams params;
        params.people_source = loop.people;
        params.navigator.local_controller = loop.planner;
        sim::Runner runner(params);
        for (const auto& n : names) {
            const sim::Scenario sc = sim::load_scenario(root + n + ".yaml");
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
            std::string id = std::string(loop.id) + n;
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
