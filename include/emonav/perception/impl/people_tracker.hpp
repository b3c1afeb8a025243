// Inline definitions of emonav/perception/people_tracker.hpp, which includes this file at its end: not for direct use.
// PeopleTracker: constant-velocity Kalman filter, gated GNN association of legs to people, life cycle.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/perception/people_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace emonav::perception {
namespace detail {
inline constexpr double kForbidden = 1e9;  // cost of a gated-out pair

EMONAV_INLINE bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace detail

EMONAV_INLINE void PeopleTrackerParams::validate() const {
    constexpr std::string_view s = "PeopleTrackerParams";
    require(min_leg_probability >= 0.0 && min_leg_probability <= 1.0, s, "min_leg_probability", min_leg_probability,
            "must lie in [0, 1]");
    require(max_legs >= 2, s, "max_legs", max_legs, "must be >= 2");
    require(detail::positive_finite(max_leg_pairing_distance), s, "max_leg_pairing_distance", max_leg_pairing_distance,
            "must be finite and > 0 [m]");
    require(detail::positive_finite(measurement_std), s, "measurement_std", measurement_std,
            "must be finite and > 0 [m]");
    require(std::isfinite(single_leg_std) && single_leg_std >= 0.0, s, "single_leg_std", single_leg_std,
            "must be finite and >= 0 [m]");
    require(std::isfinite(association_std) && association_std >= 0.0, s, "association_std", association_std,
            "must be finite and >= 0 [m]");
    require(detail::positive_finite(gate), s, "gate", gate, "must be finite and > 0");
    require(std::isfinite(acceleration_std) && acceleration_std >= 0.0, s, "acceleration_std", acceleration_std,
            "must be finite and >= 0 [m/s^2]");
    require(detail::positive_finite(initial_velocity_std), s, "initial_velocity_std", initial_velocity_std,
            "must be finite and > 0 [m/s]");
    require(confirm_hits >= 1, s, "confirm_hits", confirm_hits, "must be >= 1");
    require(detail::positive_finite(max_missed_time), s, "max_missed_time", max_missed_time,
            "must be finite and > 0 [s]");
    require(detail::positive_finite(max_position_std), s, "max_position_std", max_position_std,
            "must be finite and > 0 [m]");
    require(std::isfinite(birth_exclusion_radius) && birth_exclusion_radius >= 0.0, s, "birth_exclusion_radius",
            birth_exclusion_radius, "must be finite and >= 0 [m]");
    require(single_leg_birth_probability >= 0.0 && single_leg_birth_probability <= 1.0, s,
            "single_leg_birth_probability", single_leg_birth_probability, "must lie in [0, 1]");
    require(confidence_rate >= 0.0 && confidence_rate <= 1.0, s, "confidence_rate", confidence_rate,
            "must lie in [0, 1]");
}

EMONAV_INLINE PeopleTracker::PeopleTracker(const PeopleTrackerParams& params) : params_(params) {
    params_.validate();
    // Working sizes for a busy scene (64 legs, 32 tracks), so that the first crowd does not allocate;
    // larger scenes grow the buffers once.
    constexpr std::size_t kLegs = 64, kTracks = 32;
    legs_.reserve(kLegs);
    cost_.reserve(2 * kTracks * kLegs);
    assignment_.reserve(2 * kTracks);
    leg_track_.reserve(kLegs);
    track_leg_a_.reserve(kTracks);
    track_leg_b_.reserve(kTracks);
    tracks_.reserve(kTracks);
    people_.reserve(kTracks);
    hungarian_.reserve(2 * kTracks, kLegs);
}

EMONAV_INLINE void PeopleTracker::reset() {
    tracks_.clear();
    people_.clear();
    started_ = false;
}

EMONAV_INLINE void PeopleTracker::predict(PersonTrack& tr, double dt) const {
    if (dt <= 0.0) return;
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = dt;
    F(1, 3) = dt;
    // Discrete white-noise acceleration: G q G^T with G = [dt^2/2 I; dt I].
    const double q = params_.acceleration_std * params_.acceleration_std;
    const double a = 0.25 * dt * dt * dt * dt * q, b = 0.5 * dt * dt * dt * q, c = dt * dt * q;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    Q(0, 0) = Q(1, 1) = a;
    Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = b;
    Q(2, 2) = Q(3, 3) = c;
    tr.state = F * tr.state;
    tr.covariance = F * tr.covariance * F.transpose() + Q;
}

EMONAV_INLINE void PeopleTracker::correct(PersonTrack& tr, const core::Vec2& z, double std) const {
    // H = [I 0]: S = P_pp + R, K = P H^T S^-1.
    const Eigen::Matrix2d S = tr.covariance.topLeftCorner<2, 2>() + std * std * Eigen::Matrix2d::Identity();
    const Eigen::Matrix<double, 4, 2> K = tr.covariance.leftCols<2>() * S.inverse();
    const Eigen::Vector2d innovation = z - tr.state.head<2>();
    tr.state += K * innovation;
    Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
    IKH.leftCols<2>() -= K;
    // Joseph form keeps the covariance symmetric positive semi-definite.
    tr.covariance = IKH * tr.covariance * IKH.transpose() + std * std * K * K.transpose();
}

EMONAV_INLINE const std::vector<proxemics::Person>& PeopleTracker::update(const std::vector<LegCandidate>& legs,
                                                                          double t) {
    validate_update(legs, t);  // nothing is changed before this
    const double dt = started_ ? t - last_time_ : 0.0;
    started_ = true;
    last_time_ = t;
    for (auto& tr : tracks_) predict(tr, dt);
    select_legs(legs);
    associate(legs);
    correct_assigned(legs, t);
    drop_lost(t);
    birth_from_pairs(legs, t);
    if (params_.single_leg_birth) birth_from_single_legs(legs, t);
    publish_people();
    return people_;
}

EMONAV_INLINE void PeopleTracker::validate_update(const std::vector<LegCandidate>& legs, double t) const {
    require(std::isfinite(t), "PeopleTracker::update", "t", t, "must be finite [s]");
    if (started_) require(t >= last_time_, "PeopleTracker::update", "t", t, "earlier than the previous update");
    for (const auto& l : legs) {
        require(l.position.allFinite(), "PeopleTracker::update", "leg position", l.position.transpose(),
                "must be finite");
        require(std::isfinite(l.probability), "PeopleTracker::update", "leg probability", l.probability,
                "must be finite");
    }
}

EMONAV_INLINE void PeopleTracker::select_legs(const std::vector<LegCandidate>& legs) {
    legs_.clear();
    dropped_legs_ = 0;
    const auto max_legs = static_cast<std::size_t>(params_.max_legs);
    for (std::size_t i = 0; i < legs.size(); ++i) {
        if (legs[i].probability < params_.min_leg_probability) continue;
        if (legs_.size() < max_legs) legs_.push_back(static_cast<int>(i));
        else ++dropped_legs_;
    }
}

EMONAV_INLINE void PeopleTracker::associate(const std::vector<LegCandidate>& legs) {
    const std::size_t L = legs_.size();
    const std::size_t T = tracks_.size();
    // Gated cost matrix: two slots per person (a person has two legs), one column per usable leg.
    const double assoc_var = params_.association_std * params_.association_std;
    cost_.resize(2 * T * L);
    for (std::size_t i = 0; i < T; ++i) {
        const Eigen::Matrix2d S = tracks_[i].covariance.topLeftCorner<2, 2>() + assoc_var * Eigen::Matrix2d::Identity();
        const Eigen::Matrix2d Sinv = S.inverse();
        for (std::size_t j = 0; j < L; ++j) {
            const Eigen::Vector2d d = legs[static_cast<std::size_t>(legs_[j])].position - tracks_[i].state.head<2>();
            const double m = std::sqrt(std::max(0.0, d.dot(Sinv * d)));
            const double c = m <= params_.gate ? m : detail::kForbidden;
            cost_[(2 * i) * L + j] = c;
            cost_[(2 * i + 1) * L + j] = c;
        }
    }
    hungarian_.solve(cost_, 2 * T, L, assignment_);
    leg_track_.assign(L, -1);
    track_leg_a_.assign(T, -1);
    track_leg_b_.assign(T, -1);
    for (std::size_t r = 0; r < 2 * T; ++r) {
        const int j = assignment_[r];
        if (j < 0 || cost_[r * L + static_cast<std::size_t>(j)] >= detail::kForbidden) continue;
        const std::size_t i = r / 2;
        leg_track_[static_cast<std::size_t>(j)] = static_cast<int>(i);
        (track_leg_a_[i] < 0 ? track_leg_a_[i] : track_leg_b_[i]) = j;
    }
}

EMONAV_INLINE void PeopleTracker::correct_assigned(const std::vector<LegCandidate>& legs, double t) {
    const std::size_t T = tracks_.size();
    for (std::size_t i = 0; i < T; ++i) {
        PersonTrack& tr = tracks_[i];
        int a = track_leg_a_[i], b = track_leg_b_[i];
        auto pos = [&](int j) { return legs[static_cast<std::size_t>(legs_[static_cast<std::size_t>(j)])].position; };
        auto prob = [&](int j) {
            return static_cast<double>(legs[static_cast<std::size_t>(legs_[static_cast<std::size_t>(j)])].probability);
        };
        if (a >= 0 && b >= 0 && (pos(a) - pos(b)).norm() > params_.max_leg_pairing_distance) {
            // Two legs too far apart for one person: keep the one nearer the prediction.
            const Eigen::Vector2d c = tr.state.head<2>();
            if ((pos(a) - c).norm() > (pos(b) - c).norm()) std::swap(a, b);
            leg_track_[static_cast<std::size_t>(b)] = -1;
            b = -1;
        }
        if (a < 0) {
            tr.legs = 0;
            continue;
        }
        if (b >= 0) {
            correct(tr, 0.5 * (pos(a) + pos(b)), params_.measurement_std);
            tr.confidence += params_.confidence_rate * (0.5 * (prob(a) + prob(b)) - tr.confidence);
            tr.legs = 2;
        } else {
            correct(tr, pos(a), std::hypot(params_.measurement_std, params_.single_leg_std));
            tr.confidence += params_.confidence_rate * (prob(a) - tr.confidence);
            tr.legs = 1;
        }
        ++tr.hits;
        tr.last_update = t;
        if (tr.hits >= params_.confirm_hits) tr.confirmed = true;
    }
}

EMONAV_INLINE void PeopleTracker::drop_lost(double t) {
    const double max_var = params_.max_position_std * params_.max_position_std;
    tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                                 [&](const PersonTrack& tr) {
                                     return t - tr.last_update > params_.max_missed_time ||
                                            std::max(tr.covariance(0, 0), tr.covariance(1, 1)) > max_var;
                                 }),
                  tracks_.end());
}

