// `emonav metrics --trajectory FILE.csv [--json]`: episode metrics of a logged trajectory (format in
// docs/metrics.md), as text or as the JSON object the simulator writes.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "emonav/core/footprint.hpp"
#include "emonav/metrics/metrics_json.hpp"
#include "emonav/metrics/trajectory_csv.hpp"

namespace emonav::cli {
namespace {

namespace em = emonav::metrics;

struct MetricsOptions {
    std::string trajectory;
    bool json = false;
    std::string name;
    std::vector<double> goal;
    double goal_tolerance = em::kDefaultGoalTolerance;
    std::string robot_shape = "cylinder";
    double robot_radius = core::kPepperRadius;
    double body_radius = 0.0;  // 0: by age (metrics::BodyRadiusTable), as the simulator's people
    double max_gap_factor = em::TrajectoryReadParams{}.max_gap_factor;
    double fixed_dc = 1.2;
    double comfort_threshold = 0.14;
    double safety_threshold = 0.54;
};

std::string fmt(double v, const char* unit = "") {
    if (std::isnan(v)) return "n/a";
    if (std::isinf(v)) return "none";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f%s", v, unit);
    return buf;
}

void print_text(const em::EpisodeMetrics& m, std::ostream& os) {
    auto zone = [](const em::ZoneStats& z) { return std::to_string(z.entries) + " entries, " + fmt(z.time_s, " s"); };
    os << "episode                  " << m.name << "\n"
       << "steps                    " << m.steps << "\n"
       << "duration                 " << fmt(m.duration_s, " s") << "\n"
       << "reached goal             " << (m.has_goal ? (m.reached_goal ? "yes" : "no") : "no goal given") << "\n"
       << "time to goal             " << fmt(m.time_to_goal_s, " s") << "\n"
       << "path length              " << fmt(m.path_length_m, " m") << "\n"
       << "min center distance      " << fmt(m.min_center_distance_m, " m") << "\n"
       << "min surface distance     " << fmt(m.min_surface_distance_m, " m") << "\n"
       << "collisions               " << m.collisions << " (" << fmt(m.time_in_collision_s, " s") << ")\n"
       << "max SII (true d_c)       " << fmt(m.max_sii_true) << "\n"
       << "max SII (d_c " << fmt(m.fixed_personal_distance, " m") << ") " << fmt(m.max_sii_fixed) << "\n"
       << "time SII_true > " << fmt(m.sii_comfort_threshold) << "   " << fmt(m.time_above_comfort_true_s, " s") << "\n"
       << "time SII_true > " << fmt(m.sii_safety_threshold) << "   " << fmt(m.time_above_safety_true_s, " s") << "\n"
       << "time SII_fixed > " << fmt(m.sii_comfort_threshold) << "  " << fmt(m.time_above_comfort_fixed_s, " s") << "\n"
       << "time SII_fixed > " << fmt(m.sii_safety_threshold) << "  " << fmt(m.time_above_safety_fixed_s, " s") << "\n"
       << "max RMI                  " << fmt(m.max_rmi, " 1/m") << "\n"
       << "intimate zone (0.45 m)   " << zone(m.intimate) << "\n"
       << "personal zone (1.2 m)    " << zone(m.personal) << "\n"
       << "social zone (3.6 m)      " << zone(m.social) << "\n"
       << "true personal zone       " << zone(m.true_zone) << "\n"
       << "path irregularity        " << fmt(m.path_irregularity_rad, " rad") << "\n"
       << "speed mean / max         " << fmt(m.mean_speed) << " / " << fmt(m.max_speed, " m/s") << "\n"
       << "acceleration mean / max  " << fmt(m.mean_acceleration) << " / " << fmt(m.max_acceleration, " m/s^2") << "\n"
       << "jerk mean / max          " << fmt(m.mean_jerk) << " / " << fmt(m.max_jerk, " m/s^3") << "\n"
       << "time not moving          " << fmt(m.time_not_moving_s, " s") << "\n"
       << "psych violation          " << (m.psych_violation ? "yes" : "no") << "\n"
       << "phys violation           " << (m.phys_violation ? "yes" : "no") << "\n";
    for (const em::PersonMetrics& p : m.people)
        os << "person " << p.id << " (" << proxemics::to_string(p.emotion) << ", " << proxemics::to_string(p.age)
           << ", d_c " << fmt(p.personal_distance, " m") << "): min center " << fmt(p.min_center_distance, " m")
           << ", min surface " << fmt(p.min_surface_distance, " m") << ", max SII " << fmt(p.max_sii_true)
           << ", true zone " << zone(p.true_zone) << "\n";
}

}  // namespace

void add_metrics_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<MetricsOptions>();
    CLI::App* cmd = app.add_subcommand("metrics", "episode metrics (SII, safety, comfort, motion) of a trajectory CSV");
    cmd->add_option("--trajectory", o->trajectory, "trajectory CSV (docs/metrics.md)")->required();
    cmd->add_flag("--json", o->json, "print one JSON object instead of text");
    cmd->add_option("--name", o->name, "episode name (default: the file name)");
    cmd->add_option("--goal", o->goal, "goal position X Y [m]; enables reached_goal, time to goal, irregularity")
        ->expected(2);
    cmd->add_option("--goal-tolerance", o->goal_tolerance, "goal radius [m] (the simulator's default too)")
        ->capture_default_str();
    cmd->add_option("--robot-shape", o->robot_shape, "cylinder | box (Pepper 0.425 x 0.48 m)")->capture_default_str();
    cmd->add_option("--robot-radius", o->robot_radius, "robot cylinder radius [m]")->capture_default_str();
    cmd->add_option("--body-radius", o->body_radius,
                    "person body radius [m] for everyone (default: by age, child 0.18, adult 0.25, elderly 0.25, "
                    "the simulator's bodies)");
    cmd->add_option("--fixed-dc", o->fixed_dc, "d_c of the fixed SII variant [m]")->capture_default_str();
    cmd->add_option("--comfort-threshold", o->comfort_threshold, "SII comfort threshold")->capture_default_str();
    cmd->add_option("--safety-threshold", o->safety_threshold, "SII safety threshold")->capture_default_str();
    cmd->add_option("--max-gap-factor", o->max_gap_factor,
                    "refuse a log whose step interval exceeds this many times its median step (0: no check)")
        ->capture_default_str();
    cmd->callback([o, &exit_code]() {
        em::EpisodeParams p;
        p.name = o->name.empty() ? o->trajectory : o->name;
        if (o->goal.size() == 2) {
            p.has_goal = true;
            p.goal = core::Vec2(o->goal[0], o->goal[1]);
        }
        p.goal_tolerance = o->goal_tolerance;
        if (o->robot_shape == "cylinder") p.robot.shape = em::RobotShape::cylinder;
        else if (o->robot_shape == "box") p.robot.shape = em::RobotShape::box;
        else throw field_error("emonav metrics", "--robot-shape", o->robot_shape, "expected cylinder or box");
        p.robot.radius = o->robot_radius;
        if (o->body_radius != 0.0) p.body_radii = {o->body_radius, o->body_radius, o->body_radius};
        p.sii.fixed_personal_distance = o->fixed_dc;
        p.sii.comfort_threshold = o->comfort_threshold;
        p.sii.safety_threshold = o->safety_threshold;
        p.validate();
        em::TrajectoryReadParams read;
        read.max_gap_factor = o->max_gap_factor;
        const em::Trajectory tr = em::read_trajectory_csv(o->trajectory, read);
        const em::EpisodeMetrics m = em::evaluate_trajectory(tr, p);
        if (o->json) std::cout << em::to_json(m) << "\n";
        else print_text(m, std::cout);
        exit_code = 0;
    });
}

}  // namespace emonav::cli
