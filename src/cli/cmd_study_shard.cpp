// `emonav study --shard K/N` (its output folder) and `emonav study merge SHARD_DIR... --out DIR`: a study
// run as N independent jobs (e.g. a Slurm job array, scripts/study-slurm), then recombined into outputs
// byte-identical to a single-machine run. docs/study.md, "Studies past one machine".
#ifdef EMONAV_WITH_SIM
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "emonav/core/error.hpp"
#include "emonav/report/output_folder.hpp"
#include "emonav/sim.hpp"
#include "emonav_harness/study_analysis.hpp"
#include "emonav_harness/study_shard.hpp"

namespace emonav::cli {

void write_study_shard_outputs(const std::vector<sim::StudyRow>& rows, const sim::StudyConfig& config,
                               const std::string& config_path, const sim::StudyShard& shard,
                               const std::string& out_dir) {
    sim::StudyShardResult result;
    result.shard = shard;
    result.episodes = config.episodes;
    result.seed = config.seed;
    if (!config_path.empty()) {
        std::ifstream in(config_path, std::ios::binary);
        if (!in) throw Error(config_path + ": cannot open study config file");
        std::ostringstream text;
        text << in.rdbuf();
        result.config_source = config_path;
        result.config_yaml = text.str();
    }
    result.rows = rows;
    sim::write_study_shard(result, out_dir);
}

void add_study_merge_command(CLI::App& study, int& exit_code) {
    struct MergeOptions {
        std::vector<std::string> shard_dirs;
        std::string out_dir;
        bool json = false;
    };
    auto opts = std::make_shared<MergeOptions>();
    CLI::App* cmd = study.add_subcommand(
        "merge", "Recombine the --out folders of every `study --shard K/N` run into the whole study's outputs");
    cmd->add_option("shard_dirs", opts->shard_dirs, "The shard folders (each holds study_shard.json), all N of them")
        ->required();
    cmd->add_option("--out", opts->out_dir, "Output folder: episodes.csv, summary.json, summary.md, figures")
        ->required();
    cmd->add_flag("--json", opts->json, "Print summary.json to stdout");
    cmd->callback([opts, &exit_code]() {
        report::OutputFolder::check(opts->out_dir, "emonav study merge");
        const sim::MergedStudy merged = sim::merge_study_shards(opts->shard_dirs);
        const sim::StudySummary summary =
            sim::analyse_study(merged.rows, merged.config.bootstrap_resamples, merged.config.seed);
        const report::OutputFolder out(opts->out_dir, "emonav study merge");
        sim::write_study_outputs(merged.rows, summary, merged.config, opts->out_dir);
        out.seal();
        std::cerr << "emonav study merge: " << merged.rows.size() << " episode-conditions from "
                  << opts->shard_dirs.size() << " shards; outputs in " << opts->out_dir << "\n";
        if (opts->json) std::cout << sim::study_summary_json(summary, merged.config);
        exit_code = 0;
    });
}

}  // namespace emonav::cli

#endif  // EMONAV_WITH_SIM
