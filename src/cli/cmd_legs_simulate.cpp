// `emonav legs simulate`: domain-randomised labelled recordings from the simulator (training data for the
// leg detector, and ground truth for the tracker).
#ifdef EMONAV_WITH_SIM
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "emonav_harness/leg_scene.hpp"
#include "emonav_harness/scan_recording.hpp"

namespace emonav::cli {
namespace {

struct SimulateOptions {
    int scenes = 60;
    std::uint64_t seed = 1;
    std::string out;
    std::string truth;
    std::string odom;
    sim::LegSceneParams params;
};

void run_simulate(const SimulateOptions& o) {
    require(o.scenes >= 1 && o.scenes <= 100000, "--scenes", "value", o.scenes, "must be in [1, 100000]");
    o.params.validate();
    sim::RecordingWriter writer(o.out, o.truth, o.odom);
    long total = 0;
    for (int k = 0; k < o.scenes; ++k) {
        const std::uint64_t seed = o.seed * 1000003ULL + static_cast<std::uint64_t>(k);
        const sim::LegScene scene = sim::random_leg_scene(seed, o.params);
        long long scan_id = 0;
        total += sim::record_labelled_scans(
            scene.scenario,
            [&](const sim::ScanRecord& r) {
                writer.write("emonav_sim_dr", scene.scenario.name, "/scan", scan_id++, r);
            },
            scene.robot_speed);
        if ((k + 1) % 10 == 0 || k + 1 == o.scenes)
            std::fprintf(stderr, "%d/%d scenes, %ld scans\n", k + 1, o.scenes, total);
    }
    writer.flush();
    std::fprintf(stderr, "wrote %ld scans of %d scenes to %s\n", total, o.scenes, o.out.c_str());
}

}  // namespace

void add_legs_simulate_command(CLI::App& legs, int& exit_code) {
    auto o = std::make_shared<SimulateOptions>();
    auto* cmd = legs.add_subcommand(
        "simulate", "write domain-randomised labelled recordings from the simulator (one recording per scene)");
    cmd->add_option("--scenes", o->scenes, "number of scenes (recordings)")->capture_default_str();
    cmd->add_option("--seed", o->seed, "scene k uses seed * 1000003 + k")->capture_default_str();
    cmd->add_option("--out", o->out, "scans CSV to write")->required();
    cmd->add_option("--truth", o->truth, "also write the visible people (stamp,person_id,x,y, scan frame)");
    cmd->add_option("--odom", o->odom, "also write the laser's odometry (stamp,x,y,yaw)");
    cmd->add_option("--rate", o->params.rate_hz, "scans per second of each scene [Hz]")->capture_default_str();
    cmd->add_option("--duration", o->params.duration, "seconds per scene")->capture_default_str();
    cmd->add_option("--min-resolution", o->params.min_resolution_deg, "finest beam spacing [deg]")
        ->capture_default_str();
    cmd->add_option("--max-resolution", o->params.max_resolution_deg, "coarsest beam spacing [deg]")
        ->capture_default_str();
    cmd->add_option("--max-people", o->params.max_people, "most people per scene")->capture_default_str();
    cmd->callback([o, &exit_code]() {
        run_simulate(*o);
        exit_code = 0;
    });
}

}  // namespace emonav::cli

#endif  // EMONAV_WITH_SIM
