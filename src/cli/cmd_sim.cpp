// emonav sim: run scenarios in the Box2D world; optionally record labelled scans for leg-detector training.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "emonav/sim.hpp"

namespace emonav::cli {

namespace {

struct SimOptions {
    std::vector<std::string> scenarios;
    std::string record_scans;
    std::string out_dir = "out";
    bool json = false;
};

// Drives straight at the goal and records every scan; returns the number of rows written.
long record_scenario(const sim::Scenario& sc, sim::ScanCsvWriter& writer) {
    sim::World world(sc);
    core::LaserScan scan;
    sim::BeamLabels labels;
    long scan_id = 0;
    const std::string file = std::filesystem::path(sc.source).filename().string();
    const long ticks = static_cast<long>(std::ceil(sc.duration * sc.control_rate - 1e-9));
    for (long k = 0; k <= ticks; ++k) {
        if (world.scan_due()) {
            world.laser_scan(scan, &labels);
            writer.write("emonav_sim", file.empty() ? sc.name : file, "/scan", scan_id++, world.time(), scan, labels);
        }
        if (k == ticks) break;
        const core::Pose2 pose = world.robot_pose();
        if ((pose.position - sc.goal.position).norm() <= sc.goal_tolerance) break;
        world.step(sim::straight_to_goal(pose, sc.goal.position, 0.4, sc.goal_tolerance));
    }
    return scan_id;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<SimOptions>();
    CLI::App* cmd = app.add_subcommand("sim", "Run scenarios in the simulated world of Pepper among people");
    cmd->add_option("scenarios", opts->scenarios, "Scenario YAML files")->required()->check(CLI::ExistingFile);
    cmd->add_option("--record-scans", opts->record_scans,
                    "Write every scan, labelled per beam (1 leg, 0 other), to this CSV (the shared scans format); "
                    "the robot drives straight at its goal");
    cmd->add_option("--out", opts->out_dir, "Output folder for metrics, trajectories and figures");
    cmd->add_flag("--json", opts->json, "Print a JSON array of the metrics objects");
    cmd->callback([opts, &exit_code]() {
        std::vector<sim::Scenario> scenarios;
        for (const auto& path : opts->scenarios) scenarios.push_back(sim::load_scenario(path));
        if (!opts->record_scans.empty()) {
            sim::ScanCsvWriter writer(opts->record_scans);
            for (const auto& sc : scenarios) {
                const long n = record_scenario(sc, writer);
                std::cerr << sc.name << ": " << n << " scans\n";
            }
            exit_code = 0;
            return;
        }
        std::cerr << "emonav sim: the closed loop is not available in this build; use --record-scans\n";
        exit_code = 2;
    });
}

}  // namespace emonav::cli
