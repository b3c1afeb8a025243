// emonav sim: run scenarios in the Box2D world; optionally record labelled scans for leg-detector training.
//
// Everything that can be checked is checked before the first episode runs: every scenario file (keys,
// values, bodies overlapping at t = 0, the expect: block), scenario names that would share an output
// folder, every scenario's overrides and memory estimate, and the output folder or scans file.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "emonav/report/output_folder.hpp"
#include "emonav/sim.hpp"
#include "emonav_harness/expectations.hpp"
#include "emonav_harness/leg_training.hpp"
#include "emonav_harness/outputs.hpp"
#include "emonav_harness/scan_recording.hpp"
#include "exit_codes.hpp"
#include "progress.hpp"

namespace emonav::cli {

namespace {

struct SimOptions {
    std::vector<std::string> scenarios;
    std::string record_scans;
    std::string record_truth;
    std::string record_odom;
    std::string out_dir = "out";
    bool json = false;
    std::string people_source{sim::to_string(sim::RunnerParams{}.people_source)};
    std::string leg_model;
    std::string local_planner{nav::to_string(sim::RunnerParams{}.navigator.local_controller)};
    bool train_model = false;
    bool no_expect = false;
    double memory_limit_mib = sim::RunnerParams{}.memory_limit_mib;
};

/// Two scenarios with the same name would write the same folder: refused, naming both files.
void require_unique_names(const std::vector<sim::Scenario>& scenarios) {
    std::map<std::string, std::string> file_of;
    for (const auto& sc : scenarios) {
        const auto [it, fresh] = file_of.emplace(sc.name, sc.source);
        if (!fresh)
            throw field_error(
                sc.source, "name", sc.name,
                "is also the name of " + it->second +
                    "; each scenario writes <out>/<name>/, so names must differ within one emonav sim call");
    }
}

sim::RunnerParams runner_params(const SimOptions& o) {
    sim::RunnerParams rp;
    rp.people_source = sim::parse_people_source(o.people_source, "--people-source");
    rp.leg_model = o.leg_model;
    rp.navigator.local_controller = sim::parse_local_planner(o.local_planner, "--local-planner");
    rp.memory_limit_mib = o.memory_limit_mib;
    rp.record_diagnostics = true;  // replay.html draws the plans, local trajectories and predicted paths
    rp.validate();
    return rp;
}

/// Each scenario's overrides and memory estimate, checked before any episode runs.
void check_runnable(const std::vector<sim::Scenario>& scenarios, const sim::RunnerParams& rp) {
    for (const auto& sc : scenarios) {
        sim::RunnerParams p = rp;
        p.apply_overrides(sc.overrides, sc.source.empty() ? sc.name : sc.source);
        sim::require_memory_within_limit(sc, p);
    }
}

std::string outcome_text(const sim::RunResult& r) {
    std::ostringstream os;
    os.precision(3);
    os << r.name << ": " << (r.reached_goal ? "goal reached" : "goal not reached") << " at " << r.sim_time_s
       << " s, path " << r.metrics.path_length_m << " m, max SII " << r.metrics.max_sii_true << ", collisions "
       << r.world_collisions;
    return os.str();
}

void record_scans(const std::vector<sim::Scenario>& scenarios, const SimOptions& o) {
    Progress progress(std::cerr, Progress::stderr_is_terminal(), "sim", static_cast<double>(scenarios.size()));
    sim::RecordingWriter writer(o.record_scans, o.record_truth, o.record_odom);
    long total = 0;
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
        const sim::Scenario& sc = scenarios[k];
        long long scan_id = 0;
        const std::string file = std::filesystem::path(sc.source).filename().string();
        const long n = sim::record_labelled_scans(sc, [&](const sim::ScanRecord& r) {
            writer.write("emonav_sim", file.empty() ? sc.name : file, "/scan", scan_id++, r);
        });
        total += n;
        progress.item(static_cast<double>(k + 1), sc.name + ": " + std::to_string(n) + " scans");
    }
    writer.flush();
    progress.finish("sim: " + std::to_string(total) + " labelled scans of " + std::to_string(scenarios.size()) +
                    " scenarios in " + clock_text(progress.elapsed()) + "; written to " + o.record_scans);
}

/// Writes summary.md: the runner's settings, the table, and every expectation that did not pass.
void write_summary(const std::string& path, const sim::Runner& runner, const std::vector<sim::RunResult>& results,
                   const std::vector<sim::ExpectationReport>& reports) {
    std::ofstream f(path);
    if (!f) throw Error(path + ": cannot write");
    const sim::RunnerParams& rp = runner.params();
    f << "# emonav sim summary\n\npeople source: " << sim::to_string(rp.people_source) << "\n";
    if (rp.people_source == sim::PeopleSource::detector) f << "leg model: " << rp.leg_model << "\n";
    f << "\n" << sim::summary_markdown(results);
    bool header = false;
    for (const auto& rep : reports) {
        const std::string failed = rep.describe(sim::ExpectationVerdict::failed);
        const std::string skipped = rep.describe(sim::ExpectationVerdict::skipped);
        if (failed.empty() && skipped.empty()) continue;
        if (!header) f << "\n## Expectations not met\n\n";
        header = true;
        if (!failed.empty()) f << "- " << rep.scenario << ": FAILED " << failed << "\n";
        if (!skipped.empty()) f << "- " << rep.scenario << ": skipped " << skipped << "\n";
    }
    f.flush();
    if (!f) throw Error(path + ": write failed");
}

int run_sim(const SimOptions& o) {
    // 1. Every input, before any work.
    // The expect: blocks are read from the same files (the library's loader does not keep them) and are
    // checked even with --no-expect, like every other key of a scenario file.
    std::vector<sim::Scenario> scenarios;
    std::vector<sim::ScenarioExpectations> expectations;
    for (const auto& path : o.scenarios) {
        scenarios.push_back(sim::load_scenario(path));
        expectations.push_back(sim::load_expectations(path));
    }
    require_unique_names(scenarios);
    const sim::RunnerParams rp = runner_params(o);
    check_runnable(scenarios, rp);
    if (o.record_scans.empty() && (!o.record_truth.empty() || !o.record_odom.empty()))
        throw Error("--record-truth and --record-odom need --record-scans");
    if (!o.record_scans.empty()) {
        report::require_writable_file(o.record_scans, "emonav sim --record-scans");
        if (!o.record_truth.empty()) report::require_writable_file(o.record_truth, "emonav sim --record-truth");
        if (!o.record_odom.empty()) report::require_writable_file(o.record_odom, "emonav sim --record-odom");
        record_scans(scenarios, o);
        return kExitOk;
    }
    if (o.train_model && !o.leg_model.empty())
        throw Error("--train-model and --leg-model " + o.leg_model + " exclude each other");
    if (o.train_model && rp.people_source != sim::PeopleSource::detector)
        throw Error("--train-model needs --people-source detector, not " + o.people_source);
    if (o.no_expect) expectations.assign(scenarios.size(), sim::ScenarioExpectations{});
    report::OutputFolder::check(o.out_dir, "emonav sim");  // before loading or training the model
    // --train-model: a forest trained here on these scenarios' own labelled scans (robot driving straight
    // at its goal, not the navigation run); otherwise the given or the shipped model.
    sim::Runner runner = rp.people_source == sim::PeopleSource::detector && o.train_model
                             ? sim::Runner(rp, sim::train_leg_forest(scenarios))
                             : sim::Runner(rp);
    const report::OutputFolder out(o.out_dir, "emonav sim");

    // 2. The episodes, each written as soon as it ends.
    Progress progress(std::cerr, Progress::stderr_is_terminal(), "sim", static_cast<double>(scenarios.size()));
    std::vector<sim::RunResult> results;
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
        const sim::Scenario& sc = scenarios[k];
        results.push_back(runner.run(sc, [&](double f) { progress.update(static_cast<double>(k) + f); }));
        sim::write_episode_outputs(results.back(), out.file(sc.name));
        progress.item(static_cast<double>(k + 1), outcome_text(results.back()));
    }

