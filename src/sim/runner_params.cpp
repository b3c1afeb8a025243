// RunnerParams: names, validation and the scenario overrides.
#include <algorithm>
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

LocalPlanner parse_local_planner(std::string_view text, std::string_view where) {
    if (text == "dwa") return LocalPlanner::dwa;
    if (text == "follower") return LocalPlanner::follower;
    throw field_error(where, "local_planner", text, "expected dwa or follower");
}

std::string_view to_string(EpisodeEnd e) {
    switch (e) {
        case EpisodeEnd::goal: return "goal";
        case EpisodeEnd::stuck: return "stuck";
        case EpisodeEnd::blocked: return "blocked";
        case EpisodeEnd::infeasible: return "infeasible";
        case EpisodeEnd::slow: return "slow";
    }
    return "slow";
}

void RunnerParams::validate() const {
    constexpr std::string_view self = "RunnerParams";
    require(std::isfinite(emotion_accuracy) && emotion_accuracy >= 0.0 && emotion_accuracy <= 1.0, self,
            "emotion_accuracy", emotion_accuracy, "must be in [0, 1]");
    require(std::isfinite(truth_position_std) && truth_position_std >= 0.0, self, "truth_position_std",
            truth_position_std, "must be finite and >= 0");
    require(std::isfinite(memory_limit_mib) && memory_limit_mib > 0.0, self, "memory_limit_mib", memory_limit_mib,
            "must be finite and > 0");
    navigator.validate();
}

nav::NavigatorParams navigator_params(const RunnerParams& params, const Scenario& sc) {
    nav::NavigatorParams p = params.navigator;
    p.footprint = core::Footprint::circle(sc.pepper.radius);
    p.goal_tolerance = sc.goal_tolerance;
    p.dwa.max_vel_x = std::min(p.dwa.max_vel_x, sc.pepper.max_linear);
    p.dwa.max_vel_trans = std::min(p.dwa.max_vel_trans, sc.pepper.max_linear);
    p.dwa.control_period = sc.control_dt();
    return p;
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
        if (key == "runner.max_speed") p.navigator.follower.max_speed = num();
        else if (key == "runner.lookahead") p.navigator.follower.lookahead = num();
        else if (key == "runner.replan_period") p.navigator.replan_period = num();
        else if (key == "runner.zone_margin") p.navigator.zone_margin = num();
        else if (key == "runner.inflation_radius") p.navigator.inflation_radius = num();
        else if (key == "runner.cost_scaling_factor") p.navigator.cost_scaling_factor = num();
        else if (key == "runner.truth_position_std") p.truth_position_std = num();
        else if (key == "runner.obstacle_range") {
            p.navigator.obstacle_range = num();
            p.navigator.raytrace_range = p.navigator.obstacle_range + 0.5;
        }
        else if (key == "runner.local_size") p.navigator.local_size = num();
        else if (key == "runner.local_update_period") p.navigator.local_update_period = num();
        else if (key == "runner.emotion_accuracy") p.emotion_accuracy = num();
        else if (key == "runner.people_memory") p.navigator.people_memory = num();
        else if (key == "runner.walker_memory") p.navigator.walker_memory = num();
        else if (key == "runner.social_in_global_plan") p.navigator.social_in_global_plan = boolean();
        else if (key == "runner.memory_limit_mib") p.memory_limit_mib = num();
        else if (key == "runner.people_source") p.people_source = parse_people_source(text, source + ": overrides." + key);
        else if (key == "proxemics.happy_radius") p.navigator.proxemics.happy_radius = num();
        else if (key == "proxemics.neutral_radius") p.navigator.proxemics.neutral_radius = num();
        else if (key == "proxemics.angry_radius") p.navigator.proxemics.angry_radius = num();
        else if (key == "proxemics.child_extra") p.navigator.proxemics.child_extra = num();
        else if (key == "proxemics.elderly_extra") p.navigator.proxemics.elderly_extra = num();
        else if (key == "social.amplitude") p.navigator.social.amplitude = num();
        else if (key == "social.covariance") p.navigator.social.covariance = num();
        else if (key == "social.factor") p.navigator.social.factor = num();
        else if (key == "social.use_personal_zone") p.navigator.social.use_personal_zone = boolean();
        else if (key == "runner.local_planner") p.navigator.local_controller = parse_local_planner(text, source + ": overrides." + key);
        else if (key == "dwa.sim_time") p.navigator.dwa.sim_time = num();
        else if (key == "dwa.field_radius") p.navigator.dwa.field_radius = num();
        else if (key == "dwa.path_distance") p.navigator.dwa.weights.path_distance = num();
        else if (key == "dwa.goal_distance") p.navigator.dwa.weights.goal_distance = num();
        else if (key == "dwa.obstacle") p.navigator.dwa.weights.obstacle = num();
        else if (key == "dijkstra.neutral_cost") p.navigator.dijkstra.neutral_cost = num();
        else if (key == "dijkstra.cost_factor") p.navigator.dijkstra.cost_factor = num();
        else if (key == "dijkstra.use_astar") p.navigator.dijkstra.use_astar = boolean();
        else if (key == "prediction.walker_speed") p.navigator.prediction.walker_speed = num();
        else if (key == "prediction.growth") p.navigator.prediction.growth = num();
        else if (key == "prediction.front_time") p.navigator.prediction.front_time = num();
        else if (key == "prediction.plan_horizon") p.navigator.prediction.plan_horizon = num();
        else if (key == "manners.slow_down") p.navigator.manners.slow_down = boolean();
        else if (key == "manners.near_speed") p.navigator.manners.near_speed = num();
        else if (key == "manners.slow_distance") p.navigator.manners.slow_distance = num();
        else if (key == "manners.keep_side") p.navigator.manners.keep_side = nav::parse_side(text, source + ": overrides." + key);
        else if (key == "manners.side_cost") p.navigator.manners.side_cost = num();
        else if (key == "recovery.wait_time") p.navigator.recovery.wait_time = num();
        else if (key == "recovery.backoff_time") p.navigator.recovery.backoff_time = num();
        else if (key == "recovery.shrink_step") p.navigator.recovery.shrink_step = num();
        else if (key == "recovery.shrink_period") p.navigator.recovery.shrink_period = num();
        else if (key == "safety.enabled") p.navigator.safety.enabled = boolean();
        else if (key == "safety.obstacle_margin") p.navigator.safety.obstacle_margin = num();
        else if (key == "safety.person_margin") p.navigator.safety.person_margin = num();
        else if (key == "safety.unmapped_margin") p.navigator.safety.unmapped_margin = num();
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
