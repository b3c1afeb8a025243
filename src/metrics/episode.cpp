// EpisodeRecorder: per-step accumulation of the episode metrics (see docs/metrics.md for definitions).
#include "emonav/metrics/episode.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace emonav::metrics {

void EpisodeParams::validate() const {
    const char* w = "EpisodeParams";
    require(goal.allFinite(), w, "goal", goal.transpose(), "must be finite");
    require(std::isfinite(goal_tolerance) && goal_tolerance > 0.0, w, "goal_tolerance", goal_tolerance,
            "must be finite and > 0");
    body_radii.validate();
    require(std::isfinite(intimate_radius) && intimate_radius > 0.0, w, "intimate_radius", intimate_radius,
            "must be finite and > 0");
    require(std::isfinite(personal_radius) && personal_radius > intimate_radius, w, "personal_radius", personal_radius,
            "must be finite and > intimate_radius");
    require(std::isfinite(social_radius) && social_radius > personal_radius, w, "social_radius", social_radius,
            "must be finite and > personal_radius");
    require(std::isfinite(collision_margin), w, "collision_margin", collision_margin, "must be finite");
    require(std::isfinite(still_speed) && still_speed >= 0.0, w, "still_speed", still_speed, "must be finite and >= 0");
    require(std::isfinite(still_yaw_rate) && still_yaw_rate >= 0.0, w, "still_yaw_rate", still_yaw_rate,
            "must be finite and >= 0");
    sii.validate();
    rmi.validate();
    robot.validate();
    personal_distances.validate();
}

EpisodeRecorder::EpisodeRecorder(const EpisodeParams& params)
    : params_((params.validate(), params)), clearance_(params.robot, params.clearance_backend) {
    tracks_.reserve(params_.reserve_people);
    scratch_.reserve(params_.reserve_people);
    if (params_.keep_sii_series) series_.reserve(params_.reserve_steps);
    reset();
}

void EpisodeRecorder::reset() {
    m_ = EpisodeMetrics{};
    m_.name = params_.name;
    m_.has_goal = params_.has_goal;
    m_.sii_comfort_threshold = params_.sii.comfort_threshold;
    m_.sii_safety_threshold = params_.sii.safety_threshold;
    m_.fixed_personal_distance = params_.sii.fixed_personal_distance;
    tracks_.clear();
    series_.clear();
    steps_ = 0;
    t_first_ = 0.0;
    std::fill(std::begin(t_hist_), std::end(t_hist_), 0.0);
    last_pose_ = core::Pose2();
    last_velocity_.setZero();
    last_acceleration_.setZero();
    accel_sum_ = jerk_sum_ = irregularity_sum_ = 0.0;
    accel_count_ = jerk_count_ = irregularity_count_ = 0;
    std::fill(std::begin(prev_above_), std::end(prev_above_), false);
    std::fill(std::begin(prev_any_zone_), std::end(prev_any_zone_), false);
    prev_collision_ = false;
}

EpisodeRecorder::PersonTrack* EpisodeRecorder::find_or_add(int id) {
    for (PersonTrack& tr : tracks_)
        if (tr.metrics.id == id) return &tr;
    tracks_.emplace_back();
    tracks_.back().metrics.id = id;
    tracks_.back().last_step = static_cast<std::size_t>(-1);
    return &tracks_.back();
}

StepMetrics EpisodeRecorder::record(double t, const core::Pose2& robot, const std::vector<proxemics::Person>& people) {
    scratch_.clear();
    for (const proxemics::Person& p : people) {
        // Non-finite positions/velocities are caught (with the person's id) by the main overload.
        scratch_.push_back(
            make_human_state(p, params_.personal_distances.lookup(p.emotion, p.age), params_.body_radii.lookup(p.age)));
    }
    return record(t, robot, scratch_.data(), scratch_.size());
}

StepMetrics EpisodeRecorder::record(double t, const core::Pose2& robot, const HumanState* people, std::size_t count) {
    validate_step(t, robot, people, count);  // nothing is changed before this
    const std::size_t k = steps_;
    const double dt = k > 0 ? t - t_hist_[0] : 0.0;
    if (k > 0) credit_interval(k, dt);
    const core::Vec2 robot_velocity = record_motion(t, robot, k, dt);
    if (params_.has_goal) record_goal(t, robot);
    StepMetrics out;
    bool any[4] = {false, false, false, false};
    for (std::size_t i = 0; i < count; ++i) record_person(people[i], robot, k, out, any);
    if (count > 0) out.rmi = rmi(robot.position, robot_velocity, people, count, params_.rmi);
    fold_step(out);
    remember_step(out, any);
    if (params_.keep_sii_series) series_.push_back({t, out.sii_true, out.sii_fixed});
    last_pose_ = robot;
    ++steps_;
    return out;
}

