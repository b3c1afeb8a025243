// RunResult -> report::ReplayData: what the loop recorded, arranged per tick for the replay page.
#include "emonav/sim/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

// The navigator's diagnostics: one entry per tick but the last, each range inside its log.
void require_diagnostics(const RunResult& r) {
    if (r.nav_log.empty()) return;
    require(r.nav_log.size() + 1 == r.ticks.size(), "replay_data", "nav_log.size()", r.nav_log.size(),
            "must be ticks.size() - 1 = " + std::to_string(r.ticks.size() - 1) + " (the last tick has none)");
    require(std::isfinite(r.local_horizon_s) && r.local_horizon_s >= 0.0, "replay_data", "local_horizon_s",
            r.local_horizon_s, "must be finite and >= 0");
    for (std::size_t k = 0; k < r.nav_log.size(); ++k) {
        const NavTickLog& n = r.nav_log[k];
        const std::string at = "nav_log[" + std::to_string(k) + "].";
        require(n.plan < r.plans.size(), "replay_data", at + "plan", n.plan,
                "must be < plans.size() = " + std::to_string(r.plans.size()));
        const std::size_t poses = r.trajectory_poses.size(), zones = r.zone_log.size();
        require(n.trajectory_begin <= n.trajectory_end && n.trajectory_end <= poses, "replay_data",
                at + "trajectory_end", n.trajectory_end,
                "must lie in [trajectory_begin, trajectory_poses.size() = " + std::to_string(poses) + "]");
        require(n.zones_begin <= n.zones_end && n.zones_end <= zones, "replay_data", at + "zones_end", n.zones_end,
                "must lie in [zones_begin, zone_log.size() = " + std::to_string(zones) + "]");
    }
}

// A predicted zone as the page draws it: where it is, the radius kept, and for a moving zone its centre
// every kReplayPredictionStep over the horizon, ending at the horizon.
report::ReplayTrack predicted_track(const planning::MovingZone& z, double horizon) {
    report::ReplayTrack tr;
    tr.position = z.position;
    tr.planned_radius = z.radius;
    if (z.velocity.isZero() || horizon <= 0.0) return tr;
    for (int i = 1; i * kReplayPredictionStep < horizon - 1e-9; ++i)
        tr.predicted.push_back(z.centre_at(i * kReplayPredictionStep));
    tr.predicted.push_back(z.centre_at(horizon));
    return tr;
}

// Tick k's plan, trajectory and tracks from the diagnostics (the last tick: those of the tick before).
void fill_diagnostics(const RunResult& r, std::size_t k, report::ReplayTick& tick) {
    const NavTickLog& n = r.nav_log[std::min(k, r.nav_log.size() - 1)];
    for (const core::Pose2& p : r.plans[n.plan].poses) tick.global_plan.push_back(p.position);
    const auto poses = r.trajectory_poses.begin();
    tick.local_trajectory.assign(poses + static_cast<std::ptrdiff_t>(n.trajectory_begin),
                                 poses + static_cast<std::ptrdiff_t>(n.trajectory_end));
    for (std::size_t z = n.zones_begin; z < n.zones_end; ++z)
        tick.tracks.push_back(predicted_track(r.zone_log[z], r.local_horizon_s));
}

}  // namespace

std::string outcome_line(const RunResult& r) {
    const auto& m = r.metrics;
    char nearest[48] = "nobody";
    if (std::isfinite(m.min_center_distance_m))
        std::snprintf(nearest, sizeof nearest, "%.2f m", m.min_center_distance_m);
    char line[320];
    std::snprintf(line, sizeof line,
                  "goal %s after %.1f s; path %.2f m; nearest person %s; max SII %.3f; %d collision%s",
                  r.reached_goal ? "reached" : "not reached", r.sim_time_s, m.path_length_m, nearest, m.max_sii_true,
                  r.world_collisions, r.world_collisions == 1 ? "" : "s");
    return line;
}

report::ReplayData replay_data(const RunResult& r) {
    require_logs(r);
    require_diagnostics(r);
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
        if (!r.nav_log.empty()) fill_diagnostics(r, k, tick);
    }
    return d;
}

}  // namespace emonav::sim