EMONAV_INLINE bool PeopleTracker::far_from_tracks(const core::Vec2& p) const {
    for (const auto& tr : tracks_)
        if ((tr.state.head<2>() - p).norm() < params_.birth_exclusion_radius) return false;
    return true;
}

EMONAV_INLINE void PeopleTracker::birth(const core::Vec2& p, double probability, double t) {
    PersonTrack tr;
    tr.id = next_id_++;
    tr.state << p.x(), p.y(), 0.0, 0.0;
    const double ps = params_.measurement_std * params_.measurement_std;
    const double vs = params_.initial_velocity_std * params_.initial_velocity_std;
    tr.covariance = Eigen::Vector4d(ps, ps, vs, vs).asDiagonal();
    tr.hits = 1;
    tr.last_update = t;
    tr.confidence = probability;
    tr.legs = 2;
    tr.confirmed = tr.hits >= params_.confirm_hits;
    tracks_.push_back(tr);
}

EMONAV_INLINE void PeopleTracker::birth_from_pairs(const std::vector<LegCandidate>& legs, double t) {
    // Greedy: the closest pair of unassigned legs first, until no pair is within the pairing distance.
    const std::size_t L = legs_.size();
    for (;;) {
        double best = params_.max_leg_pairing_distance;
        int ba = -1, bb = -1;
        for (std::size_t a = 0; a < L; ++a) {
            if (leg_track_[a] != -1) continue;
            for (std::size_t b = a + 1; b < L; ++b) {
                if (leg_track_[b] != -1) continue;
                const double d = (legs[static_cast<std::size_t>(legs_[a])].position -
                                  legs[static_cast<std::size_t>(legs_[b])].position)
                                     .norm();
                if (d <= best) {
                    best = d;
                    ba = static_cast<int>(a);
                    bb = static_cast<int>(b);
                }
            }
        }
        if (ba < 0) break;
        const auto& la = legs[static_cast<std::size_t>(legs_[static_cast<std::size_t>(ba)])];
        const auto& lb = legs[static_cast<std::size_t>(legs_[static_cast<std::size_t>(bb)])];
        leg_track_[static_cast<std::size_t>(ba)] = leg_track_[static_cast<std::size_t>(bb)] = -2;  // used
        const core::Vec2 mid = 0.5 * (la.position + lb.position);
        if (far_from_tracks(mid)) birth(mid, 0.5 * (la.probability + lb.probability), t);
    }
}

EMONAV_INLINE void PeopleTracker::birth_from_single_legs(const std::vector<LegCandidate>& legs, double t) {
    const std::size_t L = legs_.size();
    for (std::size_t a = 0; a < L; ++a) {
        const auto& la = legs[static_cast<std::size_t>(legs_[a])];
        if (leg_track_[a] != -1 || la.probability < params_.single_leg_birth_probability) continue;
        leg_track_[a] = -2;
        if (far_from_tracks(la.position)) birth(la.position, la.probability, t);
    }
}

EMONAV_INLINE void PeopleTracker::publish_people() {
    people_.clear();
    for (const auto& tr : tracks_) {
        if (!tr.confirmed) continue;
        proxemics::Person p;
        p.id = tr.id;
        p.position = tr.state.head<2>();
        p.velocity = tr.state.tail<2>();
        p.emotion = proxemics::Emotion::unknown;
        p.track_confidence = std::clamp(tr.confidence, 0.0, 1.0);
        people_.push_back(p);
    }
}

}  // namespace emonav::perception
