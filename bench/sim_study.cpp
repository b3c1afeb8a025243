// Throughput of the randomized study (episode-conditions per second) for the four loops: ground-truth
// people or the leg detector, carrot follower or DWA. The target: 10,000 episode-conditions in under
// 10 minutes on 2 cores (about 17 per second).
#include <cstdio>
#include <ctime>
#include <string>
#include <thread>

#include "emonav/sim.hpp"
#include "emonav_harness/study_runner.hpp"
#include "harness.hpp"

int main(int argc, char** argv) {
    using namespace emonav;
    const bench::Options opt = bench::parse_options(argc, argv);
    struct Loop {
        const char* id;
        sim::PeopleSource people;
        sim::LocalPlanner planner;
    };
    const Loop loops[] = {{"sim_study_truth_follower", sim::PeopleSource::ground_truth, sim::LocalPlanner::follower},
                          {"sim_study_detector_follower", sim::PeopleSource::detector, sim::LocalPlanner::follower},
                          {"sim_study_truth_dwa", sim::PeopleSource::ground_truth, sim::LocalPlanner::dwa},
                          {"sim_study_detector_dwa", sim::PeopleSource::detector, sim::LocalPlanner::dwa}};
    const int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (const Loop& loop : loops) {
        sim::StudyConfig config;  // the built-in study's families and 4 conditions
        config.people_source = loop.people;
        config.local_planner = loop.planner;
        config.episodes = opt.smoke ? 1 : 15;
        if (opt.smoke) config.accuracies = {1.0};
        sim::StudyRunOptions run;
        run.jobs = jobs;
        const std::size_t items = static_cast<std::size_t>(config.episodes) * config.conditions().size();
        double cpu_total = 0.0;
        int runs = 0;
        const double ns = bench::median_ns(
            [&] {
                const std::clock_t c0 = std::clock();
                bench::do_not_optimize(sim::run_study(config, run).size());
                cpu_total += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
                ++runs;
            },
            opt.smoke ? 1 : 3, 0);
        // per_s: items / median wall time with `jobs` threads; cpu_ms: mean process CPU time per item
        // (robust to a machine shared with other jobs); per_s_2cores: 2000 / cpu_ms, the throughput on two
        // otherwise idle cores; min_10k: minutes for 10,000 items at that rate.
        const double cpu_ms = 1e3 * cpu_total / runs / static_cast<double>(items);
        char extra[200];
        std::snprintf(extra, sizeof extra, "items=%zu jobs=%d per_s=%.1f cpu_ms=%.1f per_s_2cores=%.1f min_10k=%.1f",
                      items, jobs, static_cast<double>(items) / (ns * 1e-9), cpu_ms, 2000.0 / cpu_ms,
                      10000.0 / (2000.0 / cpu_ms) / 60.0);
        bench::report(loop.id, ns / static_cast<double>(items), "", 0.0, extra);
    }
    return 0;
}
