// Episode outputs: JSON metrics, trajectory CSV, SVG figures, Markdown summary.
#include "emonav/sim/outputs.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace emonav::sim {

namespace {

double finite_or(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

std::ofstream open_out(const std::filesystem::path& p) {
    std::ofstream f(p);
    if (!f) throw Error(p.string() + ": cannot write");
    f.precision(10);
    return f;
}

// Maps world coordinates to SVG pixels (y up in the world, down in SVG).
struct View {
    double x0, y0, scale, height;
    double x(double wx) const { return 20.0 + (wx - x0) * scale; }
    double y(double wy) const { return 20.0 + height - (wy - y0) * scale; }
};

std::string color_of(proxemics::Emotion e) {
    switch (e) {
        case proxemics::Emotion::happy: return "#2a9d2a";
        case proxemics::Emotion::angry: return "#d62728";
        default: return "#1f5fbf";
    }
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
    j["time_to_goal_s"] = finite_or(m.time_to_goal_s, -1.0);
    j["path_length_m"] = m.path_length_m;
    j["min_distance_m"] = finite_or(m.min_centre_distance_m, -1.0);
    j["min_surface_distance_m"] = finite_or(m.min_surface_distance_m, -1.0);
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
    j["real_time_factor"] = r.real_time_factor;
    nlohmann::ordered_json people = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < m.people.size(); ++i) {
        const auto& p = m.people[i];
        nlohmann::ordered_json o;
        o["id"] = p.id;
        o["emotion"] = std::string(proxemics::to_string(p.emotion));
        o["age"] = std::string(proxemics::to_string(p.age));
        o["true_zone_m"] = p.personal_distance;
        o["min_distance_m"] = finite_or(p.min_centre_distance, -1.0);
        o["max_sii"] = p.max_sii_true;
        o["true_zone_entries"] = p.true_zone.entries;
        people.push_back(o);
    }
    j["people"] = people;
    return j.dump(indent);
}

void write_episode_outputs(const RunResult& r, const std::string& dir) {
    namespace fs = std::filesystem;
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
        for (const auto& s : r.ticks) {
            if (s.people.empty()) {
                f << s.t << "," << s.robot.x() << "," << s.robot.y() << "," << s.robot.yaw << ",,,,,,,\n";
                continue;
            }
            for (const auto& p : s.people)
                f << s.t << "," << s.robot.x() << "," << s.robot.y() << "," << s.robot.yaw << "," << p.id << ","
                  << p.position.x() << "," << p.position.y() << "," << p.velocity.x() << "," << p.velocity.y() << ","
                  << proxemics::to_string(p.emotion) << "," << proxemics::to_string(p.age) << "\n";
        }
    }
    const double wx = r.bounds_max.x() - r.bounds_min.x(), wy = r.bounds_max.y() - r.bounds_min.y();
    const double scale = 720.0 / std::max(wx, wy);
    const View v{r.bounds_min.x(), r.bounds_min.y(), scale, wy * scale};
    {
        auto f = open_out(d / "paths.svg");
        f << "<svg xmlns='http://www.w3.org/2000/svg' width='" << wx * scale + 40 << "' height='" << wy * scale + 70
          << "' font-family='sans-serif' font-size='13'>\n";
        f << "<rect x='20' y='20' width='" << wx * scale << "' height='" << wy * scale
          << "' fill='#fafafa' stroke='#333' stroke-width='3'/>\n";
        for (const auto& poly : r.outlines) {
            f << "<polygon fill='#888' points='";
            for (const auto& p : poly) f << v.x(p.x()) << "," << v.y(p.y()) << " ";
            f << "'/>\n";
        }
        if (!r.ticks.empty()) {
            const auto& first = r.ticks.front();
            for (std::size_t i = 0; i < first.people.size(); ++i) {
                // Person path, true zone (solid) and the largest zone the robot planned with (dashed).
                f << "<polyline fill='none' stroke='" << color_of(first.people[i].emotion) << "' stroke-width='1.5' points='";
                for (const auto& s : r.ticks) f << v.x(s.people[i].position.x()) << "," << v.y(s.people[i].position.y()) << " ";
                f << "'/>\n";
                double used = 0.0;
                for (const auto& s : r.ticks)
                    if (i < s.planned_radius.size()) used = std::max(used, s.planned_radius[i]);
                const auto& p = first.people[i];
                const double tz = i < r.true_radius.size() ? r.true_radius[i] : 0.0;
                f << "<circle cx='" << v.x(p.position.x()) << "' cy='" << v.y(p.position.y()) << "' r='" << tz * scale
                  << "' fill='" << color_of(p.emotion) << "' fill-opacity='0.12' stroke='" << color_of(p.emotion) << "'/>\n";
                if (used > 0.0)
                    f << "<circle cx='" << v.x(p.position.x()) << "' cy='" << v.y(p.position.y()) << "' r='" << used * scale
                      << "' fill='none' stroke='#000' stroke-dasharray='6,4'/>\n";
                f << "<circle cx='" << v.x(p.position.x()) << "' cy='" << v.y(p.position.y()) << "' r='" << 0.2 * scale
                  << "' fill='" << color_of(p.emotion) << "'/>\n";
                f << "<text x='" << v.x(p.position.x()) + 0.25 * scale << "' y='" << v.y(p.position.y()) << "'>"
                  << proxemics::to_string(p.emotion) << "</text>\n";
            }
        }
        f << "<polyline fill='none' stroke='#ff7f0e' stroke-width='3' points='";
        for (const auto& s : r.ticks) f << v.x(s.robot.x()) << "," << v.y(s.robot.y()) << " ";
        f << "'/>\n";
        f << "<circle cx='" << v.x(r.goal.x()) << "' cy='" << v.y(r.goal.y()) << "' r='6' fill='none' stroke='#ff7f0e' stroke-width='2'/>\n";
        char caption[256];
        std::snprintf(caption, sizeof caption,
                      "%s: path %.2f m, max SII %.3f, goal %s. Filled: true zone; dashed: zone the robot planned with.",
                      r.name.c_str(), r.metrics.path_length_m, r.metrics.max_sii_true, r.reached_goal ? "reached" : "NOT reached");
        f << "<text x='20' y='" << wy * scale + 50 << "'>" << caption << "</text>\n</svg>\n";
    }
    {
        auto f = open_out(d / "sii.svg");
        const double W = 720, H = 300, T = std::max(1.0, r.sim_time_s);
        auto px = [&](double t) { return 50.0 + t / T * W; };
        auto py = [&](double s) { return 20.0 + H - s * H; };
        f << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W + 80 << "' height='" << H + 80
          << "' font-family='sans-serif' font-size='13'>\n";
        f << "<rect x='50' y='20' width='" << W << "' height='" << H << "' fill='none' stroke='#333'/>\n";
        f << "<line x1='50' x2='" << 50 + W << "' y1='" << py(0.14) << "' y2='" << py(0.14)
          << "' stroke='#e6a000' stroke-dasharray='6,4'/><text x='" << 55 + W << "' y='" << py(0.14) << "'>Tc 0.14</text>\n";
        f << "<line x1='50' x2='" << 50 + W << "' y1='" << py(0.54) << "' y2='" << py(0.54)
          << "' stroke='#d62728' stroke-dasharray='6,4'/><text x='" << 55 + W << "' y='" << py(0.54) << "'>Tp 0.54</text>\n";
        f << "<polyline fill='none' stroke='#1f5fbf' stroke-width='2' points='";
        for (const auto& s : r.sii) f << px(s.t) << "," << py(std::min(1.0, s.sii_true)) << " ";
        f << "'/>\n";
        f << "<text x='50' y='" << H + 45 << "'>" << r.name << ": SII (true zones) over time, 0 to " << T
          << " s; max " << r.metrics.max_sii_true << "</text>\n";
        f << "<text x='10' y='" << py(1.0) + 4 << "'>1</text><text x='10' y='" << py(0.0) << "'>0</text>\n</svg>\n";
    }
}

std::string summary_markdown(const std::vector<RunResult>& results) {
    std::ostringstream os;
    os << "| scenario | goal | collisions | time [s] | path [m] | min dist [m] | max SII | time SII>0.14 [s] | psych | phys | RTF |\n";
    os << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    char line[512];
    for (const auto& r : results) {
        const auto& m = r.metrics;
        std::snprintf(line, sizeof line, "| %s | %s | %d | %.1f | %.2f | %.2f | %.3f | %.1f | %s | %s | %.0fx |\n",
                      r.name.c_str(), r.reached_goal ? "yes" : "no", r.world_collisions, r.sim_time_s, m.path_length_m,
                      finite_or(m.min_centre_distance_m, -1.0), m.max_sii_true, m.time_above_comfort_true_s,
                      m.psych_violation ? "yes" : "no", m.phys_violation ? "yes" : "no", r.real_time_factor);
        os << line;
    }
    return os.str();
}

}  // namespace emonav::sim
