// emonav study: a randomized, paired study of emotion-aware versus emotion-blind navigation.
#ifdef EMONAV_WITH_SIM
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "emonav/report/output_folder.hpp"
#include "emonav/sim.hpp"
#include "emonav_harness/study_analysis.hpp"
#include "emonav_harness/study_config.hpp"
#include "emonav_harness/study_replays.hpp"
#include "emonav_harness/study_runner.hpp"
#include "emonav_harness/study_shard.hpp"
#include "progress.hpp"

namespace emonav::cli {

namespace {

struct StudyOptions {
    std::string config;
    int episodes = 0;
    int jobs = 0;
    long long seed = -1;
    std::string out_dir;
    std::string shard;  ///< "K/N", empty: the whole study
    bool json = false;
    int replays = 0;
};

/// What the study will run, printed before it starts (a cut or wrong config shows here).
std::string describe(const sim::StudyConfig& c, unsigned jobs) {
    std::string families;
    for (const auto& f : c.families) families += (families.empty() ? "" : ", ") + std::string(sim::to_string(f.family));
    return "study: " + (c.source.empty() ? std::string("the built-in study") : c.source) + ": " +
           std::to_string(c.episodes) + " episodes x " + std::to_string(c.conditions().size()) + " conditions, seed " +
           std::to_string(c.seed) + ", families " + families + "; " + std::to_string(jobs) + " jobs";
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<StudyOptions>();
    CLI::App* cmd = app.add_subcommand(
        "study", "Run a randomized study of emotion-aware versus emotion-blind navigation (paired episodes)");
    cmd->add_option("--config", opts->config, "Study YAML (docs/study.md); default: the built-in study")
        ->check(CLI::ExistingFile);
    cmd->add_option("--episodes", opts->episodes, "Number of episodes (overrides the config)")
        ->check(CLI::Range(1, 10000000));
    cmd->add_option("--jobs", opts->jobs, "Worker threads (default: the number of cores)")->check(CLI::Range(1, 1024));
    cmd->add_option("--seed", opts->seed, "Study seed (overrides the config)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--out", opts->out_dir,
                    "Output folder: episodes.csv, summary.json, summary.md, figures (with --shard: study_shard.json "
                    "and the shard's episodes.csv); required");
    cmd->add_option("--shard", opts->shard, "Run only shard K of N (episodes e with e % N == K), for `study merge`")
        ->type_name("K/N");
    cmd->add_flag("--json", opts->json, "Print summary.json to stdout");
    cmd->add_option("--replays", opts->replays,
                    "Write replay pages of this many episode-conditions (every collision first, then the highest "
                    "max SII) to OUT/<name>/ with OUT/index.html")
        ->check(CLI::Range(0, 100000));
    add_study_merge_command(*cmd, exit_code);
    cmd->callback([opts, cmd, &exit_code]() {
        if (cmd->got_subcommand("merge")) return;
        if (opts->out_dir.empty()) throw CLI::RequiredError("--out");
        const sim::StudyShard shard = opts->shard.empty() ? sim::StudyShard{} : sim::parse_study_shard(opts->shard);
        sim::StudyConfig config = opts->config.empty() ? sim::StudyConfig{} : sim::load_study_config(opts->config);
        if (opts->episodes > 0) config.episodes = opts->episodes;
        if (opts->seed >= 0) config.seed = static_cast<std::uint64_t>(opts->seed);
        config.validate();
        // Fail before the runs, not after them: the output folder follows the one rule (output_folder.hpp).
        const report::OutputFolder out(opts->out_dir, "emonav study");
        const unsigned jobs =
            opts->jobs > 0 ? static_cast<unsigned>(opts->jobs) : std::max(1u, std::thread::hardware_concurrency());
        std::cerr << describe(config, jobs) << "\n";

        sim::StudyRunOptions run;
        run.jobs = opts->jobs;
        run.shard = shard;
        Progress progress(std::cerr, Progress::stderr_is_terminal(), "study",
                          static_cast<double>(config.episodes) * static_cast<double>(config.conditions().size()));
        run.progress = [&progress](std::size_t done, std::size_t) { progress.update(static_cast<double>(done)); };
        const std::vector<sim::StudyRow> rows = sim::run_study(config, run);
        const double elapsed = progress.elapsed();
        if (!opts->shard.empty()) {
            write_study_shard_outputs(rows, config, opts->config, shard, opts->out_dir);
            out.seal();
            progress.finish("study: shard " + shard.label() + ": " + std::to_string(rows.size()) +
                            " episode-conditions in " + clock_text(elapsed) + "; study_shard.json in " + opts->out_dir);
            exit_code = 0;
            return;
        }
        const sim::StudySummary summary = sim::analyse_study(rows, config.bootstrap_resamples, config.seed);
        sim::write_study_outputs(rows, summary, config, opts->out_dir);
        if (opts->replays > 0) sim::write_study_replays(config, rows, opts->replays, opts->out_dir);
        out.seal();
        char rate[64];
        std::snprintf(rate, sizeof rate, "%.1f per second", static_cast<double>(rows.size()) / std::max(1e-9, elapsed));
        progress.finish("study: " + std::to_string(rows.size()) + " episode-conditions in " + clock_text(elapsed) +
                        " (" + rate + ", " + std::to_string(jobs) + " jobs); outputs in " + opts->out_dir +
                        " (summary.md, summary.json, episodes.csv, figures)");
        if (opts->json) std::cout << sim::study_summary_json(summary, config);
        exit_code = 0;
    });
}

}  // namespace emonav::cli

#endif  // EMONAV_WITH_SIM
