// The replay's data: its checks, the events on its timeline and the distance to the nearest person.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/report/replay.hpp"

namespace emonav::report {

namespace {

constexpr const char* kWhere = "ReplayData";

std::string at_tick(std::size_t k, const char* field) { return "ticks[" + std::to_string(k) + "]." + field; }

std::string at_person(std::size_t k, std::size_t i, const char* field) {
    return "ticks[" + std::to_string(k) + "].people[" + std::to_string(i) + "]." + field;
}

void require_finite(const core::Vec2& p, const std::string& field) {
    require(p.allFinite(), kWhere, field, p.transpose(), "must be finite");
}

void require_finite(const core::Pose2& p, const std::string& field) {
    require(p.position.allFinite() && std::isfinite(p.yaw), kWhere, field, core::Vec2(p.position).transpose(),
            "must be finite (position and yaw)");
}

void require_radius(double r, const std::string& field, bool positive) {
    const bool ok = std::isfinite(r) && (positive ? r > 0.0 : r >= 0.0);
    require(ok, kWhere, field, r, positive ? "must be finite and > 0" : "must be finite and >= 0");
}

void validate_tick(const ReplayData& d, std::size_t k) {
    const ReplayTick& tick = d.ticks[k];
    require(std::isfinite(tick.t), kWhere, at_tick(k, "t"), tick.t, "must be finite");
    if (k > 0)
        require(tick.t > d.ticks[k - 1].t, kWhere, at_tick(k, "t"), tick.t, "must be above the previous tick's t");
    require_finite(tick.robot, at_tick(k, "robot"));
    require(std::isfinite(tick.sii) && tick.sii >= 0.0 && tick.sii <= 1.0, kWhere, at_tick(k, "sii"), tick.sii,
            "must lie in [0, 1]");
    require(tick.collisions >= 0, kWhere, at_tick(k, "collisions"), tick.collisions, "must be >= 0");
    if (k > 0)
        require(tick.collisions >= d.ticks[k - 1].collisions, kWhere, at_tick(k, "collisions"), tick.collisions,
                "must not decrease (a running count)");
    require(tick.people.size() == d.people.size(), kWhere, at_tick(k, "people.size()"), tick.people.size(),
            "must equal people.size() = " + std::to_string(d.people.size()));
    for (std::size_t i = 0; i < tick.people.size(); ++i) {
        const ReplayPersonState& s = tick.people[i];
        require_finite(s.position, at_person(k, i, "position"));
        require_finite(s.velocity, at_person(k, i, "velocity"));
        require_radius(s.planned_radius, at_person(k, i, "planned_radius"), false);
    }
    for (const core::Vec2& p : tick.global_plan) require_finite(p, at_tick(k, "global_plan"));
    for (const core::Pose2& p : tick.local_trajectory) require_finite(p, at_tick(k, "local_trajectory"));
    for (const ReplayTrack& tr : tick.tracks) {
        require_finite(tr.position, at_tick(k, "tracks.position"));
        require_radius(tr.planned_radius, at_tick(k, "tracks.planned_radius"), false);
        for (const core::Vec2& p : tr.predicted) require_finite(p, at_tick(k, "tracks.predicted"));
    }
}

}  // namespace

void ReplayData::validate() const {
    require_finite(bounds_min, "bounds_min");
    require_finite(bounds_max, "bounds_max");
    require(bounds_max.x() > bounds_min.x() && bounds_max.y() > bounds_min.y(), kWhere, "bounds_max",
            bounds_max.transpose(), "must lie above and right of bounds_min");
    for (std::size_t o = 0; o < outlines.size(); ++o)
        for (const core::Vec2& p : outlines[o]) require_finite(p, "outlines[" + std::to_string(o) + "]");
    if (has_goal) require_finite(goal, "goal");
    require_radius(goal_tolerance, "goal_tolerance", false);
    require_radius(robot_radius, "robot_radius", true);
    require(std::isfinite(comfort_threshold) && comfort_threshold >= 0.0 && comfort_threshold <= 1.0, kWhere,
            "comfort_threshold", comfort_threshold, "must lie in [0, 1]");
    require(std::isfinite(safety_threshold) && safety_threshold >= 0.0 && safety_threshold <= 1.0, kWhere,
            "safety_threshold", safety_threshold, "must lie in [0, 1]");
    for (std::size_t i = 0; i < people.size(); ++i) {
        const std::string p = "people[" + std::to_string(i) + "]";
        require_radius(people[i].true_radius, p + ".true_radius", false);
        require_radius(people[i].body_radius, p + ".body_radius", true);
        for (std::size_t j = 0; j < i; ++j)
            require(people[j].id != people[i].id, kWhere, p + ".id", people[i].id, "must be unique");
    }
    for (std::size_t k = 0; k < ticks.size(); ++k) validate_tick(*this, k);
}

std::string_view to_string(ReplayEventKind kind) {
    switch (kind) {
        case ReplayEventKind::zone_entry: return "zone_entry";
        case ReplayEventKind::contact: return "contact";
        case ReplayEventKind::collision: return "collision";
    }
    return "zone_entry";
}

std::vector<ReplayEvent> replay_events(const ReplayData& data) {
    data.validate();
    std::vector<ReplayEvent> events;
    std::vector<char> in_zone(data.people.size(), 0), touching(data.people.size(), 0);
    for (std::size_t k = 0; k < data.ticks.size(); ++k) {
        const ReplayTick& tick = data.ticks[k];
        std::size_t contacts_at = events.size();
        for (std::size_t i = 0; i < data.people.size(); ++i) {
            const double d = (tick.people[i].position - tick.robot.position).norm();
            const bool inside = d < data.people[i].true_radius;
            const bool touch = d - data.robot_radius - data.people[i].body_radius < 0.0;
            if (inside && !in_zone[i]) {
                events.insert(events.begin() + static_cast<std::ptrdiff_t>(contacts_at),
                              ReplayEvent{k, ReplayEventKind::zone_entry, static_cast<int>(i)});
                ++contacts_at;
            }
            if (touch && !touching[i]) events.push_back({k, ReplayEventKind::contact, static_cast<int>(i)});
            in_zone[i] = inside;
            touching[i] = touch;
        }
        const int before = k > 0 ? data.ticks[k - 1].collisions : 0;
        if (tick.collisions > before) events.push_back({k, ReplayEventKind::collision, -1});
    }
    return events;
}

double nearest_person_distance(const ReplayData& data, std::size_t tick) {
    require(tick < data.ticks.size(), kWhere, "tick", tick,
            "must be < ticks.size() = " + std::to_string(data.ticks.size()));
    const ReplayTick& t = data.ticks[tick];
    double best = std::numeric_limits<double>::infinity();
    for (const ReplayPersonState& p : t.people) best = std::min(best, (p.position - t.robot.position).norm());
    return best;
}

}  // namespace emonav::report
