// Episode outputs: JSON metrics, trajectory CSV, SVG figures, Markdown summary.
#include "emonav/sim/outputs.hpp"

#include <nlohmann/json.hpp>

#include "emonav/report/figures.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace emonav::sim {

namespace {

/// A number, or null when it is not finite (no people: no distance; goal not reached: no time), as in
/// `emonav metrics --json`.
nlohmann::ordered_json number_or_null(double v) {
    if (!std::isfinite(v)) return nullptr;
    return v;
}

std::ofstream open_out(const std::filesystem::path& p) {
    std::ofstream f(p);
    if (!f) throw Error(p.string() + ": cannot write");
    f.precision(10);
    return f;
}

}  // namespace

std::string metrics_json(const RunResult& r, int indent) {
    const auto& m = r.metrics;
    nlohmann::ordered_json j;
    j["name"] = r.name;
    j["reached_goal"] = r.reached_goal;
    j["collisions"] = r.world_collisions;
    j["person_collisions"] = m.collisions;
    j["time_s"] = r.sim_time_s;
    j["time_to_goal_s"] = number_or_null(m.time_to_goal_s);
    j["path_length_m"] = m.path_length_m;
    j["min_center_distance_m"] = number_or_null(m.min_center_distance_m);
    j["min_surface_distance_m"] = number_or_null(m.min_surface_distance_m);
    j["max_sii"] = m.max_sii_true;
    j["max_sii_fixed_dc"] = m.max_sii_fixed;
    j["sii_threshold"] = m.sii_comfort_threshold;
    j["sii_safety_threshold"] = m.sii_safety_threshold;
    j["time_above_sii_threshold_s"] = m.time_above_comfort_true_s;
    j["time_above_sii_safety_threshold_s"] = m.time_above_safety_true_s;
    j["psych_violation"] = m.psych_violation;
    j["phys_violation"] = m.phys_violation;
    j["true_zone_entries"] = m.true_zone.entries;
    j["true_zone_time_s"] = m.true_zone.time_s;
    j["mean_speed"] = m.mean_speed;
    j["max_jerk"] = m.max_jerk;
    j["replans"] = r.replans;
    j["plan_failures"] = r.plan_failures;
    j["dwa_no_trajectory"] = r.dwa_no_trajectory;
    j["real_time_factor"] = r.real_time_factor;
    nlohmann::ordered_json people = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < m.people.size(); ++i) {
        const auto& p = m.people[i];
        nlohmann::ordered_json o;
        o["id"] = p.id;
        o["emotion"] = std::string(proxemics::to_string(p.emotion));
        o["age"] = std::string(proxemics::to_string(p.age));
        o["true_zone_m"] = p.personal_distance;
        o["min_center_distance_m"] = number_or_null(p.min_center_distance);
        o["min_surface_distance_m"] = number_or_null(p.min_surface_distance);
        o["max_sii"] = p.max_sii_true;
        o["true_zone_entries"] = p.true_zone.entries;
        people.push_back(o);
    }
    j["people"] = people;
    return j.dump(indent);
}

