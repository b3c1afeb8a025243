// Inline definitions of emonav/nav/detail/people_stage.hpp, which includes this file at its end: not for direct use.
// The navigator's people stage.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/detail/people_stage.hpp"

#include <algorithm>
#include <cmath>

namespace emonav::nav::detail {

// A walker stays a walker until slower than this fraction of walker_speed (hysteresis against flicker
// between the grid's zones and the predicted ones).
inline constexpr double kWalkerHysteresis = 0.7;
inline constexpr std::size_t kReservePeople = 64;
// [s] a shrink outlives a person's absence from view this long (a short occlusion or tracking gap).
inline constexpr double kShrinkMemory = 2.0;
// [m] a return this much beyond a person's body radius from their centre is still theirs (a walking leg
// reaches about 0.35 m from the body centre, and the estimate lags a walker by about 0.1 m).
inline constexpr double kLegReach = 0.25;
// [m] a tracked person this near a remembered one is the same person, seen again.
inline constexpr double kSamePerson = 0.6;

EMONAV_INLINE proxemics::ProxemicsParams with_robot_radius(proxemics::ProxemicsParams p,
                                                           const core::Footprint& footprint) {
    p.robot_radius = footprint.circumscribed_radius();
    return p;
}

/// The tracker's parameters; with a detector, its legs count from the detector's decision threshold (the
/// model's calibrated one unless the detector's parameters set another).
EMONAV_INLINE perception::PeopleTrackerParams tracker_params(const NavigatorParams& params,
                                                             const std::optional<perception::RandomForest>& forest) {
    perception::PeopleTrackerParams p = params.tracker;
    if (forest)
        p.min_leg_probability =
            params.detector.leg_threshold ? *params.detector.leg_threshold : forest->decision_threshold();
    return p;
}

EMONAV_INLINE PeopleStage::PeopleStage(const NavigatorParams& params, std::optional<perception::RandomForest> forest)
    : params_(params),
      policy_(with_robot_radius(params.proxemics, params.footprint)),
      tracker_(tracker_params(params, forest)) {
    floor_ = policy_.safety_distance() + params_.recovery.safety_margin;
    if (forest) detector_.emplace(std::move(*forest), params_.detector);
    for (auto* v : {&people_, &standing_}) v->reserve(kReservePeople);
    person_beams_.reserve(4096);
    planned_.reserve(kReservePeople);
    zones_.reserve(kReservePeople);
    standing_radii_.reserve(kReservePeople);
    shrinks_.reserve(kReservePeople);
    walkers_.reserve(kReservePeople);
    walkers_next_.reserve(kReservePeople);
    remembered_.reserve(kReservePeople);
}

EMONAV_INLINE void PeopleStage::update(double t, const core::LaserScan* scan, const core::Pose2& sensor,
                                       const std::vector<proxemics::Person>* external) {
    if (external) {
        people_.assign(external->begin(), external->end());
    } else if (detector_ && scan) {
        const auto& legs = detector_->detect(*scan, sensor);
        const auto& tracked = tracker_.update(legs, t);
        people_.assign(tracked.begin(), tracked.end());
    } else if (!detector_) {
        people_.clear();
    }
    if (emotions_) emotions_->annotate(people_, t);
    if (!external && detector_ && scan) recall_remembered(t, *scan, sensor);
    annotate_and_predict(t);
    if (scan) mark_person_beams(*scan, sensor);
}

EMONAV_INLINE void PeopleStage::recall_remembered(double t, const core::LaserScan& scan, const core::Pose2& sensor) {
    const double standing_memory = params_.people_memory, walker_memory = params_.walker_memory;
    if (!(standing_memory > 0.0) && !(walker_memory > 0.0)) return;
    const auto tracked_now = [&](int id) {
        return std::any_of(people_.begin(), people_.end(), [&](const proxemics::Person& q) { return q.id == id; });
    };
    const auto remembered = [&](int id) {
        return std::any_of(remembered_.begin(), remembered_.end(),
                           [&](const Remembered& r) { return r.person.id == id; });
    };
    // Last tick's people (planned_ still holds them) whose tracks have ended: a standing person stays where
    // they stood, a walker walks on at their last velocity.
    for (const PlannedPerson& p : planned_) {
        if (p.person.id < 0 || tracked_now(p.person.id) || remembered(p.person.id)) continue;
        if (!((p.walker ? walker_memory : standing_memory) > 0.0)) continue;
        if (remembered_.size() >= kReservePeople) break;
        Remembered r;
        r.person = p.person;
        r.walker = p.walker;
        if (!p.walker) r.person.velocity = core::Vec2::Zero();
        r.last_seen_at = p.person.position;
        r.since = t;
        remembered_.push_back(r);
    }
    for (Remembered& r : remembered_) r.person.position = r.last_seen_at + r.person.velocity * (t - r.since);
    const auto forget = [&](const Remembered& r) {
        if (t - r.since > (r.walker ? walker_memory : standing_memory)) return true;
        for (const proxemics::Person& q : people_)
            if ((q.position - r.person.position).norm() < kSamePerson) return true;
        return seen_through(r.person.position, scan, sensor);
    };
    remembered_.erase(std::remove_if(remembered_.begin(), remembered_.end(), forget), remembered_.end());
    for (const Remembered& r : remembered_) people_.push_back(r.person);
}

EMONAV_INLINE bool PeopleStage::seen_through(const core::Vec2& p, const core::LaserScan& scan,
                                             const core::Pose2& sensor) const {
    if (scan.size() < 2) return false;
    const core::Vec2 local = sensor.to_local(p);
    const double distance = local.norm();
    if (!(distance < scan.range_max)) return false;
    const double bearing = std::atan2(local.y(), local.x());
    // The beam nearest the bearing: the angle from the first beam, turned the way the scan turns.
    double swept = std::fmod((bearing - scan.angle_min) * (scan.angle_increment > 0.0 ? 1.0 : -1.0), 2.0 * core::kPi);
    if (swept < 0.0) swept += 2.0 * core::kPi;
    const double index = swept / std::abs(scan.angle_increment);
    if (!(index <= static_cast<double>(scan.size()) - 0.5)) return false;  // outside the field of view
    const auto i = static_cast<std::size_t>(std::clamp(std::lround(index), 0L, static_cast<long>(scan.size()) - 1));
    const double r = scan.ranges[i];
    const bool no_return = !std::isnan(r) && (r > scan.range_max || std::isinf(r));
    return no_return || (scan.is_valid(i) && r > distance + params_.proxemics.body_radius);
}

EMONAV_INLINE void PeopleStage::mark_person_beams(const core::LaserScan& scan, const core::Pose2& sensor) {
    person_beams_.assign(scan.size(), 0);
    if (people_.empty()) return;
    const double reach = params_.proxemics.body_radius + kLegReach;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_valid(i)) continue;
        const core::Vec2 p = sensor.to_parent(scan.point(i));
        for (const proxemics::Person& person : people_)
            if ((person.position - p).squaredNorm() <= reach * reach) {
                person_beams_[i] = 1;
                break;
            }
    }
}

