// RunnerParams: names, validation and the scenario overrides.
#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/core/field_table.hpp"
#include "emonav/nav/navigator_fields.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim {

std::string_view to_string(PeopleSource s) { return s == PeopleSource::detector ? "detector" : "ground_truth"; }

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

namespace {

// Override keys of the first scenario files, kept as names of the navigator's fields.
std::string_view legacy_runner_key(std::string_view field) {
    if (field == "max_speed") return "follower.max_speed";
    if (field == "lookahead") return "follower.lookahead";
    if (field == "local_planner") return "local_controller";
    return field;
}

}  // namespace

void RunnerParams::apply_overrides(const std::map<std::string, std::string>& overrides, const std::string& source) {
    RunnerParams p = *this;
    const auto& fields = nav::navigator_fields();
    for (const auto& entry : overrides) {
        const std::string& key = entry.first;
        const std::string& text = entry.second;
        const std::string shown = "overrides." + key;
        const auto number = [&]() {
            double v = 0.0;
            if (core::detail::parse_number(text, v) != core::detail::NumberParse::ok)
                throw field_error(source, shown, text, "must be a number");
            return v;
        };
        // The runner's own fields, and the navigator's top-level fields under "runner.".
        if (key == "runner.people_source") {
            p.people_source = parse_people_source(text, source + ": " + shown);
            continue;
        }
        if (key == "runner.truth_position_std") p.truth_position_std = number();
        else if (key == "runner.emotion_accuracy") p.emotion_accuracy = number();
        else if (key == "runner.memory_limit_mib") p.memory_limit_mib = number();
        else if (key == "runner.obstacle_range") {
            // As scenario files have always used it: the raytrace range follows, 0.5 m further.
            p.navigator.obstacle_range = number();
            p.navigator.raytrace_range = p.navigator.obstacle_range + 0.5;
        } else {
            const std::string_view runner = "runner.";
            const std::string name = key.compare(0, runner.size(), runner) == 0
                                         ? std::string(legacy_runner_key(std::string_view(key).substr(runner.size())))
                                         : key;
            const auto* spec = core::find_field(fields, name);
            if (!spec) throw field_error(source, shown, text, "unknown override (see docs/scenarios.md)");
            try {
                core::set_field_from_text(*spec, p.navigator, text, source, shown);
            } catch (const Error& e) {
                const std::string message = e.what();
                if (message.compare(0, source.size(), source) == 0) throw;
                throw Error(source + ": " + shown + ": " + message);  // a choice's own message
            }
        }
    }
    try {
        p.validate();
    } catch (const Error& e) {
        throw Error(source + ": overrides: " + e.what());
    }
    *this = p;
}

}  // namespace emonav::sim
