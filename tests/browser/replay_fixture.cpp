// Writes a replay page with every optional part filled synthetically, independently of the navigator: per
// tick a global plan (robot -> goal), the chosen local trajectory (the robot's next 1.7 s) and the
// perceived people (true position, planned zone, constant-velocity prediction over 1.7 s). The browser
// test opens it next to the page `emonav sim` writes (filled from the navigator's diagnostics).
//
// Usage: replay_fixture SCENARIO.yaml OUT.html   (prints the number of ticks)
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include "emonav/report/figures.hpp"
#include "emonav/report/replay.hpp"
#include "emonav/sim/replay.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav/sim/scenario.hpp"

namespace {

constexpr double kHorizon = 1.7;  // [s] the local planner's horizon (DwaParams sim_time)
constexpr double kStep = 0.1;     // [s]

void add_navigator_diagnostics(emonav::report::ReplayData& d) {
    using emonav::core::Vec2;
    const std::size_t n = d.ticks.size();
    for (std::size_t k = 0; k < n; ++k) {
        emonav::report::ReplayTick& tick = d.ticks[k];
        const Vec2 from = tick.robot.position, to = d.goal;
        for (int i = 0; i <= 20; ++i) tick.global_plan.push_back(from + (to - from) * (i / 20.0));
        for (std::size_t j = k; j < std::min(n, k + static_cast<std::size_t>(kHorizon / kStep) + 1); ++j)
            tick.local_trajectory.push_back(d.ticks[j].robot);
        for (const emonav::report::ReplayPersonState& p : tick.people) {
            if (p.planned_radius <= 0.0) continue;
            emonav::report::ReplayTrack tr;
            tr.position = p.position + Vec2(0.04, -0.03);
            tr.planned_radius = p.planned_radius;
            for (double t = kStep; t <= kHorizon + 1e-9; t += kStep)
                tr.predicted.push_back(tr.position + p.velocity * t);
            tick.tracks.push_back(tr);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: replay_fixture SCENARIO.yaml OUT.html\n";
        return 2;
    }
    try {
        emonav::sim::RunnerParams params;
        params.people_source = emonav::sim::PeopleSource::ground_truth;
        emonav::sim::Runner runner(params);
        const emonav::sim::RunResult r = runner.run(emonav::sim::load_scenario(argv[1]));
        emonav::report::ReplayData d = emonav::sim::replay_data(r);
        d.name += " with navigator diagnostics";
        add_navigator_diagnostics(d);
        emonav::report::write_text_file(argv[2], emonav::report::replay_html(d));
        std::cout << d.ticks.size() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "replay_fixture: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
