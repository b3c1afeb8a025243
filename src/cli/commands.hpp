#pragma once
// The emonav command-line tool: each subcommand lives in its own cmd_<name>.cpp and registers itself on
// the app with add_<name>_command. A subcommand's callback stores its exit status in `exit_code`;
// errors go to stderr with a non-zero status.
#include <CLI/CLI.hpp>

namespace emonav::cli {

// Register one line per subcommand here and in main.cpp.
void add_legs_command(CLI::App& app, int& exit_code);
// Subcommands of `legs` (registered by add_legs_command).
void add_legs_track_command(CLI::App& legs, int& exit_code);
void add_legs_mot_command(CLI::App& legs, int& exit_code);
void add_plan_command(CLI::App& app, int& exit_code);
void add_metrics_command(CLI::App& app, int& exit_code);
#ifdef EMONAV_WITH_SIM
void add_sim_command(CLI::App& app, int& exit_code);
void add_study_command(CLI::App& app, int& exit_code);
void add_soak_command(CLI::App& app, int& exit_code);
}  // namespace emonav::cli

#include <string>
#include <vector>

#include "emonav_harness/study_runner.hpp"

namespace emonav::cli {
// cmd_study_shard.cpp: `study merge` and the folder of a `study --shard K/N` run.
void add_study_merge_command(CLI::App& study, int& exit_code);
void write_study_shard_outputs(const std::vector<sim::StudyRow>& rows, const sim::StudyConfig& config,
                               const std::string& config_path, const sim::StudyShard& shard,
                               const std::string& out_dir);
void add_legs_simulate_command(CLI::App& legs, int& exit_code);
#endif

}  // namespace emonav::cli
