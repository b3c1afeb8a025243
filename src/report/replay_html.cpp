// The replay page: the data as compact JSON (columns per field, positions in mm), dropped into the page
// skeleton with the embedded style and script.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "emonav/core/error.hpp"
#include "emonav/report/palette.hpp"
#include "emonav/report/replay.hpp"
#include "emonav/report/svg.hpp"
#include "replay_assets.hpp"

namespace emonav::report {

namespace {

using Json = nlohmann::ordered_json;

/// `v` rounded to `decimals` digits (nlohmann then prints the shortest text that round-trips), -0 -> 0.
double rounded(double v, int decimals) {
    const double scale = std::pow(10.0, decimals);
    const double r = std::round(v * scale) / scale;
    return r == 0.0 ? 0.0 : r;
}

constexpr int kMetres = 3;  // mm
constexpr int kAngle = 3;   // mrad
constexpr int kIndex = 4;   // SII

Json flat_points(const std::vector<core::Vec2>& points) {
    Json out = Json::array();
    for (const core::Vec2& p : points) {
        out.push_back(rounded(p.x(), kMetres));
        out.push_back(rounded(p.y(), kMetres));
    }
    return out;
}

Json flat_poses(const std::vector<core::Pose2>& poses) {
    Json out = Json::array();
    for (const core::Pose2& p : poses) {
        out.push_back(rounded(p.x(), kMetres));
        out.push_back(rounded(p.y(), kMetres));
        out.push_back(rounded(p.yaw, kAngle));
    }
    return out;
}

/// [m] a plan's or trajectory's point is left out of the page when the polyline without it stays this
/// close to it (the page's own precision): a DWA arc of 35 poses needs about 5, a straight one 2.
constexpr double kThinTolerance = 1e-3;

double segment_distance(const core::Vec2& p, const core::Vec2& a, const core::Vec2& b) {
    const core::Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + ab * u - p).norm();
}

/// Which points Douglas-Peucker keeps at kThinTolerance: the first, the last, and every point farther than
/// that from the polyline of the kept ones.
std::vector<char> thinned(const std::vector<core::Vec2>& p) {
    std::vector<char> keep(p.size(), p.size() <= 2 ? 1 : 0);
    if (p.size() <= 2) return keep;
    keep.front() = keep.back() = 1;
    std::vector<std::pair<std::size_t, std::size_t>> todo{{0, p.size() - 1}};
    while (!todo.empty()) {
        const auto [a, b] = todo.back();
        todo.pop_back();
        double worst = 0.0;
        std::size_t at = a;
        for (std::size_t i = a + 1; i < b; ++i)
            if (const double d = segment_distance(p[i], p[a], p[b]); d > worst) {
                worst = d;
                at = i;
            }
        if (worst <= kThinTolerance) continue;
        keep[at] = 1;
        todo.push_back({a, at});
        todo.push_back({at, b});
    }
    return keep;
}

Json thinned_points(const std::vector<core::Vec2>& points) {
    const std::vector<char> keep = thinned(points);
    std::vector<core::Vec2> kept;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (keep[i]) kept.push_back(points[i]);
    return flat_points(kept);
}

Json thinned_poses(const std::vector<core::Pose2>& poses) {
    std::vector<core::Vec2> positions;
    for (const core::Pose2& p : poses) positions.push_back(p.position);
    const std::vector<char> keep = thinned(positions);
    std::vector<core::Pose2> kept;
    for (std::size_t i = 0; i < poses.size(); ++i)
        if (keep[i]) kept.push_back(poses[i]);
    return flat_poses(kept);
}

bool same(const core::Vec2& a, const core::Vec2& b) { return a == b; }
bool same(const core::Pose2& a, const core::Pose2& b) { return a.position == b.position && a.yaw == b.yaw; }

/// Per-tick paths stored once per run of identical consecutive paths: {"paths": [...], "tick_path": [i | -1]}.
template <typename Path, typename Flatten>
Json deduplicated(const std::vector<ReplayTick>& ticks, Path ReplayTick::*member, Flatten flatten) {
    Json paths = Json::array(), index = Json::array();
    const Path* last = nullptr;
    for (const ReplayTick& tick : ticks) {
        const Path& path = tick.*member;
        if (path.empty()) {
            index.push_back(-1);
            continue;
        }
        const auto equal = [](const auto& a, const auto& b) { return same(a, b); };
        if (!last || !(path.size() == last->size() && std::equal(path.begin(), path.end(), last->begin(), equal))) {
            paths.push_back(flatten(path));
            last = &path;
        }
        index.push_back(static_cast<int>(paths.size()) - 1);
    }
    return Json{{"paths", paths}, {"tick_path", index}};
}

Json colours() {
    Json c;
    for (proxemics::Emotion e : {proxemics::Emotion::happy, proxemics::Emotion::neutral, proxemics::Emotion::angry,
                                 proxemics::Emotion::unknown})
        c[std::string(proxemics::to_string(e))] = palette::emotion(e);
    c["robot"] = palette::robot;
    c["global_plan"] = palette::global_plan;
    c["local_trajectory"] = palette::local_trajectory;
    c["predicted"] = palette::predicted;
    c["planned_zone"] = palette::planned_zone;
    c["comfort"] = palette::comfort;
    c["safety"] = palette::safety;
    c["start"] = palette::start;
    c["goal"] = palette::goal;
    c["grey"] = palette::grey;
    return c;
}

Json people_json(const ReplayData& d) {
    Json people = Json::array();
    for (std::size_t i = 0; i < d.people.size(); ++i) {
        const ReplayPerson& p = d.people[i];
        Json x = Json::array(), y = Json::array(), vx = Json::array(), vy = Json::array(), planned = Json::array();
        for (const ReplayTick& tick : d.ticks) {
            const ReplayPersonState& s = tick.people[i];
            x.push_back(rounded(s.position.x(), kMetres));
            y.push_back(rounded(s.position.y(), kMetres));
            vx.push_back(rounded(s.velocity.x(), kMetres));
            vy.push_back(rounded(s.velocity.y(), kMetres));
            planned.push_back(rounded(s.planned_radius, kMetres));
        }
        people.push_back(Json{{"id", p.id},
                              {"emotion", proxemics::to_string(p.emotion)},
                              {"age", proxemics::to_string(p.age)},
                              {"true_radius", rounded(p.true_radius, kMetres)},
                              {"body_radius", rounded(p.body_radius, kMetres)},
                              {"x", x},
                              {"y", y},
                              {"vx", vx},
                              {"vy", vy},
                              {"planned", planned}});
    }
    return people;
}

Json tracks_json(const ReplayData& d) {
    bool any = false;
    for (const ReplayTick& tick : d.ticks) any = any || !tick.tracks.empty();
    Json out = Json::array();
    if (!any) return out;  // not recorded: an empty array, not one empty list per tick
    for (const ReplayTick& tick : d.ticks) {
        Json list = Json::array();
        for (const ReplayTrack& tr : tick.tracks)
            list.push_back(Json::array({rounded(tr.position.x(), kMetres), rounded(tr.position.y(), kMetres),
                                        rounded(tr.planned_radius, kMetres), flat_points(tr.predicted)}));
        out.push_back(list);
    }
    return out;
}

Json data_json(const ReplayData& d) {
    Json j;
    j["format"] = "emonav-replay 1";
    j["name"] = d.name;
    j["summary"] = d.summary;
    j["bounds"] = Json::array({rounded(d.bounds_min.x(), kMetres), rounded(d.bounds_min.y(), kMetres),
                               rounded(d.bounds_max.x(), kMetres), rounded(d.bounds_max.y(), kMetres)});
    Json outlines = Json::array();
    for (const auto& o : d.outlines) outlines.push_back(flat_points(o));
    j["outlines"] = outlines;
    j["goal"] = d.has_goal ? Json::array({rounded(d.goal.x(), kMetres), rounded(d.goal.y(), kMetres)}) : Json(nullptr);
    j["goal_tolerance"] = rounded(d.goal_tolerance, kMetres);
    j["robot_radius"] = rounded(d.robot_radius, kMetres);
    j["thresholds"] = Json{{"comfort", d.comfort_threshold}, {"safety", d.safety_threshold}};
    j["colours"] = colours();
    Json t = Json::array(), x = Json::array(), y = Json::array(), yaw = Json::array(), sii = Json::array(),
         nearest = Json::array(), collisions = Json::array();
    for (std::size_t k = 0; k < d.ticks.size(); ++k) {
        const ReplayTick& tick = d.ticks[k];
        t.push_back(rounded(tick.t, kMetres));
        x.push_back(rounded(tick.robot.x(), kMetres));
        y.push_back(rounded(tick.robot.y(), kMetres));
        yaw.push_back(rounded(tick.robot.yaw, kAngle));
        sii.push_back(rounded(tick.sii, kIndex));
        const double n = nearest_person_distance(d, k);
        nearest.push_back(std::isfinite(n) ? Json(rounded(n, kMetres)) : Json(nullptr));
        collisions.push_back(tick.collisions);
    }
    j["t"] = t;
    j["robot"] = Json{{"x", x}, {"y", y}, {"yaw", yaw}};
    j["sii"] = sii;
    j["nearest"] = nearest;
    j["collisions"] = collisions;
    j["people"] = people_json(d);
    j["global_plans"] = deduplicated(d.ticks, &ReplayTick::global_plan, thinned_points);
    j["local_trajectories"] = deduplicated(d.ticks, &ReplayTick::local_trajectory, thinned_poses);
    j["tracks"] = tracks_json(d);
    Json events = Json::array();
    for (const ReplayEvent& e : replay_events(d))
        events.push_back(Json{{"tick", e.tick}, {"kind", to_string(e.kind)}, {"person", e.person}});
    j["events"] = events;
    return j;
}

/// JSON text safe inside <script>: every '<' written as \u003c (valid only inside strings, where JSON
/// allows the escape), so no "</script>" or "<!--" can end or confuse the element.
std::string script_safe(const std::string& json) {
    std::string out;
    out.reserve(json.size());
    for (char c : json) {
        if (c == '<') out += "\\u003c";
        else out += c;
    }
    return out;
}

/// `page` with each {{KEY}} replaced, in one pass (replacements are not scanned again).
std::string fill_template(std::string_view page, const std::vector<std::pair<std::string_view, std::string>>& values) {
    std::string out;
    std::size_t i = 0;
    while (i < page.size()) {
        const std::size_t open = page.find("{{", i);
        if (open == std::string_view::npos) {
            out.append(page.substr(i));
            break;
        }
        const std::size_t close = page.find("}}", open + 2);
        if (close == std::string_view::npos)
            throw Error("replay page template: unterminated {{ at " + std::to_string(open));
        out.append(page.substr(i, open - i));
        const std::string_view key = page.substr(open + 2, close - open - 2);
        bool found = false;
        for (const auto& [k, v] : values)
            if (k == key) {
                out.append(v);
                found = true;
                break;
            }
        if (!found) throw Error("replay page template: unknown key {{" + std::string(key) + "}}");
        i = close + 2;
    }
    return out;
}

}  // namespace

std::string replay_html(const ReplayData& data) {
    data.validate();
    const std::string json = script_safe(data_json(data).dump(-1, ' ', false, Json::error_handler_t::replace));
    return fill_template(detail::kReplayPage, {{"TITLE", xml_escape(data.name + ": emonav replay")},
                                               {"STYLE", std::string(detail::kReplayStyle)},
                                               {"DATA", json},
                                               {"SCRIPT", std::string(detail::kReplayScript)}});
}

}  // namespace emonav::report
