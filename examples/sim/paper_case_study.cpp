// Runs the paper's angry-person case study twice, with the emotion known and unknown, and prints what
// the metrics judge: with the emotion unknown the robot plans with the neutral zone and enters the
// angry person's true 1.5 m zone (SII above 0.14). Writes, under ./paper_case_study/<case>/, the paths
// figure (paper Fig. 2), the SII figure (Fig. 3) and the replay page, with the installed API alone
// (emonav::sim and emonav::report).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <emonav/report/figures.hpp>
#include <emonav/report/palette.hpp>
#include <emonav/report/replay.hpp>
#include <emonav/sim.hpp>

namespace {

using namespace emonav;

// Fig. 2 of one episode: the static map, the robot's path, and each person's true zone and the largest
// zone the robot planned with, drawn where the person stood at the start (the paper's people stand).
report::PathsFigureInput paths_figure(const sim::RunResult& r) {
    report::PathsFigureInput fig;
    fig.title = r.name + ": robot path, true zones (filled) and planned zones (dashed)";
    fig.costmap = &r.static_map;
    fig.robot_radius = r.robot_radius;
    report::FigurePath robot{"Pepper", {}, report::palette::robot};
    for (const sim::TickSample& s : r.ticks) robot.points.push_back(s.robot.position);
    fig.paths.push_back(robot);
    for (std::size_t i = 0; i < r.people_count && !r.ticks.empty(); ++i) {
        report::FigurePerson p;
        p.position = r.person_at(0, i).position;
        p.true_radius = r.true_radius[i];
        for (std::size_t k = 0; k < r.ticks.size(); ++k)
            p.planned_radius = std::max(p.planned_radius, r.planned_radius_at(k, i));
        p.colour = report::palette::emotion(r.person_at(0, i).emotion);
        p.label = std::string(proxemics::to_string(r.person_at(0, i).emotion));
        fig.people.push_back(p);
    }
    fig.has_start = !r.ticks.empty();
    if (fig.has_start) fig.start = r.ticks.front().robot.position;
    fig.has_goal = true;
    fig.goal = r.goal;
    return fig;
}

}  // namespace

int main() try {
    // The source tree: $EMONAV_SOURCE_DIR when set (ctest sets it), else the tree this was built from.
    const char* src = std::getenv("EMONAV_SOURCE_DIR");
    const std::string root = std::string(src ? src : EMONAV_EXAMPLE_SOURCE_DIR) + "/examples/scenarios/paper/";
    sim::RunnerParams params;  // the whole pipeline: leg detector + tracker on the scan, costmaps, Dijkstra, DWA
    params.record_diagnostics = true;  // the replay page then also draws the plans and the predicted people
    sim::Runner runner(params);
    for (const char* name : {"angry_known", "angry_unknown"}) {
        const sim::Scenario sc = sim::load_scenario(root + name + ".yaml");
        const sim::RunResult r = runner.run(sc);
        const std::filesystem::path dir = std::filesystem::path("paper_case_study") / name;
        std::filesystem::create_directories(dir);
        report::write_text_file((dir / "paths.svg").string(), report::paths_figure_svg(paths_figure(r)));
        report::write_text_file(
            (dir / "sii.svg").string(),
            report::sii_figure_svg(r.sii, r.metrics.sii_comfort_threshold, r.metrics.sii_safety_threshold,
                                   r.name + ": SII with the true zones"));
        report::write_text_file((dir / "replay.html").string(), report::replay_html(sim::replay_data(r)));
        std::printf(
            "%-14s goal %-3s path %.2f m  min distance %.2f m  max SII %.3f (threshold 0.14)  %.0fx real time\n", name,
            r.reached_goal ? "yes" : "no", r.metrics.path_length_m, r.metrics.min_center_distance_m,
            r.metrics.max_sii_true, r.real_time_factor);
    }
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "paper_case_study: %s\n", e.what());
    return 1;
}
