// emonav: run scenarios, plan on maps, train and evaluate leg detectors, evaluate logs.
#include <exception>
#include <functional>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "emonav/core/error.hpp"
#include "exit_codes.hpp"

#ifndef EMONAV_VERSION_STRING
#define EMONAV_VERSION_STRING "0.1.0"
#endif

int main(int argc, char** argv) {
    CLI::App app{"emonav: social robot navigation with emotion-adaptive proxemics"};
    app.set_version_flag("--version", EMONAV_VERSION_STRING);
    app.require_subcommand(1);
    int exit_code = 0;
    // Subcommands (one line each):
    emonav::cli::add_legs_command(app, exit_code);
    emonav::cli::add_plan_command(app, exit_code);
    emonav::cli::add_metrics_command(app, exit_code);
#ifdef EMONAV_WITH_SIM
    emonav::cli::add_sim_command(app, exit_code);
    emonav::cli::add_study_command(app, exit_code);
    emonav::cli::add_soak_command(app, exit_code);
#endif

    // The exit-status scheme in every command's --help.
    std::function<void(CLI::App&)> add_footer = [&](CLI::App& a) {
        a.footer(emonav::cli::kExitCodesHelp);
        for (CLI::App* sub : a.get_subcommands([](CLI::App*) { return true; })) add_footer(*sub);
    };
    add_footer(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11's message (and its own codes 105, 109, ...) map onto the one scheme: help and version
        // are success, every other command-line error is an error.
        const int cli11_status = app.exit(e);
        return cli11_status == 0 ? emonav::cli::kExitOk : emonav::cli::kExitError;
    } catch (const emonav::Error& e) {
        std::cerr << "emonav: error: " << e.what() << "\n";
        return emonav::cli::kExitError;
    } catch (const std::bad_alloc&) {
        std::cerr << "emonav: error: out of memory: the input needs more memory than this machine can give "
                     "(for scenarios, see the memory estimate and runner.memory_limit_mib in docs/scenarios.md)\n";
        return emonav::cli::kExitError;
    } catch (const std::exception& e) {
        std::cerr << "emonav: unexpected error: " << e.what() << "\n";
        return emonav::cli::kExitError;
    }
    return exit_code;
}
