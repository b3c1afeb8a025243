#pragma once
/// \file
/// Reading the proxemics policy and the emotion source from YAML text (format: docs/proxemics.md).
/// Compiled: link emonav::io.
/// Loading is all-or-nothing: on any error nothing is returned and emonav::Error names the source
/// (`where`, e.g. a file path), the key and the offending value.

#include <memory>
#include <string>
#include <string_view>

#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/proxemics/policy.hpp"

namespace emonav::proxemics {

/// Parses a YAML mapping such as
///
///     radius: {happy: 0.5, neutral: 1.0, angry: 1.5}
///     age: {child: {extra: 0.25, min_radius: 1.0}, elderly: {extra: 0.25, min_radius: 1.0}}
///     confidence_threshold: 0.5
///     robot_radius: 0.30
///     body_radius: 0.20
///
/// Every key is optional (defaults: ProxemicsParams{}); the result is validated. Throws emonav::Error naming
/// `where` and the key on malformed YAML, an unknown key, an emotion or age name that does not exist (e.g.
/// `radius.sad`), a value that is not a number, or a value validate() rejects.
ProxemicsParams proxemics_params_from_yaml(std::string_view yaml_text, std::string_view where = "proxemics");

/// Reads `path` and parses it as proxemics_params_from_yaml(text, path). Throws emonav::Error naming the
/// path when the file cannot be read.
ProxemicsParams load_proxemics_params(const std::string& path);

/// Builds an emotion source from a YAML mapping:
///
///     type: noisy            # known | unknown | noisy
///     accuracy: 0.8          # noisy: diagonal of ConfusionMatrix::with_accuracy, or instead
///     matrix: {happy: [0.8, 0.1, 0.1], neutral: [0.1, 0.8, 0.1], angry: [0.1, 0.1, 0.8]}
///     seed: 42               # noisy, default 1
///     mode: per_tick         # noisy: per_tick | sticky
///
/// `truth` is the caller's ground truth (used by known and noisy). Throws emonav::Error naming `where` and
/// the key on an unknown type or mode text, unknown keys, bad numbers, or an invalid matrix.
std::unique_ptr<EmotionSource> emotion_source_from_yaml(std::string_view yaml_text, EmotionLookup truth,
                                                        std::string_view where = "emotion_source");

}  // namespace emonav::proxemics