    // 3. Expectations (after every run: shorter_than compares with another scenario of the call).
    std::map<std::string, const sim::RunResult*> by_name;
    for (const auto& r : results) by_name[r.name] = &r;
    auto other = [&](const std::string& name) -> const sim::RunResult* {
        const auto it = by_name.find(name);
        return it == by_name.end() ? nullptr : it->second;
    };
    std::vector<sim::ExpectationReport> reports;
    int failed_scenarios = 0;
    for (std::size_t k = 0; k < results.size(); ++k) {
        reports.push_back(expectations[k].check(results[k], other));
        const sim::ExpectationReport& rep = reports.back();
        if (rep.failures() > 0) {
            ++failed_scenarios;
            std::cerr << "sim: " << rep.scenario << ": expectation FAILED: " << rep.describe() << "\n";
        }
        const std::string skipped = rep.describe(sim::ExpectationVerdict::skipped);
        if (!skipped.empty()) std::cerr << "sim: " << rep.scenario << ": expectation skipped: " << skipped << "\n";
    }
    write_summary(out.file("summary.md"), runner, results, reports);
    sim::write_episode_index(results, o.out_dir, "emonav sim",
                             "people source: " + std::string(sim::to_string(rp.people_source)) +
                                 ", local planner: " + std::string(nav::to_string(rp.navigator.local_controller)));
    out.seal();
    if (o.json) {
        std::cout << "[";
        for (std::size_t i = 0; i < results.size(); ++i)
            std::cout << (i ? ",\n" : "\n") << sim::metrics_json(results[i]);
        std::cout << "\n]\n";
    }
    std::string last = "sim: " + std::to_string(results.size()) + " scenario" + (results.size() == 1 ? "" : "s") +
                       " in " + clock_text(progress.elapsed());
    if (!o.no_expect)
        last += failed_scenarios ? ", " + std::to_string(failed_scenarios) + " failing their expect: block"
                                 : ", expectations met";
    progress.finish(last + "; outputs in " + o.out_dir + " (summary.md, index.html, one folder per scenario)");
    return failed_scenarios ? kExitNegative : kExitOk;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<SimOptions>();
    CLI::App* cmd = app.add_subcommand("sim", "Run scenarios in the simulated world of Pepper among people");
    cmd->add_option("scenarios", opts->scenarios, "Scenario YAML files")->required()->check(CLI::ExistingFile);
    cmd->add_option("--record-scans", opts->record_scans,
                    "Write every scan, labelled per beam (1 leg, 0 other), to this CSV (the shared scans format); "
                    "the robot drives straight at its goal");
    cmd->add_option(
        "--record-truth", opts->record_truth,
        "With --record-scans: also write the people visible in each scan (stamp,person_id,x,y in the scan's "
        "frame; >= 3 beams on them), the ground truth of emonav legs mot");
    cmd->add_option("--record-odom", opts->record_odom,
                    "With --record-scans: also write the laser's odometry pose per scan (stamp,x,y,yaw), the --odom "
                    "input of emonav legs track");
    cmd->add_option("--out", opts->out_dir,
                    "Output folder for metrics, trajectories and figures (default out); an earlier emonav run's "
                    "folder is replaced whole, any other non-empty folder is refused");
    cmd->add_flag("--json", opts->json, "Print a JSON array of the metrics objects");
    cmd->add_option("--people-source", opts->people_source,
                    "Where the robot's people come from: detector (default: leg detector + tracker on the scan) or "
                    "ground_truth (noisy, within the laser's view)");
    cmd->add_option("--local-planner", opts->local_planner, "Local controller: dwa (default) or follower");
    cmd->add_option(
        "--leg-model", opts->leg_model,
        "Forest file for the detector (default: the shipped models/legs_default.forest, or $EMONAV_LEG_MODEL)");
    cmd->add_flag("--train-model", opts->train_model,
                  "Train the detector's forest on the given scenarios' own labelled scans instead of loading a model");
    cmd->add_flag(
        "--no-expect", opts->no_expect,
        "Do not check the scenarios' expect: blocks (by default a failed expectation makes the exit status 2)");
    cmd->add_option("--memory-limit-mib", opts->memory_limit_mib,
                    "Refuse a scenario whose memory estimate exceeds this many MiB (default 2048; a scenario's "
                    "overrides: runner.memory_limit_mib wins)")
        ->check(CLI::PositiveNumber);
    cmd->callback([opts, &exit_code]() { exit_code = run_sim(*opts); });
}

}  // namespace emonav::cli
