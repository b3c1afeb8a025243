// Episode outputs: JSON metrics, trajectory CSV, SVG figures, Markdown summary.
#include "emonav_harness/outputs.hpp"

#include <nlohmann/json.hpp>

#include "json_number.hpp"

#include "emonav/report/episode_index.hpp"
#include "emonav/report/figures.hpp"
#include "emonav/report/palette.hpp"
#include "emonav/report/replay.hpp"
#include "emonav/sim/replay.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace emonav::sim {

namespace {

using detail::number_or_null;

std::ofstream open_out(const std::filesystem::path& p) {
    std::ofstream f(p);
    if (!f) throw Error(p.string() + ": cannot write");
    f.precision(10);
    return f;
}

/// The tick at which person `i` is closest to the robot (0 without ticks).
std::size_t closest_tick(const RunResult& r, std::size_t i) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < r.ticks.size(); ++k) {
        const double d = (r.person_at(k, i).position - r.ticks[k].robot.position).norm();
        if (d < best_d) {
            best_d = d;
            best = k;
        }
    }
    return best;
}

}  // namespace

namespace {

/// Person `i`'s path over the episode, or no points when the person moved less than 5 cm (standing).
report::FigurePath walker_path(const RunResult& r, std::size_t i) {
    report::FigurePath path;
    const proxemics::Person& first = r.person_at(0, i);
    path.label = "person " + std::to_string(first.id) + " walking";
    path.colour = report::palette::emotion(first.emotion);
    double moved = 0.0;
    for (std::size_t k = 0; k < r.ticks.size(); ++k) {
        path.points.push_back(r.person_at(k, i).position);
        if (k > 0) moved += (path.points[k] - path.points[k - 1]).norm();
    }
    if (moved <= 0.05) path.points.clear();
    return path;
}

/// Person `i` at the tick of closest approach, with the largest zone the robot planned for them.
report::FigurePerson encounter(const RunResult& r, std::size_t i) {
    const proxemics::Person& first = r.person_at(0, i);
    double used = 0.0;
    for (std::size_t k = 0; k < r.ticks.size(); ++k) used = std::max(used, r.planned_radius_at(k, i));
    const std::size_t k = closest_tick(r, i);
    report::FigurePerson fp;
    fp.position = r.person_at(k, i).position;
    fp.true_radius = i < r.true_radius.size() ? r.true_radius[i] : 1.0;
    fp.planned_radius = used;
    fp.colour = report::palette::emotion(first.emotion);
    const std::string emotion(proxemics::to_string(first.emotion));
    char label[160];
    if (used > 0.0) std::snprintf(label, sizeof label, "#%d %s, planned %.2f m", first.id, emotion.c_str(), used);
    else std::snprintf(label, sizeof label, "#%d %s, unseen", first.id, emotion.c_str());
    fp.label = label;
    fp.has_encounter = true;
    fp.encounter_robot = r.ticks[k].robot.position;
    fp.encounter_t = r.ticks[k].t;
    return fp;
}

}  // namespace

report::PathsFigureInput paths_figure(const RunResult& r) {
    report::PathsFigureInput fig;
    char title[256];
    std::snprintf(title, sizeof title, "%s: path %.2f m, max SII %.3f, goal %s", r.name.c_str(),
                  r.metrics.path_length_m, r.metrics.max_sii_true, r.reached_goal ? "reached" : "not reached");
    fig.title = title;
    fig.costmap = &r.static_map;
    fig.robot_radius = r.robot_radius;
    report::FigurePath robot_path;
    robot_path.label = "Pepper";
    robot_path.colour = report::palette::robot;
    for (const auto& s : r.ticks) robot_path.points.push_back(s.robot.position);
    fig.paths.push_back(robot_path);
    if (!r.ticks.empty()) {
        for (std::size_t i = 0; i < r.people_count; ++i) {
            if (report::FigurePath walked = walker_path(r, i); !walked.points.empty()) fig.paths.push_back(walked);
            fig.people.push_back(encounter(r, i));
        }
        fig.has_start = true;
        fig.start = r.ticks.front().robot.position;
    }
    fig.has_goal = true;
    fig.goal = r.goal;
    return fig;
}