void write_episode_outputs(const RunResult& r, const std::string& dir) {
    namespace fs = std::filesystem;
    const std::size_t logged = r.ticks.size() * r.people_count;
    require(r.people_log.size() == logged, "write_episode_outputs", "people_log.size()", r.people_log.size(),
            "must be ticks.size() * people_count");
    require(r.planned_radius_log.size() == logged, "write_episode_outputs", "planned_radius_log.size()",
            r.planned_radius_log.size(), "must be ticks.size() * people_count");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create folder: " + ec.message());
    const fs::path d(dir);
    {
        auto f = open_out(d / "metrics.json");
        f << metrics_json(r) << "\n";
    }
    {
        // The metrics CLI's trajectory format: one row per step and person, TRUE emotions.
        auto f = open_out(d / "trajectory.csv");
        f.precision(17);
        f << "t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age\n";
        for (std::size_t k = 0; k < r.ticks.size(); ++k) {
            const TickSample& s = r.ticks[k];
            if (r.people_count == 0) {
                f << s.t << "," << s.robot.x() << "," << s.robot.y() << "," << s.robot.yaw << ",,,,,,,\n";
                continue;
            }
            for (std::size_t i = 0; i < r.people_count; ++i) {
                const proxemics::Person& p = r.person_at(k, i);
                f << s.t << "," << s.robot.x() << "," << s.robot.y() << "," << s.robot.yaw << "," << p.id << ","
                  << p.position.x() << "," << p.position.y() << "," << p.velocity.x() << "," << p.velocity.y() << ","
                  << proxemics::to_string(p.emotion) << "," << proxemics::to_string(p.age) << "\n";
            }
        }
    }
    // paths.svg (paper Fig. 2) and sii.svg (Fig. 3) through the report module.
    report::PathsFigureInput fig;
    char title[256];
    std::snprintf(title, sizeof title, "%s: path %.2f m, max SII %.3f, goal %s", r.name.c_str(),
                  r.metrics.path_length_m, r.metrics.max_sii_true, r.reached_goal ? "reached" : "not reached");
    fig.title = title;
    fig.costmap = &r.static_map;
    report::FigurePath robot_path;
    robot_path.label = "Pepper";
    for (const auto& s : r.ticks) robot_path.points.push_back(s.robot.position);
    fig.paths.push_back(robot_path);
    if (!r.ticks.empty()) {
        for (std::size_t i = 0; i < r.people_count; ++i) {
            const proxemics::Person& first = r.person_at(0, i);
            report::FigurePath pp;
            pp.label = "person " + std::to_string(first.id);
            for (std::size_t k = 0; k < r.ticks.size(); ++k) pp.points.push_back(r.person_at(k, i).position);
            double moved = 0.0;
            for (std::size_t k = 1; k < pp.points.size(); ++k) moved += (pp.points[k] - pp.points[k - 1]).norm();
            if (moved > 0.05) fig.paths.push_back(pp);
            double used = 0.0;
            for (std::size_t k = 0; k < r.ticks.size(); ++k) used = std::max(used, r.planned_radius_at(k, i));
            report::FigurePerson fp;
            fp.position = first.position;
            fp.true_radius = i < r.true_radius.size() ? r.true_radius[i] : 1.0;
            fp.planned_radius = used;
            fp.label = std::string(proxemics::to_string(first.emotion)) + " (planned " +
                       (used > 0.0 ? std::to_string(used).substr(0, 4) + " m)" : "unseen)");
            fig.people.push_back(fp);
        }
        fig.has_start = true;
        fig.start = r.ticks.front().robot.position;
    }
    fig.has_goal = true;
    fig.goal = r.goal;
    report::write_text_file((d / "paths.svg").string(), report::paths_figure_svg(fig));
    report::write_text_file((d / "sii.svg").string(),
                            report::sii_figure_svg(r.sii, r.metrics.sii_comfort_threshold, r.metrics.sii_safety_threshold,
                                                   r.name + ": SII with the true zones"));
}

std::string summary_markdown(const std::vector<RunResult>& results) {
    std::ostringstream os;
    os << "| scenario | goal | collisions | time [s] | path [m] | min center distance [m] | min surface distance [m] | max SII "
          "| time SII>0.14 [s] | psych | phys | RTF |\n";
    os << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    char line[512];
    for (const auto& r : results) {
        const auto& m = r.metrics;
        char center[32] = "none", surface[32] = "none";  // no people
        if (std::isfinite(m.min_center_distance_m)) std::snprintf(center, sizeof center, "%.2f", m.min_center_distance_m);
        if (std::isfinite(m.min_surface_distance_m)) std::snprintf(surface, sizeof surface, "%.2f", m.min_surface_distance_m);
        std::snprintf(line, sizeof line, "| %s | %s | %d | %.1f | %.2f | %s | %s | %.3f | %.1f | %s | %s | %.0fx |\n",
                      r.name.c_str(), r.reached_goal ? "yes" : "no", r.world_collisions, r.sim_time_s, m.path_length_m,
                      center, surface, m.max_sii_true, m.time_above_comfort_true_s,
                      m.psych_violation ? "yes" : "no", m.phys_violation ? "yes" : "no", r.real_time_factor);
        os << line;
    }
    return os.str();
}

}  // namespace emonav::sim