void EpisodeRecorder::validate_step(double t, const core::Pose2& robot, const HumanState* people,
                                    std::size_t count) const {
    const char* w = "EpisodeRecorder";
    require(std::isfinite(t), w, "t", t, "must be finite");
    if (steps_ > 0) require(t > t_hist_[0], w, "t", t, "must be greater than the previous step's t");
    robot.validate("EpisodeRecorder robot pose");
    require(count == 0 || people != nullptr, w, "people", "null", "null pointer with count > 0");
    for (std::size_t i = 0; i < count; ++i) {
        if (!people[i].position.allFinite() || !people[i].velocity.allFinite() ||
            !std::isfinite(people[i].personal_distance) || !(people[i].personal_distance > 0.0) ||
            !std::isfinite(people[i].body_radius) || !(people[i].body_radius > 0.0))
            people[i].validate("EpisodeRecorder person " + std::to_string(people[i].id));
        for (std::size_t j = 0; j < i; ++j)
            require(people[j].id != people[i].id, w, "person id", people[i].id, "duplicate within one step");
    }
}

void EpisodeRecorder::credit_interval(std::size_t k, double dt) {
    if (prev_above_[0]) m_.time_above_comfort_true_s += dt;
    if (prev_above_[1]) m_.time_above_safety_true_s += dt;
    if (prev_above_[2]) m_.time_above_comfort_fixed_s += dt;
    if (prev_above_[3]) m_.time_above_safety_fixed_s += dt;
    if (prev_any_zone_[0]) m_.intimate.time_s += dt;
    if (prev_any_zone_[1]) m_.personal.time_s += dt;
    if (prev_any_zone_[2]) m_.social.time_s += dt;
    if (prev_any_zone_[3]) m_.true_zone.time_s += dt;
    if (prev_collision_) m_.time_in_collision_s += dt;
    for (PersonTrack& tr : tracks_) {
        if (tr.last_step != k - 1) continue;
        if (tr.in_intimate) tr.metrics.intimate.time_s += dt;
        if (tr.in_personal) tr.metrics.personal.time_s += dt;
        if (tr.in_social) tr.metrics.social.time_s += dt;
        if (tr.in_true) tr.metrics.true_zone.time_s += dt;
    }
}

core::Vec2 EpisodeRecorder::record_motion(double t, const core::Pose2& robot, std::size_t k, double dt) {
    // Finite differences of the positions (midpoint rule); t_hist_ shifts in t first.
    for (int i = 3; i > 0; --i) t_hist_[i] = t_hist_[i - 1];
    t_hist_[0] = t;
    if (k == 0) {
        t_first_ = t;
        return core::Vec2::Zero();
    }
    const core::Vec2 step = robot.position - last_pose_.position;
    const double len = step.norm();
    m_.path_length_m += len;
    const core::Vec2 v = step / dt;
    const double speed = len / dt;
    m_.max_speed = std::max(m_.max_speed, speed);
    const double dyaw = core::angle_diff(robot.yaw, last_pose_.yaw);
    m_.heading_change_rad += std::abs(dyaw);
    if (speed < params_.still_speed && std::abs(dyaw) / dt < params_.still_yaw_rate) m_.time_not_moving_s += dt;
    if (k >= 2) {
        const core::Vec2 a = (v - last_velocity_) / (0.5 * (t_hist_[0] - t_hist_[2]));
        const double am = a.norm();
        m_.max_acceleration = std::max(m_.max_acceleration, am);
        accel_sum_ += am;
        ++accel_count_;
        if (k >= 3) {
            const double spacing = 0.25 * (t_hist_[0] + t_hist_[1] - t_hist_[2] - t_hist_[3]);
            const double jm = ((a - last_acceleration_) / spacing).norm();
            m_.max_jerk = std::max(m_.max_jerk, jm);
            jerk_sum_ += jm;
            ++jerk_count_;
        }
        last_acceleration_ = a;
    }
    last_velocity_ = v;
    return last_velocity_;
}

void EpisodeRecorder::record_goal(double t, const core::Pose2& robot) {
    const core::Vec2 to_goal = params_.goal - robot.position;
    const double gd = to_goal.norm();
    m_.final_goal_distance_m = gd;
    if (!m_.reached_goal && gd <= params_.goal_tolerance) {
        m_.reached_goal = true;
        m_.time_to_goal_s = t - t_first_;
    }
    if (gd > params_.goal_tolerance) {
        irregularity_sum_ += std::abs(core::angle_diff(robot.yaw, std::atan2(to_goal.y(), to_goal.x())));
        ++irregularity_count_;
    }
}