std::string metrics_json(const RunResult& r, int indent) {
    const auto& m = r.metrics;
    nlohmann::ordered_json j;
    j["name"] = r.name;
    j["reached_goal"] = r.reached_goal;
    j["collisions"] = r.world_collisions;
    j["person_collisions"] = m.collisions;
    j["robot_caused_contacts"] = r.contacts.robot_caused;
    j["other_contacts"] = r.contacts.other;
    j["end"] = std::string(to_string(r.end));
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
    nlohmann::ordered_json nav;
    nav["safety_cuts"] = r.navigator.safety_cuts;
    nav["waits"] = r.navigator.waits;
    nav["backoffs"] = r.navigator.backoffs;
    nav["zone_shrink_steps"] = r.navigator.zone_shrink_steps;
    nav["zone_shrunk_time_s"] = r.navigator.zone_shrunk_time_s;
    nav["max_zone_shrink_m"] = r.navigator.max_zone_shrink_m;
    nav["blocked_time_s"] = r.navigator.blocked_time_s;
    nav["no_path_time_s"] = r.navigator.no_path_time_s;
    j["navigator"] = nav;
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
    const report::PathsFigureInput fig = paths_figure(r);
    report::write_text_file((d / "paths.svg").string(), report::paths_figure_svg(fig));
    report::write_text_file((d / "sii.svg").string(), report::sii_figure_svg(r.sii, r.metrics.sii_comfort_threshold,
                                                                             r.metrics.sii_safety_threshold,
                                                                             r.name + ": SII with the true zones"));
    report::write_text_file((d / "replay.html").string(), report::replay_html(replay_data(r)));
}

std::vector<std::string> summary_header() {
    return {"scenario",
            "goal",
            "collisions",
            "robot-caused",
            "time [s]",
            "path [m]",
            "min center distance [m]",
            "min surface distance [m]",
            "max SII",
            "time SII>0.14 [s]",
            "psych",
            "phys",
            "RTF"};
}

std::vector<std::string> summary_cells(const RunResult& r) {
    const auto& m = r.metrics;
    auto num = [](const char* format, double v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, format, v);
        return std::string(buf);
    };
    auto distance = [&](double v) {
        return std::isfinite(v) ? num("%.2f", v) : std::string("none");
    };  // none: no people
    return {r.name,
            r.reached_goal ? "yes" : "no",
            std::to_string(r.world_collisions),
            std::to_string(r.contacts.robot_caused),
            num("%.1f", r.sim_time_s),
            num("%.2f", m.path_length_m),
            distance(m.min_center_distance_m),
            distance(m.min_surface_distance_m),
            num("%.3f", m.max_sii_true),
            num("%.1f", m.time_above_comfort_true_s),
            m.psych_violation ? "yes" : "no",
            m.phys_violation ? "yes" : "no",
            num("%.0fx", r.real_time_factor)};
}

std::string summary_markdown(const std::vector<RunResult>& results) {
    std::ostringstream os;
    const std::vector<std::string> header = summary_header();
    os << "|";
    for (const std::string& h : header) os << " " << h << " |";
    os << "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) os << "---|";
    os << "\n";
    for (const auto& r : results) {
        os << "|";
        for (const std::string& c : summary_cells(r)) os << " " << c << " |";
        os << "\n";
    }
    return os.str();
}

void write_episode_index(const std::vector<RunResult>& results, const std::string& dir, const std::string& title,
                         const std::string& intro) {
    std::vector<report::IndexRow> rows;
    for (const RunResult& r : results)
        rows.push_back({summary_cells(r),
                        {{"replay", r.name + "/replay.html"},
                         {"paths", r.name + "/paths.svg"},
                         {"SII", r.name + "/sii.svg"},
                         {"metrics", r.name + "/metrics.json"}}});
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(dir + ": cannot create folder: " + ec.message());
    report::write_text_file((std::filesystem::path(dir) / "index.html").string(),
                            report::episode_index_html(title, intro, summary_header(), rows));
}

}  // namespace emonav::sim
