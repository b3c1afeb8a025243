#pragma once
/// \file
/// The proxemics policy: which centre distance the robot keeps from a person, given their emotion, how sure
/// the robot is of it, and their age group. Formulas and sources: docs/proxemics.md.

#include <algorithm>
#include <cmath>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/core/footprint.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::proxemics {

/// Parameters of ProxemicsPolicy. All distances are centre-to-centre (robot centre to person centre) [m].
struct ProxemicsParams {
    /// [m] personal-zone radius of a happy person; paper ("Emotions": happy 0.5 m).
    double happy_radius = kHappyZoneRadius;
    /// [m] personal-zone radius of a neutral person, also used for `Emotion::unknown`; paper (1 m, after
    /// Hall's personal zone).
    double neutral_radius = kNeutralZoneRadius;
    /// [m] personal-zone radius of an angry person; paper (angry 1.5 m).
    double angry_radius = kAngryZoneRadius;

    /// [m] added to the emotion radius of a child; engineering choice (quarter of the paper's 1 m neutral
    /// zone) backed by the direction of post-test I5/I7: people want more room around children.
    double child_extra = 0.25;
    /// [m] added to the emotion radius of an elderly person; same choice and source as child_extra.
    double elderly_extra = 0.25;
    /// [m] lower bound of the radius of a child, whatever the emotion; default = the neutral radius,
    /// because post-test I5 rejects the happy (0.5 m) pass for a child or an elderly person (mean 2.44 of
    /// 5, t(69) = -4.53, p < 0.001).
    double child_min_radius = 1.0;
    /// [m] lower bound of the radius of an elderly person; same choice and source as child_min_radius.
    double elderly_min_radius = 1.0;

    /// [-] emotion confidences below this blend the emotion radius linearly toward the neutral one
    /// (confidence 0 gives neutral); engineering choice, in [0, 1]; 0 disables the blend.
    double confidence_threshold = 0.5;

    /// [m] robot radius for the physical-safety floor; Pepper as evaluated in social navigation (0.30 m,
    /// Cardiff social_nav_metrics config; core::Footprint::pepper()).
    double robot_radius = core::kPepperRadius;
    /// [m] body radius of a person for the physical-safety floor: half an adult's shoulder breadth
    /// (about 0.4 m). Chosen so that the floor robot_radius + body_radius = 0.5 m equals, and so keeps,
    /// the paper's happy radius; pedestrian models use 0.25-0.35 m (CrowdNav 0.3, pedsim 0.35), which
    /// would raise the happy zone to 0.55-0.65 m.
    double body_radius = 0.20;

    /// Throws emonav::Error naming "ProxemicsParams", the field and its value when a radius or extra is
    /// negative or not finite, a zone radius is not > 0, or the threshold lies outside [0, 1].
    void validate() const {
        constexpr std::string_view self = "ProxemicsParams";
        const auto positive = [&](double v, std::string_view field) {
            require(std::isfinite(v) && v > 0.0, self, field, v, "must be finite and > 0");
        };
        const auto non_negative = [&](double v, std::string_view field) {
            require(std::isfinite(v) && v >= 0.0, self, field, v, "must be finite and >= 0");
        };
        positive(happy_radius, "happy_radius");
        positive(neutral_radius, "neutral_radius");
        positive(angry_radius, "angry_radius");
        non_negative(child_extra, "child_extra");
        non_negative(elderly_extra, "elderly_extra");
        non_negative(child_min_radius, "child_min_radius");
        non_negative(elderly_min_radius, "elderly_min_radius");
        require(std::isfinite(confidence_threshold) && confidence_threshold >= 0.0 && confidence_threshold <= 1.0, self,
                "confidence_threshold", confidence_threshold, "must lie in [0, 1]");
        non_negative(robot_radius, "robot_radius");
        non_negative(body_radius, "body_radius");
    }
};

/// A point of the circumplex model of affect: valence (displeasure -1 .. pleasure +1) and arousal
/// (calm -1 .. excited +1), for recognisers that output affect rather than labels.
struct Affect {
    double valence = 0.0;  ///< [-1, 1]
    double arousal = 0.0;  ///< [-1, 1]

    /// Throws emonav::Error naming `what` and the field when a value is not finite or outside [-1, 1].
    void validate(std::string_view what = "Affect") const {
        require(std::isfinite(valence) && valence >= -1.0 && valence <= 1.0, what, "valence", valence,
                "must lie in [-1, 1]");
        require(std::isfinite(arousal) && arousal >= -1.0 && arousal <= 1.0, what, "arousal", arousal,
                "must lie in [-1, 1]");
    }
};

/// The affect anchors of the paper's labels: happy and angry sit at the far ends of the valence axis with
/// high arousal (paper, "Emotions"), neutral at the origin.
inline constexpr Affect kHappyAffect{+1.0, +1.0};
inline constexpr Affect kNeutralAffect{0.0, 0.0};
inline constexpr Affect kAngryAffect{-1.0, +1.0};

