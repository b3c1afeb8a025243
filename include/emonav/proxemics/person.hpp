#pragma once
/// \file
/// A person as navigation sees them: where they are, how they move, how they feel.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/core/geometry.hpp"

namespace emonav::proxemics {

/// The emotions of the paper (happy = positive valence, angry = negative valence, both high arousal),
/// plus `unknown` for a robot that has no estimate: it plans with the neutral zone.
enum class Emotion : std::uint8_t { happy, neutral, angry, unknown };

/// The seed paper's personal-zone radii by emotion [m] (section "Emotions": happy 0.5, neutral 1.0 after
/// Hall's personal zone, angry 1.5). The one home of these values: the planning policy's defaults
/// (ProxemicsParams) and the metrics' true zones (metrics::PersonalDistanceTable) both take them from here.
inline constexpr double kHappyZoneRadius = 0.5;
inline constexpr double kNeutralZoneRadius = 1.0;
inline constexpr double kAngryZoneRadius = 1.5;

/// Age groups that change the distance people expect a robot to keep (paper post-test I5, I7).
enum class AgeGroup : std::uint8_t { child, adult, elderly };

/// Lower-case name: "happy", "neutral", "angry", "unknown".
constexpr std::string_view to_string(Emotion e) {
    switch (e) {
        case Emotion::happy: return "happy";
        case Emotion::neutral: return "neutral";
        case Emotion::angry: return "angry";
        case Emotion::unknown: return "unknown";
    }
    return "unknown";
}

/// Lower-case name: "child", "adult", "elderly".
constexpr std::string_view to_string(AgeGroup a) {
    switch (a) {
        case AgeGroup::child: return "child";
        case AgeGroup::adult: return "adult";
        case AgeGroup::elderly: return "elderly";
    }
    return "adult";
}

/// Parses "happy" | "neutral" | "angry" | "unknown". Throws emonav::Error naming `where` and the text
/// otherwise.
inline Emotion parse_emotion(std::string_view text, std::string_view where = "emotion") {
    for (Emotion e : {Emotion::happy, Emotion::neutral, Emotion::angry, Emotion::unknown})
        if (text == to_string(e)) return e;
    throw field_error(where, "emotion", text, "expected happy, neutral, angry or unknown");
}

/// Parses "child" | "adult" | "elderly". Throws emonav::Error naming `where` and the text otherwise.
inline AgeGroup parse_age_group(std::string_view text, std::string_view where = "age") {
    for (AgeGroup a : {AgeGroup::child, AgeGroup::adult, AgeGroup::elderly})
        if (text == to_string(a)) return a;
    throw field_error(where, "age", text, "expected child, adult or elderly");
}

/// A person in the map frame. Filled by the tracker (position, velocity, id) and an emotion source
/// (emotion, emotion_confidence), or by the user from their own perception.
struct Person {
    int id = -1;                               ///< track id, unique among live tracks
    core::Vec2 position = core::Vec2::Zero();  ///< [m], map frame
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s], map frame
    Emotion emotion = Emotion::unknown;        ///< as estimated (or known) by the robot
    double emotion_confidence = 1.0;           ///< [0, 1], confidence of `emotion`
    AgeGroup age = AgeGroup::adult;
    double track_confidence = 1.0;  ///< [0, 1], confidence that this is a person

    /// Heading of motion [rad] (atan2 of the velocity; 0 for a standing person).
    double heading() const { return velocity.squaredNorm() > 0.0 ? std::atan2(velocity.y(), velocity.x()) : 0.0; }

    /// Throws emonav::Error naming the field when position or velocity is not finite or a confidence
    /// lies outside [0, 1].
    void validate(std::string_view what = "Person") const {
        require(position.allFinite(), what, "position", position.transpose(), "must be finite");
        require(velocity.allFinite(), what, "velocity", velocity.transpose(), "must be finite");
        require(emotion_confidence >= 0.0 && emotion_confidence <= 1.0, what, "emotion_confidence", emotion_confidence,
                "must lie in [0, 1]");
        require(track_confidence >= 0.0 && track_confidence <= 1.0, what, "track_confidence", track_confidence,
                "must lie in [0, 1]");
    }
};

}  // namespace emonav::proxemics
