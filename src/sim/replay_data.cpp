// RunResult -> report::ReplayData: what the loop recorded, arranged per tick for the replay page.
#include "emonav/sim/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace emonav::sim {

namespace {

void require_logs(const RunResult& r) {
    const std::size_t logged = r.ticks.size() * r.people_count;
    require(r.people_log.size() == logged, "replay_data", "people_log.size()", r.people_log.size(),
            "must be ticks.size() * people_count");
    require(r.planned_radius_log.size() == logged, "replay_data", "planned_radius_log.size()",
            r.planned_radius_log.size(), "must be ticks.size() * people_count");
    require(r.sii.size() == r.ticks.size(), "replay_data", "sii.size()", r.sii.size(), "must equal ticks.size()");
    require(r.true_radius.size() == r.people_count, "replay_data", "true_radius.size()", r.true_radius.size(),
            "must equal people_count");
    require(r.body_radius.size() == r.people_count, "replay_data", "body_radius.size()", r.body_radius.size(),
            "must equal people_count");
}

}  // namespace

std::string outcome_line(const RunResult& r) {
    const auto& m = r.metrics;
    char nearest[48] = "nobody";
    if (std::isfinite(m.min_center_distance_m)) std::snprintf(nearest, sizeof nearest, "%.2f m", m.min_center_distance_m);
    char line[320];
    std::snprintf(line, sizeof line, "goal %s after %.1f s; path %.2f m; nearest person %s; max SII %.3f; %d collision%s",
                  r.reached_goal ? "reached" : "not reached", r.sim_time_s, m.path_length_m, nearest, m.max_sii_true,
                  r.world_collisions, r.world_collisions == 1 ? "" : "s");
    return line;
}

report::ReplayData replay_data(const RunResult& r) {
    require_logs(r);
    report::ReplayData d;
    d.name = r.name;
    d.summary = outcome_line(r);
    d.bounds_min = r.bounds_min;
    d.bounds_max = r.bounds_max;
    d.outlines = r.outlines;
    d.has_goal = true;
    d.goal = r.goal;
    d.goal_tolerance = r.goal_tolerance;
    d.robot_radius = r.robot_radius;
    d.comfort_threshold = r.metrics.sii_comfort_threshold;
    d.safety_threshold = r.metrics.sii_safety_threshold;
    for (std::size_t i = 0; i < r.people_count && !r.ticks.empty(); ++i) {
        const proxemics::Person& p = r.person_at(0, i);
        d.people.push_back({p.id, p.emotion, p.age, r.true_radius[i], r.body_radius[i]});
    }
    d.ticks.resize(r.ticks.size());
    for (std::size_t k = 0; k < r.ticks.size(); ++k) {
        report::ReplayTick& tick = d.ticks[k];
        tick.t = r.ticks[k].t;
        tick.robot = r.ticks[k].robot;
        tick.sii = std::clamp(r.sii[k].sii_true, 0.0, 1.0);
        tick.collisions = r.ticks[k].collisions;
        tick.people.resize(r.people_count);
        for (std::size_t i = 0; i < r.people_count; ++i) {
            const proxemics::Person& p = r.person_at(k, i);
            tick.people[i] = {p.position, p.velocity, r.planned_radius_at(k, i)};
        }
    }
    return d;
}

}  // namespace emonav::sim
