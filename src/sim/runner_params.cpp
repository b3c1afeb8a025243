// RunnerParams: names, validation and the scenario overrides.
#include <cmath>
#include <exception>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim {


std::string_view to_string(PeopleSource s) {
    return s == PeopleSource::detector ? "detector" : "ground_truth";
}

PeopleSource parse_people_source(std::string_view text, std::string_view where) {
    if (text == "ground_truth") return PeopleSource::ground_truth;
    if (text == "detector") return PeopleSource::detector;
    throw field_error(where, "people_source", text, "expected ground_truth or detector");
}

std::string_view to_string(LocalPlanner p) { return p == LocalPlanner::dwa ? "dwa" : "follower"; }

LocalPlanner parse_local_planner(std::string_view text, std::string_view where) {
    if (text == "follower") return LocalPlanner::follower;
    if (text == "dwa") return LocalPlanner::dwa;
    throw field_error(where, "local_planner", text, "expected follower or dwa");
}

void RunnerParams::validate() const {
    constexpr std::string_view self = "RunnerParams";
    auto pos = [&](double v, const char* f) { require(std::isfinite(v) && v > 0.0, self, f, v, "must be finite and > 0"); };
    auto nonneg = [&](double v, const char* f) { require(std::isfinite(v) && v >= 0.0, self, f, v, "must be finite and >= 0"); };
    require(std::isfinite(emotion_accuracy) && emotion_accuracy >= 0.0 && emotion_accuracy <= 1.0, self,
            "emotion_accuracy", emotion_accuracy, "must be in [0, 1]");
    nonneg(truth_position_std, "truth_position_std");
    pos(replan_period, "replan_period");
    nonneg(local_update_period, "local_update_period");
    pos(local_size, "local_size");
    pos(lookahead, "lookahead");
    pos(max_speed, "max_speed");
    pos(max_yaw_rate, "max_yaw_rate");
    pos(slow_radius, "slow_radius");
    nonneg(block_check_distance, "block_check_distance");
    nonneg(inflation_radius, "inflation_radius");
    pos(cost_scaling_factor, "cost_scaling_factor");
    pos(obstacle_range, "obstacle_range");
    nonneg(zone_margin, "zone_margin");
    pos(memory_limit_mib, "memory_limit_mib");
    proxemics.validate();
    social.validate();
    dijkstra.validate();
    dwa.validate();
}

void RunnerParams::apply_overrides(const std::map<std::string, std::string>& overrides, const std::string& source) {
    RunnerParams p = *this;
    for (const auto& entry : overrides) {
        // Named references, not structured bindings: C++17 lambdas cannot capture those (GCC allows it).
        const std::string& key = entry.first;
        const std::string& text = entry.second;
        double v = 0.0;
        std::size_t used = 0;
        bool numeric = true;
        try {
            v = std::stod(text, &used);
            numeric = used == text.size();
        } catch (const std::exception&) {
            numeric = false;
        }
        auto num = [&]() {
            if (!numeric) throw field_error(source, "overrides." + key, text, "must be a number");
            return v;
        };
        auto boolean = [&]() {
            if (text == "true") return true;
            if (text == "false") return false;
            throw field_error(source, "overrides." + key, text, "must be true or false");
        };
        // clang-format off
        if (key == "runner.max_speed") p.max_speed = num();
        else if (key == "runner.lookahead") p.lookahead = num();
        else if (key == "runner.replan_period") p.replan_period = num();
        else if (key == "runner.zone_margin") p.zone_margin = num();
        else if (key == "runner.inflation_radius") p.inflation_radius = num();
        else if (key == "runner.cost_scaling_factor") p.cost_scaling_factor = num();
        else if (key == "runner.truth_position_std") p.truth_position_std = num();
        else if (key == "runner.obstacle_range") p.obstacle_range = num();
        else if (key == "runner.local_size") p.local_size = num();
        else if (key == "runner.local_update_period") p.local_update_period = num();
        else if (key == "runner.emotion_accuracy") p.emotion_accuracy = num();
        else if (key == "runner.social_in_global_plan") p.social_in_global_plan = boolean();
        else if (key == "runner.memory_limit_mib") p.memory_limit_mib = num();
        else if (key == "runner.people_source") p.people_source = parse_people_source(text, source + ": overrides." + key);
        else if (key == "proxemics.happy_radius") p.proxemics.happy_radius = num();
        else if (key == "proxemics.neutral_radius") p.proxemics.neutral_radius = num();
        else if (key == "proxemics.angry_radius") p.proxemics.angry_radius = num();
        else if (key == "proxemics.child_extra") p.proxemics.child_extra = num();
        else if (key == "proxemics.elderly_extra") p.proxemics.elderly_extra = num();
        else if (key == "social.amplitude") p.social.amplitude = num();
        else if (key == "social.covariance") p.social.covariance = num();
        else if (key == "social.factor") p.social.factor = num();
        else if (key == "social.use_personal_zone") p.social.use_personal_zone = boolean();
        else if (key == "runner.local_planner") p.local_planner = parse_local_planner(text, source + ": overrides." + key);
        else if (key == "dwa.sim_time") p.dwa.sim_time = num();
        else if (key == "dwa.field_radius") p.dwa.field_radius = num();
        else if (key == "dwa.path_distance") p.dwa.weights.path_distance = num();
        else if (key == "dwa.goal_distance") p.dwa.weights.goal_distance = num();
        else if (key == "dwa.obstacle") p.dwa.weights.obstacle = num();
        else if (key == "dijkstra.neutral_cost") p.dijkstra.neutral_cost = num();
        else if (key == "dijkstra.cost_factor") p.dijkstra.cost_factor = num();
        else if (key == "dijkstra.use_astar") p.dijkstra.use_astar = boolean();
        else throw field_error(source, "overrides." + key, text, "unknown override (see docs/scenarios.md)");
        // clang-format on
    }
    try {
        p.validate();
    } catch (const Error& e) {
        throw Error(source + ": overrides: " + e.what());
    }
    *this = p;
}

}  // namespace emonav::sim
