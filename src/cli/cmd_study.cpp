// emonav study: a randomized, paired study of emotion-aware versus emotion-blind navigation.
#ifdef EMONAV_WITH_SIM
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "emonav/sim.hpp"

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
};

std::string clock_text(double s) {
    const long t = std::lround(std::max(0.0, s));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
    auto opts = std::make_shared<StudyOptions>();
    CLI::App* cmd = app.add_subcommand(
        "study", "Run a randomized study of emotion-aware versus emotion-blind navigation (paired episodes)");
    cmd->add_option("--config", opts->config, "Study YAML (docs/study.md); default: the built-in study")
        ->check(CLI::ExistingFile);
    cmd->add_option("--episodes", opts->episodes, "Number of episodes (overrides the config)")->check(CLI::Range(1, 10000000));
    cmd->add_option("--jobs", opts->jobs, "Worker threads (default: the number of cores)")->check(CLI::Range(1, 1024));
    cmd->add_option("--seed", opts->seed, "Study seed (overrides the config)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--out", opts->out_dir,
                    "Output folder: episodes.csv, summary.json, summary.md, figures (with --shard: study_shard.json "
                    "and the shard's episodes.csv); required");
    cmd->add_option("--shard", opts->shard, "Run only shard K of N (episodes e with e % N == K), for `study merge`")
        ->type_name("K/N");
    cmd->add_flag("--json", opts->json, "Print summary.json to stdout");
    add_study_merge_command(*cmd, exit_code);
    cmd->callback([opts, cmd, &exit_code]() {
        if (cmd->got_subcommand("merge")) return;
        if (opts->out_dir.empty()) throw CLI::RequiredError("--out");
        const sim::StudyShard shard = opts->shard.empty() ? sim::StudyShard{} : sim::parse_study_shard(opts->shard);
        sim::StudyConfig config = opts->config.empty() ? sim::StudyConfig{} : sim::load_study_config(opts->config);
        if (opts->episodes > 0) config.episodes = opts->episodes;
        if (opts->seed >= 0) config.seed = static_cast<std::uint64_t>(opts->seed);
        config.validate();
        {
            // Fail before the runs, not after them, when the output folder cannot be made.
            std::error_code ec;
            std::filesystem::create_directories(opts->out_dir, ec);
            if (ec) throw Error(opts->out_dir + ": cannot create output folder: " + ec.message());
        }

        const bool tty = isatty(STDERR_FILENO) != 0;
        const auto t0 = std::chrono::steady_clock::now();
        sim::StudyRunOptions run;
        run.jobs = opts->jobs;
        run.shard = shard;
        if (tty) {
            run.progress = [t0](std::size_t done, std::size_t total) {
                const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const double frac = static_cast<double>(done) / static_cast<double>(total);
                const int width = 30, filled = static_cast<int>(frac * width);
                std::cerr << "\rstudy [" << std::string(static_cast<std::size_t>(filled), '#')
                          << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << "/" << total
                          << "  " << clock_text(el) << " elapsed, ETA " << clock_text(el / frac * (1.0 - frac)) << "   "
                          << std::flush;
            };
        }
        const std::vector<sim::StudyRow> rows = sim::run_study(config, run);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (tty) std::cerr << "\n";
        if (!opts->shard.empty()) {
            write_study_shard_outputs(rows, config, opts->config, shard, opts->out_dir);
            std::cerr << "emonav study: shard " << shard.label() << ": " << rows.size() << " episode-conditions in "
                      << elapsed << " s; study_shard.json in " << opts->out_dir << "\n";
            exit_code = 0;
            return;
        }
        const sim::StudySummary summary = sim::analyse_study(rows, config.bootstrap_resamples, config.seed);
        sim::write_study_outputs(rows, summary, config, opts->out_dir);
        const unsigned jobs = opts->jobs > 0 ? static_cast<unsigned>(opts->jobs) : std::max(1u, std::thread::hardware_concurrency());
        std::cerr << "emonav study: " << rows.size() << " episode-conditions in " << elapsed << " s ("
                  << static_cast<double>(rows.size()) / std::max(1e-9, elapsed) << " per second, " << jobs
                  << " jobs); outputs in " << opts->out_dir << "\n";
        if (opts->json) std::cout << sim::study_summary_json(summary, config);
        exit_code = 0;
    });
}

}  // namespace emonav::cli

#endif  // EMONAV_WITH_SIM