/// Maps a person to the radius of their personal zone: the centre distance the robot should keep.
///
///   r_e    = happy | neutral | angry radius by emotion (unknown -> neutral)
///   r_c    = neutral + w (r_e - neutral),  w = min(1, confidence / confidence_threshold)
///   r_a    = max(r_c + extra(age), min_radius(age))       (adult: extra 0, no minimum)
///   radius = max(r_a, robot_radius + body_radius)          (physical-safety floor)
///
/// Immutable after construction; safe to share between threads.
class ProxemicsPolicy {
public:
    /// The paper's defaults (ProxemicsParams{}).
    ProxemicsPolicy() = default;
    /// Throws emonav::Error (from params.validate()) on invalid parameters.
    explicit ProxemicsPolicy(const ProxemicsParams& params) : params_(params) { params_.validate(); }

    const ProxemicsParams& params() const { return params_; }

    /// The distance below which the robot and the person touch: robot_radius + body_radius [m].
    double safety_distance() const { return params_.robot_radius + params_.body_radius; }

    /// The emotion's radius before confidence, age and floor [m]; unknown gives the neutral radius.
    double emotion_radius(Emotion emotion) const {
        switch (emotion) {
            case Emotion::happy: return params_.happy_radius;
            case Emotion::angry: return params_.angry_radius;
            case Emotion::neutral:
            case Emotion::unknown: break;
        }
        return params_.neutral_radius;
    }

    /// The personal radius [m] for a labelled emotion with confidence in [0, 1] and an age group.
    /// Throws emonav::Error when the confidence is not finite or outside [0, 1].
    double radius(Emotion emotion, double confidence = 1.0, AgeGroup age = AgeGroup::adult) const {
        check_confidence(confidence);
        return finish(blend(emotion_radius(emotion), confidence), age);
    }

    /// The personal radius [m] of `person` (emotion, emotion_confidence, age). Does not validate the
    /// position; throws emonav::Error on a confidence outside [0, 1].
    double radius(const Person& person) const { return radius(person.emotion, person.emotion_confidence, person.age); }

    /// The emotion radius of a point of affect before confidence, age and floor [m]:
    ///   k = (1 + arousal) / 2                         intensity, 0 (calm) .. 1 (excited)
    ///   r = neutral + |valence| k (r_side - neutral),  r_side = happy if valence >= 0, else angry
    /// so (+1, +1) -> happy, (0, 0) -> neutral, (-1, +1) -> angry exactly; continuous, and monotone in
    /// |valence| and in arousal. Throws emonav::Error on invalid affect.
    double affect_emotion_radius(const Affect& affect) const {
        affect.validate();
        const double k = 0.5 * (1.0 + affect.arousal);
        const double side = affect.valence >= 0.0 ? params_.happy_radius : params_.angry_radius;
        return params_.neutral_radius + std::abs(affect.valence) * k * (side - params_.neutral_radius);
    }

    /// The personal radius [m] of a point of affect with the same confidence, age and floor rules as the
    /// labelled form. Throws emonav::Error on invalid affect or confidence.
    double radius(const Affect& affect, double confidence = 1.0, AgeGroup age = AgeGroup::adult) const {
        check_confidence(confidence);
        return finish(blend(affect_emotion_radius(affect), confidence), age);
    }

    /// The largest radius this policy can return [m] (angry or neutral, plus the larger age term, floored);
    /// for sizing windows.
    double max_radius() const {
        const double r = std::max({params_.happy_radius, params_.neutral_radius, params_.angry_radius});
        const double a = std::max({r, std::max(r + params_.child_extra, params_.child_min_radius),
                                   std::max(r + params_.elderly_extra, params_.elderly_min_radius)});
        return std::max(a, safety_distance());
    }

private:
    static void check_confidence(double confidence) {
        require(std::isfinite(confidence) && confidence >= 0.0 && confidence <= 1.0, "ProxemicsPolicy",
                "emotion_confidence", confidence, "must lie in [0, 1]");
    }
    double blend(double r_emotion, double confidence) const {
        if (confidence >= params_.confidence_threshold) return r_emotion;
        const double w = confidence / params_.confidence_threshold;  // threshold > 0 here
        return params_.neutral_radius + w * (r_emotion - params_.neutral_radius);
    }
    double finish(double r, AgeGroup age) const {
        switch (age) {
            case AgeGroup::child: r = std::max(r + params_.child_extra, params_.child_min_radius); break;
            case AgeGroup::elderly: r = std::max(r + params_.elderly_extra, params_.elderly_min_radius); break;
            case AgeGroup::adult: break;
        }
        return std::max(r, safety_distance());
    }

    ProxemicsParams params_{};
};

}  // namespace emonav::proxemics
