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
    bool json = false;
    int replays = 0;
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
    cmd->add_option("--out", opts->out_dir, "Output folder: episodes.csv, summary.json, summary.md, figures")->required();
    cmd->add_flag("--json", opts->json, "Print summary.json to stdout");
    cmd->add_option("--replays", opts->replays,
                    "Write replay pages of this many episode-conditions (every collision first, then the highest "
                    "max SII) to OUT/<name>/ with OUT/index.html")
        ->check(CLI::Range(0, 100000));
    cmd->callback([opts, &exit_code]() {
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
        const sim::StudySummary summary = sim::analyse_study(rows, config.bootstrap_resamples, config.seed);
        sim::write_study_outputs(rows, summary, config, opts->out_dir);
        if (opts->replays > 0) sim::write_study_replays(config, rows, opts->replays, opts->out_dir);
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
