// JSON output of episode metrics with nlohmann_json (private to the library).
#include "emonav/metrics/metrics_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace emonav::metrics {
namespace {

nlohmann::ordered_json number(double v) {
    if (!std::isfinite(v)) return nullptr;
    return v;
}

nlohmann::ordered_json zone(const ZoneStats& z) {
    nlohmann::ordered_json j;
    j["entries"] = z.entries;
    j["time_s"] = number(z.time_s);
    return j;
}

nlohmann::ordered_json episode_json(const EpisodeMetrics& m) {
    nlohmann::ordered_json j;
    j["name"] = m.name;
    j["reached_goal"] = m.reached_goal;
    j["collisions"] = m.collisions;
    j["time_s"] = number(m.duration_s);
    j["time_to_goal_s"] = number(m.time_to_goal_s);
    j["path_length_m"] = number(m.path_length_m);
    j["min_center_distance_m"] = number(m.min_center_distance_m);
    j["min_surface_distance_m"] = number(m.min_surface_distance_m);
    j["max_sii"] = number(m.max_sii_true);
    j["max_sii_fixed"] = number(m.max_sii_fixed);
    j["sii_threshold"] = number(m.sii_comfort_threshold);
    j["sii_safety_threshold"] = number(m.sii_safety_threshold);
    j["time_above_sii_threshold_s"] = number(m.time_above_comfort_true_s);
    j["psych_violation"] = m.psych_violation;
    j["phys_violation"] = m.phys_violation;
    j["steps"] = m.steps;
    j["has_goal"] = m.has_goal;
    j["final_goal_distance_m"] = number(m.final_goal_distance_m);
    j["time_in_collision_s"] = number(m.time_in_collision_s);
    j["fixed_personal_distance_m"] = number(m.fixed_personal_distance);
    j["time_above_safety_true_s"] = number(m.time_above_safety_true_s);
    j["time_above_comfort_fixed_s"] = number(m.time_above_comfort_fixed_s);
    j["time_above_safety_fixed_s"] = number(m.time_above_safety_fixed_s);
    j["max_rmi"] = number(m.max_rmi);
    j["intimate_zone"] = zone(m.intimate);
    j["personal_zone"] = zone(m.personal);
    j["social_zone"] = zone(m.social);
    j["true_personal_zone"] = zone(m.true_zone);
    j["path_irregularity_rad"] = number(m.path_irregularity_rad);
    j["heading_change_rad"] = number(m.heading_change_rad);
    j["mean_speed_mps"] = number(m.mean_speed);
    j["max_speed_mps"] = number(m.max_speed);
    j["mean_acceleration_mps2"] = number(m.mean_acceleration);
    j["max_acceleration_mps2"] = number(m.max_acceleration);
    j["mean_jerk_mps3"] = number(m.mean_jerk);
    j["max_jerk_mps3"] = number(m.max_jerk);
    j["time_not_moving_s"] = number(m.time_not_moving_s);
    nlohmann::ordered_json people = nlohmann::ordered_json::array();
    for (const PersonMetrics& p : m.people) {
        nlohmann::ordered_json q;
        q["id"] = p.id;
        q["emotion"] = std::string(proxemics::to_string(p.emotion));
        q["age"] = std::string(proxemics::to_string(p.age));
        q["personal_distance_m"] = number(p.personal_distance);
        q["body_radius_m"] = number(p.body_radius);
        q["min_center_distance_m"] = number(p.min_center_distance);
        q["min_surface_distance_m"] = number(p.min_surface_distance);
        q["max_sii"] = number(p.max_sii_true);
        q["max_sii_fixed"] = number(p.max_sii_fixed);
        q["collisions"] = p.collisions;
        q["intimate_zone"] = zone(p.intimate);
        q["personal_zone"] = zone(p.personal);
        q["social_zone"] = zone(p.social);
        q["true_personal_zone"] = zone(p.true_zone);
        people.push_back(std::move(q));
    }
    j["people"] = std::move(people);
    return j;
}

}  // namespace

std::string to_json(const EpisodeMetrics& m, int indent) { return episode_json(m).dump(indent); }

std::string to_json(const std::vector<EpisodeMetrics>& episodes, int indent) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const EpisodeMetrics& m : episodes) a.push_back(episode_json(m));
    return a.dump(indent);
}

}  // namespace emonav::metrics