EMONAV_INLINE bool PeopleStage::was_walker(int id) const {
    return id >= 0 && std::find(walkers_.begin(), walkers_.end(), id) != walkers_.end();
}

EMONAV_INLINE void PeopleStage::annotate_and_predict(double t) {
    planned_.clear();
    zones_.clear();
    standing_.clear();
    standing_radii_.clear();
    walkers_next_.clear();
    const PredictionParams& pred = params_.prediction;
    for (const proxemics::Person& p : people_) {
        PlannedPerson pp;
        pp.person = p;
        pp.planned_radius = policy_.radius(p) + params_.zone_margin;
        pp.effective_radius = std::max(floor_, pp.planned_radius - shrink_of(p.id));
        pp.effective_radius = std::min(pp.effective_radius, pp.planned_radius);
        const double speed = p.velocity.norm();
        pp.walker = speed >= pred.walker_speed || (was_walker(p.id) && speed >= kWalkerHysteresis * pred.walker_speed);
        if (pp.walker && p.id >= 0) walkers_next_.push_back(p.id);
        if (pp.walker) pp.effective_radius += pred.walker_margin;
        planning::MovingZone z;
        z.id = p.id;
        z.position = p.position;
        z.velocity = pp.walker ? p.velocity : core::Vec2::Zero();
        z.radius = pp.effective_radius;
        z.growth = pp.walker ? pred.growth : 0.0;
        z.speed_error = pp.walker ? pred.speed_error : 0.0;
        z.front_time = pp.walker ? pred.front_time : 0.0;
        z.contact_radius = std::min(policy_.safety_distance(), z.radius);
        zones_.push_back(z);
        if (!pp.walker) {
            proxemics::Person still = p;
            still.velocity = core::Vec2::Zero();
            standing_.push_back(still);
            standing_radii_.push_back(pp.effective_radius);
        }
        planned_.push_back(pp);
    }
    std::swap(walkers_, walkers_next_);
    for (Shrink& s : shrinks_)
        if (find(s.id)) s.last_seen = t;
    shrinks_.erase(std::remove_if(shrinks_.begin(), shrinks_.end(),
                                  [&](const Shrink& s) { return t - s.last_seen > kShrinkMemory; }),
                   shrinks_.end());
}

EMONAV_INLINE PeopleStage::Shrink* PeopleStage::find_shrink(int id) {
    for (Shrink& s : shrinks_)
        if (s.id == id) return &s;
    return nullptr;
}

EMONAV_INLINE const PlannedPerson* PeopleStage::find(int id) const {
    for (const PlannedPerson& p : planned_)
        if (p.person.id == id) return &p;
    return nullptr;
}

EMONAV_INLINE double PeopleStage::shrink_of(int id) const {
    for (const Shrink& s : shrinks_)
        if (s.id == id) return s.metres;
    return 0.0;
}

EMONAV_INLINE bool PeopleStage::can_shrink(int id) const {
    const PlannedPerson* p = find(id);
    return p && p->effective_radius > floor_ + 1e-9;
}

EMONAV_INLINE bool PeopleStage::shrink(int id) {
    if (id < 0 || !can_shrink(id)) return false;
    const PlannedPerson* p = find(id);
    const double most = p->planned_radius - floor_;
    if (Shrink* s = find_shrink(id)) {
        s->metres = std::min(most, s->metres + params_.recovery.shrink_step);
        return true;
    }
    Shrink s;
    s.id = id;
    s.metres = std::min(most, params_.recovery.shrink_step);
    shrinks_.push_back(s);
    return true;
}

EMONAV_INLINE void PeopleStage::restore(int id) {
    shrinks_.erase(std::remove_if(shrinks_.begin(), shrinks_.end(), [&](const Shrink& s) { return s.id == id; }),
                   shrinks_.end());
}

}  // namespace emonav::nav::detail