void EpisodeRecorder::record_person(const HumanState& h, const core::Pose2& robot, std::size_t k, StepMetrics& out,
                                    bool (&any)[4]) {
    PersonTrack& tr = *find_or_add(h.id);
    const bool seen_before = k > 0 && tr.last_step == k - 1;
    if (!seen_before) tr.in_intimate = tr.in_personal = tr.in_social = tr.in_true = tr.colliding = false;
    PersonMetrics& pm = tr.metrics;
    pm.emotion = h.emotion;
    pm.age = h.age;
    pm.personal_distance = h.personal_distance;
    pm.body_radius = h.body_radius;

    const double d = (h.position - robot.position).norm();
    const double s_true = sii_gaussian(d, h.personal_distance);
    const double s_fixed = sii_gaussian(d, params_.sii.fixed_personal_distance);
    const Clearance c = clearance_.query(robot, h.position, h.body_radius);
    const bool colliding = c.distance < params_.collision_margin;

    pm.min_center_distance = std::min(pm.min_center_distance, d);
    pm.min_surface_distance = std::min(pm.min_surface_distance, c.distance);
    pm.max_sii_true = std::max(pm.max_sii_true, s_true);
    pm.max_sii_fixed = std::max(pm.max_sii_fixed, s_fixed);

    const bool in[4] = {d < params_.intimate_radius, d < params_.personal_radius, d < params_.social_radius,
                        d < h.personal_distance};
    bool* was[4] = {&tr.in_intimate, &tr.in_personal, &tr.in_social, &tr.in_true};
    ZoneStats* person_zone[4] = {&pm.intimate, &pm.personal, &pm.social, &pm.true_zone};
    ZoneStats* total_zone[4] = {&m_.intimate, &m_.personal, &m_.social, &m_.true_zone};
    for (int z = 0; z < 4; ++z) {
        if (in[z] && !*was[z]) {
            ++person_zone[z]->entries;
            ++total_zone[z]->entries;
        }
        *was[z] = in[z];
        any[z] = any[z] || in[z];
    }
    if (colliding && !tr.colliding) {
        ++pm.collisions;
        ++m_.collisions;
    }
    tr.colliding = colliding;
    tr.last_step = k;

    out.sii_true = std::max(out.sii_true, s_true);
    out.sii_fixed = std::max(out.sii_fixed, s_fixed);
    out.min_center_distance = std::min(out.min_center_distance, d);
    out.min_surface_distance = std::min(out.min_surface_distance, c.distance);
    out.collision = out.collision || colliding;
}

void EpisodeRecorder::fold_step(const StepMetrics& out) {
    m_.max_sii_true = std::max(m_.max_sii_true, out.sii_true);
    m_.max_sii_fixed = std::max(m_.max_sii_fixed, out.sii_fixed);
    m_.max_rmi = std::max(m_.max_rmi, out.rmi);
    m_.min_center_distance_m = std::min(m_.min_center_distance_m, out.min_center_distance);
    m_.min_surface_distance_m = std::min(m_.min_surface_distance_m, out.min_surface_distance);
    if (out.sii_true > params_.sii.comfort_threshold) m_.psych_violation = true;
    if (out.sii_true > params_.sii.safety_threshold || out.min_surface_distance < 0.0) m_.phys_violation = true;
}

void EpisodeRecorder::remember_step(const StepMetrics& out, const bool (&any)[4]) {
    prev_above_[0] = out.sii_true > params_.sii.comfort_threshold;
    prev_above_[1] = out.sii_true > params_.sii.safety_threshold;
    prev_above_[2] = out.sii_fixed > params_.sii.comfort_threshold;
    prev_above_[3] = out.sii_fixed > params_.sii.safety_threshold;
    for (int z = 0; z < 4; ++z) prev_any_zone_[z] = any[z];
    prev_collision_ = out.collision;
}

EpisodeMetrics EpisodeRecorder::metrics() const {
    EpisodeMetrics out = m_;
    out.steps = steps_;
    out.duration_s = steps_ > 0 ? t_hist_[0] - t_first_ : 0.0;
    out.mean_speed = out.duration_s > 0.0 ? out.path_length_m / out.duration_s : 0.0;
    out.mean_acceleration = accel_count_ > 0 ? accel_sum_ / static_cast<double>(accel_count_) : 0.0;
    out.mean_jerk = jerk_count_ > 0 ? jerk_sum_ / static_cast<double>(jerk_count_) : 0.0;
    if (irregularity_count_ > 0)
        out.path_irregularity_rad = irregularity_sum_ / static_cast<double>(irregularity_count_);
    else if (params_.has_goal && steps_ > 0) out.path_irregularity_rad = 0.0;
    out.people.clear();
    out.people.reserve(tracks_.size());
    for (const PersonTrack& tr : tracks_) out.people.push_back(tr.metrics);
    return out;
}

}  // namespace emonav::metrics
