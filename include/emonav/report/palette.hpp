#pragma once
/// \file
/// The colours of the figures and the replay page: the Okabe-Ito palette (Okabe and Ito 2008, "Color
/// Universal Design"), distinguishable with the common colour-vision deficiencies. One home for every
/// colour that carries meaning; each meaning also has a second cue (dash pattern, marker shape or label).

#include "emonav/proxemics/person.hpp"

namespace emonav::report::palette {

inline constexpr const char* black = "#000000";
inline constexpr const char* orange = "#E69F00";
inline constexpr const char* sky_blue = "#56B4E9";
inline constexpr const char* bluish_green = "#009E73";
inline constexpr const char* yellow = "#F0E442";
inline constexpr const char* blue = "#0072B2";
inline constexpr const char* vermillion = "#D55E00";
inline constexpr const char* reddish_purple = "#CC79A7";
inline constexpr const char* grey = "#999999";

inline constexpr const char* robot = black;                 ///< the robot's path and footprint
inline constexpr const char* global_plan = reddish_purple;  ///< the global plan (dashed)
inline constexpr const char* local_trajectory = orange;     ///< the chosen local trajectory
inline constexpr const char* predicted = sky_blue;          ///< predicted paths of perceived people (dotted)
inline constexpr const char* planned_zone = "#333333";      ///< the zone the robot planned with (dashed)
inline constexpr const char* comfort = orange;              ///< SII comfort threshold 0.14 (dashed)
inline constexpr const char* safety = vermillion;           ///< SII safety threshold 0.54 (dash-dot)
inline constexpr const char* start = bluish_green;          ///< start marker (square)
inline constexpr const char* goal = black;                  ///< goal marker (cross)

/// An emotion's colour: happy bluish green, neutral blue, angry vermillion, unknown grey.
constexpr const char* emotion(proxemics::Emotion e) {
    switch (e) {
        case proxemics::Emotion::happy: return bluish_green;
        case proxemics::Emotion::neutral: return blue;
        case proxemics::Emotion::angry: return vermillion;
        case proxemics::Emotion::unknown: break;
    }
    return grey;
}

}  // namespace emonav::report::palette
