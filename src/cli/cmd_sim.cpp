// emonav sim: run scenarios in the Box2D world; optionally record labelled scans for leg-detector training.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include <unistd.h>

#include <fstream>

#include "emonav/sim.hpp"

namespace emonav::cli {

namespace {

struct SimOptions {
    std::vector<std::string> scenarios;
    std::string record_scans;
    std::string out_dir = "out";
    bool json = false;
    std::string people_source{sim::to_string(sim::RunnerParams{}.people_source)};
    std::string leg_model;
    std::string local_planner{sim::to_string(sim::RunnerParams{}.local_planner)};
    bool train_model = false;
};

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
    cmd->add_option("--people-source", opts->people_source,
                    "Where the robot's people come from: detector (default: leg detector + tracker on the scan) or "
                    "ground_truth (noisy, within the laser's view)");
    cmd->add_option("--local-planner", opts->local_planner, "Local controller: dwa (default) or follower");
    cmd->add_option("--leg-model", opts->leg_model,
                    "Forest file for the detector (default: the shipped models/legs_default.forest, or $EMONAV_LEG_MODEL)");
    cmd->add_flag("--train-model", opts->train_model,
                  "Train the detector's forest on the given scenarios' own labelled scans instead of loading a model");
    cmd->callback([opts, &exit_code]() {
        std::vector<sim::Scenario> scenarios;
        for (const auto& path : opts->scenarios) scenarios.push_back(sim::load_scenario(path));
        if (!opts->record_scans.empty()) {
            sim::ScanCsvWriter writer(opts->record_scans);
            for (const auto& sc : scenarios) {
                long scan_id = 0;
                const std::string file = std::filesystem::path(sc.source).filename().string();
                const long n = sim::record_labelled_scans(sc, [&](double t, const core::LaserScan& scan, const sim::BeamLabels& labels) {
                    writer.write("emonav_sim", file.empty() ? sc.name : file, "/scan", scan_id++, t, scan, labels);
                });
                std::cerr << sc.name << ": " << n << " scans\n";
            }
            exit_code = 0;
            return;
        }
        if (opts->train_model && !opts->leg_model.empty())
            throw Error("--train-model and --leg-model " + opts->leg_model + " exclude each other");
        sim::RunnerParams rp;
        rp.people_source = sim::parse_people_source(opts->people_source, "--people-source");
        rp.leg_model = opts->leg_model;
        rp.local_planner = sim::parse_local_planner(opts->local_planner, "--local-planner");
        if (opts->train_model && rp.people_source != sim::PeopleSource::detector)
            throw Error("--train-model needs --people-source detector, not " + opts->people_source);
        // --train-model: a forest trained here on these scenarios' own labelled scans (robot driving straight
        // at its goal, not the navigation run); otherwise the given or the shipped model.
        sim::Runner runner = rp.people_source == sim::PeopleSource::detector && opts->train_model
                                 ? sim::Runner(rp, sim::train_leg_forest(scenarios))
                                 : sim::Runner(rp);
        const bool tty = isatty(STDERR_FILENO) != 0;
        std::vector<sim::RunResult> results;
        for (const auto& sc : scenarios) {
            auto progress = [&](double f) {
                if (!tty) return;
                const int width = 30, filled = static_cast<int>(f * width);
                std::cerr << "\r" << sc.name << " [" << std::string(static_cast<std::size_t>(filled), '#')
                          << std::string(static_cast<std::size_t>(width - filled), ' ') << "] "
                          << static_cast<int>(100 * f) << "%" << std::flush;
            };
            results.push_back(runner.run(sc, progress));
            if (tty) std::cerr << "\n";
            sim::write_episode_outputs(results.back(), (std::filesystem::path(opts->out_dir) / sc.name).string());
        }
        const std::string summary = sim::summary_markdown(results);
        {
            std::filesystem::create_directories(opts->out_dir);
            const auto path = std::filesystem::path(opts->out_dir) / "summary.md";
            std::ofstream f(path);
            if (!f) throw Error(path.string() + ": cannot write");
            f << "# emonav sim summary\n\npeople source: " << sim::to_string(rp.people_source) << "\n";
            if (rp.people_source == sim::PeopleSource::detector) f << "leg model: " << runner.params().leg_model << "\n";
            f << "\n" << summary;
        }
        sim::write_episode_index(results, opts->out_dir, "emonav sim",
                                 "people source: " + std::string(sim::to_string(rp.people_source)) +
                                     ", local planner: " + std::string(sim::to_string(rp.local_planner)));
        if (opts->json) {
            std::cout << "[";
            for (std::size_t i = 0; i < results.size(); ++i) std::cout << (i ? ",\n" : "\n") << sim::metrics_json(results[i]);
            std::cout << "\n]\n";
        }
        exit_code = 0;
    });
}

}  // namespace emonav::cli
