// Offline evaluation of a robot log: writes a small scripted trajectory (the robot passes an angry and a
// happy person) as trajectory.csv in the current directory, reads it back, prints the episode metrics as
// JSON, and draws sii.svg (SII over time against 0.14 / 0.54) and paths.svg (path and zones).
#include <emonav/metrics.hpp>
#include <emonav/report.hpp>

#include <cmath>
#include <exception>
#include <iostream>

int main() {
    namespace em = emonav::metrics;
    namespace er = emonav::report;
    using emonav::core::Pose2;
    using emonav::core::Vec2;
    try {
        // A scripted episode at 10 Hz: the robot drives from (-4, 0) to (4, 0) at 0.4 m/s with a bump
        // away from the angry person; the angry person stands at (0, 1), a happy one walks along y = -1.
        em::Trajectory log;
        for (int k = 0; k <= 200; ++k) {
            em::TrajectoryStep step;
            step.t = 0.1 * k;
            const double x = -4.0 + 0.04 * k;
            const double y = -0.3 * std::exp(-x * x);
            step.robot = Pose2(x, y, std::atan2(0.6 * x * std::exp(-x * x), 1.0));
            emonav::proxemics::Person angry;
            angry.id = 1;
            angry.position = Vec2(0.0, 1.0);
            angry.emotion = emonav::proxemics::Emotion::angry;
            emonav::proxemics::Person happy;
            happy.id = 2;
            happy.position = Vec2(3.0 - 0.02 * k, -1.0);
            happy.velocity = Vec2(-0.2, 0.0);
            happy.emotion = emonav::proxemics::Emotion::happy;
            if (k < 150) step.people = {angry, happy};
            else if (k < 170) step.people = {angry};  // the happy person has left the scene; 170+: nobody
            log.steps.push_back(step);
        }
        em::write_trajectory_csv("trajectory.csv", log);

        const em::Trajectory back = em::read_trajectory_csv("trajectory.csv");
        em::EpisodeParams params;
        params.name = "scripted pass";
        params.has_goal = true;
        params.goal = Vec2(4.0, 0.0);
        std::vector<em::SiiSample> series;
        const em::EpisodeMetrics m = em::evaluate_trajectory(back, params, &series);
        std::cout << em::to_json(m) << "\n";

        er::write_text_file("sii.svg", er::sii_figure_svg(series, params.sii.comfort_threshold,
                                                          params.sii.safety_threshold, "SII over time"));
        er::PathsFigureInput fig;
        fig.title = "Scripted pass";
        er::FigurePath path{"robot", {}, ""};
        for (const em::TrajectoryStep& s : back.steps) path.points.push_back(s.robot.position);
        fig.paths.push_back(path);
        auto person = [](Vec2 at, double true_zone, double planned_zone, emonav::proxemics::Emotion e) {
            er::FigurePerson p;
            p.position = at;
            p.true_radius = true_zone;
            p.planned_radius = planned_zone;
            p.label = std::string(emonav::proxemics::to_string(e));
            p.colour = er::palette::emotion(e);  // colour-blind-safe emotion colours
            return p;
        };
        fig.people.push_back(
            person(Vec2(0.0, 1.0), 1.5, 1.0, emonav::proxemics::Emotion::angry));  // robot assumed neutral
        fig.people.push_back(person(Vec2(0.0, -1.0), 0.5, 0.0, emonav::proxemics::Emotion::happy));
        fig.has_start = true;
        fig.start = back.steps.front().robot.position;
        fig.has_goal = true;
        fig.goal = params.goal;
        er::write_text_file("paths.svg", er::paths_figure_svg(fig));
        std::cout << er::summary_table_markdown({m});
    } catch (const std::exception& e) {
        std::cerr << "metrics_from_log: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
