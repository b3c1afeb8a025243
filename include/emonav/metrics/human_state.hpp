#pragma once
/// \file
/// What the metrics need to know about one person at one instant: ground-truth position and velocity,
/// the person's TRUE personal distance d_c (the zone they actually expect, independent of what the robot
/// believed), and their body radius for physical clearance. Also the default emotion/age -> d_c table.

#include <cmath>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::metrics {

/// [m] A person's body radius by age group, the one home of these numbers: the simulator's pedestrians
/// (sim::LegParams::for_age) have these bodies, and the metrics judge logged people (a trajectory CSV,
/// proxemics::Person) with them, so that the same trajectory gives the same surface distances in
/// `emonav sim` and `emonav metrics`. An adult's 0.25 m circle covers the standing legs (0.25 m apart,
/// r 0.06); a child's 0.18 m covers theirs (0.18 m apart); engineering estimates (CrowdNav uses 0.3).
struct BodyRadiusTable {
    double child = 0.18;    ///< [m]
    double adult = 0.25;    ///< [m]
    double elderly = 0.25;  ///< [m]

    /// The radius of `age` [m].
    double lookup(proxemics::AgeGroup age) const {
        switch (age) {
            case proxemics::AgeGroup::child: return child;
            case proxemics::AgeGroup::adult: return adult;
            case proxemics::AgeGroup::elderly: return elderly;
        }
        return adult;
    }
    /// Throws emonav::Error naming "BodyRadiusTable" and the field unless every radius is finite and > 0.
    void validate() const {
        const char* w = "BodyRadiusTable";
        require(std::isfinite(child) && child > 0.0, w, "child", child, "must be finite and > 0");
        require(std::isfinite(adult) && adult > 0.0, w, "adult", adult, "must be finite and > 0");
        require(std::isfinite(elderly) && elderly > 0.0, w, "elderly", elderly, "must be finite and > 0");
    }
};

/// One person as the metrics judge them (ground truth, map frame). Plain data; no invariants are kept
/// except by validate().
struct HumanState {
    int id = -1;                               ///< person id, stable over an episode
    core::Vec2 position = core::Vec2::Zero();  ///< [m], map frame, centre of the body
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s], map frame
    double personal_distance =
        proxemics::kNeutralZoneRadius;             ///< TRUE personal distance d_c [m], > 0 (SII sigma = d_c/2)
    double body_radius = BodyRadiusTable{}.adult;  ///< body cylinder radius [m], > 0 (an adult's, BodyRadiusTable)
    proxemics::Emotion emotion = proxemics::Emotion::neutral;  ///< true emotion (reported only)
    proxemics::AgeGroup age = proxemics::AgeGroup::adult;      ///< age group (reported only)

    /// Throws emonav::Error naming `what` and the field when position or velocity is not finite, or
    /// personal_distance or body_radius is not finite and > 0.
    void validate(std::string_view what = "HumanState") const {
        require(position.allFinite(), what, "position", position.transpose(), "must be finite");
        require(velocity.allFinite(), what, "velocity", velocity.transpose(), "must be finite");
        require(std::isfinite(personal_distance) && personal_distance > 0.0, what, "personal_distance",
                personal_distance, "must be finite and > 0");
        require(std::isfinite(body_radius) && body_radius > 0.0, what, "body_radius", body_radius,
                "must be finite and > 0");
    }
};

/// The TRUE personal distance d_c [m] of a person by emotion and age, used when the caller does not
/// supply one per person (offline logs, or a build without a proxemics policy). Emotion radii are the seed
/// paper's (Bilen et al., arXiv 2401.17663: happy 0.5, neutral 1.0, angry 1.5 m). A person whose true
/// emotion is `unknown` is judged with the neutral radius. The age factors multiply the emotion radius; the
/// paper reports that age matters (post-test I5, I7) but gives no numbers, so they default to 1.
struct PersonalDistanceTable {
    double happy = proxemics::kHappyZoneRadius;      ///< [m] seed paper (0.5)
    double neutral = proxemics::kNeutralZoneRadius;  ///< [m] seed paper (1.0)
    double angry = proxemics::kAngryZoneRadius;      ///< [m] seed paper (1.5)
    double unknown =
        proxemics::kNeutralZoneRadius;  ///< [m] neutral radius (seed paper's "unknown emotion" plans with neutral)
    double child_factor = 1.0;          ///< [-] multiplies the emotion radius for children; no source, neutral default
    double adult_factor = 1.0;          ///< [-] for adults
    double elderly_factor = 1.0;        ///< [-] for elderly people; no source, neutral default

    /// d_c [m] for `emotion` and `age`.
    double lookup(proxemics::Emotion emotion, proxemics::AgeGroup age) const {
        double r = neutral;
        switch (emotion) {
            case proxemics::Emotion::happy: r = happy; break;
            case proxemics::Emotion::neutral: r = neutral; break;
            case proxemics::Emotion::angry: r = angry; break;
            case proxemics::Emotion::unknown: r = unknown; break;
        }
        switch (age) {
            case proxemics::AgeGroup::child: return r * child_factor;
            case proxemics::AgeGroup::adult: return r * adult_factor;
            case proxemics::AgeGroup::elderly: return r * elderly_factor;
        }
        return r;
    }

    /// Throws emonav::Error naming "PersonalDistanceTable" and the field unless every radius and factor is
    /// finite and > 0.
    void validate() const {
        const char* w = "PersonalDistanceTable";
        require(std::isfinite(happy) && happy > 0.0, w, "happy", happy, "must be finite and > 0");
        require(std::isfinite(neutral) && neutral > 0.0, w, "neutral", neutral, "must be finite and > 0");
        require(std::isfinite(angry) && angry > 0.0, w, "angry", angry, "must be finite and > 0");
        require(std::isfinite(unknown) && unknown > 0.0, w, "unknown", unknown, "must be finite and > 0");
        require(std::isfinite(child_factor) && child_factor > 0.0, w, "child_factor", child_factor,
                "must be finite and > 0");
        require(std::isfinite(adult_factor) && adult_factor > 0.0, w, "adult_factor", adult_factor,
                "must be finite and > 0");
        require(std::isfinite(elderly_factor) && elderly_factor > 0.0, w, "elderly_factor", elderly_factor,
                "must be finite and > 0");
    }
};

/// A HumanState from a proxemics::Person whose `emotion` is taken as the TRUE emotion, with the given true
/// personal distance [m] and body radius [m]. No validation (call validate() on the result).
inline HumanState make_human_state(const proxemics::Person& person, double personal_distance, double body_radius) {
    HumanState h;
    h.id = person.id;
    h.position = person.position;
    h.velocity = person.velocity;
    h.personal_distance = personal_distance;
    h.body_radius = body_radius;
    h.emotion = person.emotion;
    h.age = person.age;
    return h;
}

}  // namespace emonav::metrics
