// emonav: run scenarios, plan on maps, train and evaluate leg detectors, evaluate logs.
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "emonav/core/error.hpp"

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

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const emonav::Error& e) {
        std::cerr << "emonav: error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "emonav: unexpected error: " << e.what() << "\n";
        return 1;
    }
    return exit_code;
}
