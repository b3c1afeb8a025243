#pragma once
/// \file
/// Emotion sources: what fills Person::emotion and Person::emotion_confidence each tick. `known` passes the
/// true emotion through, `unknown` never knows (the paper's "unknown" robot), `noisy` is a recogniser with a
/// confusion matrix and a seed, for robustness studies.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "emonav/proxemics/person.hpp"

namespace emonav::proxemics {

/// The true emotion of a person as the caller knows it (from a simulator's ground truth, a scenario file,
/// an external recogniser), or std::nullopt when it has none for this person. Must not throw for a valid
/// person; called once per person per annotate().
using EmotionLookup = std::function<std::optional<Emotion>(const Person&)>;

/// A lookup from a fixed table id -> emotion (a copy is held); ids not in the table give std::nullopt.
EmotionLookup lookup_by_id(std::unordered_map<int, Emotion> table);

/// Sets Person::emotion and Person::emotion_confidence of every person, in place. Sources keep their own
/// scratch state; one thread per instance.
class EmotionSource {
public:
    virtual ~EmotionSource() = default;
    /// "known", "unknown" or "noisy".
    virtual std::string name() const = 0;
    /// Annotates `people` at `time` [s] (the caller's clock). Positions, velocities and ids stay as they
    /// are. Throws emonav::Error when `time` is not finite.
    virtual void annotate(std::vector<Person>& people, double time) = 0;
};

/// Passes the true emotion through with confidence 1; persons the lookup does not know get
/// Emotion::unknown with confidence 0.
class KnownEmotionSource final : public EmotionSource {
public:
    /// Throws emonav::Error when `truth` is empty.
    explicit KnownEmotionSource(EmotionLookup truth);
    std::string name() const override { return "known"; }
    void annotate(std::vector<Person>& people, double time) override;

private:
    EmotionLookup truth_;
};

/// Always Emotion::unknown with confidence 0: the robot plans with the neutral zone.
class UnknownEmotionSource final : public EmotionSource {
public:
    std::string name() const override { return "unknown"; }
    void annotate(std::vector<Person>& people, double time) override;
};

/// P(reported | true) over {happy, neutral, angry}: row = true emotion, column = reported emotion, in
/// Emotion order (happy 0, neutral 1, angry 2).
struct ConfusionMatrix {
    std::array<std::array<double, 3>, 3> p{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};

    /// Diagonal `accuracy`, the rest of each row split evenly: (1 - accuracy) / 2. Throws emonav::Error
    /// when accuracy is not in [0, 1].
    static ConfusionMatrix with_accuracy(double accuracy);

    /// Throws emonav::Error naming "ConfusionMatrix", the entry and its value when an entry is not finite or
    /// outside [0, 1], or a row does not sum to 1 (within 1e-9).
    void validate() const;

    /// The confidence the recogniser reports with `reported`: P(true = reported | reported) under a uniform
    /// prior, p[r][r] / sum_t p[t][r]; 0 when the column is all zero.
    double posterior(Emotion reported) const;
};

/// When the noisy recogniser draws a new estimate.
enum class NoiseMode : std::uint8_t {
    per_tick,  ///< every person, every annotate() call: independent draws (flickering estimates)
    sticky,    ///< once per track id (id >= 0) and true emotion; redrawn when the truth changes or the id
               ///< was absent from the previous call. Persons with id < 0 are drawn per tick.
};

/// "per_tick" | "sticky".
std::string_view to_string(NoiseMode mode);
/// Parses "per_tick" | "sticky"; throws emonav::Error naming `where` and the text otherwise.
NoiseMode parse_noise_mode(std::string_view text, std::string_view where = "mode");

/// A simulated recogniser: for a person with a known true emotion t (happy, neutral or angry) it reports r
/// with probability matrix.p[t][r] and the confidence matrix.posterior(r). A true emotion that is unknown
/// or absent from the lookup is reported as Emotion::unknown with confidence 0.
/// Deterministic: std::mt19937 seeded with `seed`, one 32-bit draw per estimate, persons in vector order.
class NoisyEmotionSource final : public EmotionSource {
public:
    /// Throws emonav::Error when `truth` is empty or the matrix is invalid.
    NoisyEmotionSource(EmotionLookup truth, const ConfusionMatrix& matrix, std::uint32_t seed,
                       NoiseMode mode = NoiseMode::per_tick);
    std::string name() const override { return "noisy"; }
    void annotate(std::vector<Person>& people, double time) override;

    const ConfusionMatrix& matrix() const { return matrix_; }
    NoiseMode mode() const { return mode_; }

private:
    struct Sticky {
        Emotion truth = Emotion::unknown;
        Emotion reported = Emotion::unknown;
        std::uint64_t seen = 0;  ///< the annotate() call that last saw this id
    };
    Emotion draw(Emotion truth);

    EmotionLookup truth_;
    ConfusionMatrix matrix_;
    NoiseMode mode_;
    std::mt19937 rng_;
    std::uint64_t call_ = 0;
    std::unordered_map<int, Sticky> sticky_;
};

}  // namespace emonav::proxemics

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/proxemics/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/proxemics/impl/emotion_source.hpp"
#endif
