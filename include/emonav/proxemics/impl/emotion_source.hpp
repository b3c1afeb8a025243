// Inline definitions of emonav/proxemics/emotion_source.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/proxemics/emotion_source.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "emonav/core/error.hpp"

namespace emonav::proxemics {
namespace detail {

EMONAV_INLINE void check_time(double time, std::string_view source) {
    require(std::isfinite(time), source, "time", time, "must be finite");
}

/// Index of a labelled emotion in the matrix; only called for happy, neutral, angry.
EMONAV_INLINE std::size_t label_index(Emotion e) { return static_cast<std::size_t>(e); }

}  // namespace detail

EMONAV_INLINE EmotionLookup lookup_by_id(std::unordered_map<int, Emotion> table) {
    return [table = std::move(table)](const Person& p) -> std::optional<Emotion> {
        const auto it = table.find(p.id);
        if (it == table.end()) return std::nullopt;
        return it->second;
    };
}

// ------------------------------------------------------------------------------------------ known / unknown

EMONAV_INLINE KnownEmotionSource::KnownEmotionSource(EmotionLookup truth) : truth_(std::move(truth)) {
    if (!truth_) throw Error("KnownEmotionSource: truth lookup is empty");
}

EMONAV_INLINE void KnownEmotionSource::annotate(std::vector<Person>& people, double time) {
    detail::check_time(time, "KnownEmotionSource");
    for (Person& p : people) {
        const std::optional<Emotion> e = truth_(p);
        p.emotion = e.value_or(Emotion::unknown);
        p.emotion_confidence = (e && *e != Emotion::unknown) ? 1.0 : 0.0;
    }
}

EMONAV_INLINE void UnknownEmotionSource::annotate(std::vector<Person>& people, double time) {
    detail::check_time(time, "UnknownEmotionSource");
    for (Person& p : people) {
        p.emotion = Emotion::unknown;
        p.emotion_confidence = 0.0;
    }
}

// ------------------------------------------------------------------------------------------ confusion matrix

EMONAV_INLINE ConfusionMatrix ConfusionMatrix::with_accuracy(double accuracy) {
    require(std::isfinite(accuracy) && accuracy >= 0.0 && accuracy <= 1.0, "ConfusionMatrix", "accuracy", accuracy,
            "must lie in [0, 1]");
    ConfusionMatrix m;
    const double off = 0.5 * (1.0 - accuracy);
    for (std::size_t t = 0; t < 3; ++t)
        for (std::size_t r = 0; r < 3; ++r) m.p[t][r] = (t == r) ? accuracy : off;
    return m;
}

EMONAV_INLINE void ConfusionMatrix::validate() const {
    static constexpr const char* rows[3] = {"happy", "neutral", "angry"};
    for (std::size_t t = 0; t < 3; ++t) {
        double sum = 0.0;
        for (std::size_t r = 0; r < 3; ++r) {
            const double v = p[t][r];
            const std::string field = std::string("p[") + rows[t] + "][" + rows[r] + "]";
            require(std::isfinite(v) && v >= 0.0 && v <= 1.0, "ConfusionMatrix", field, v, "must lie in [0, 1]");
            sum += v;
        }
        require(std::abs(sum - 1.0) <= 1e-9, "ConfusionMatrix", std::string("row ") + rows[t] + " sum", sum,
                "must be 1");
    }
}

EMONAV_INLINE double ConfusionMatrix::posterior(Emotion reported) const {
    if (reported == Emotion::unknown) return 0.0;
    const std::size_t r = detail::label_index(reported);
    const double column = p[0][r] + p[1][r] + p[2][r];
    return column > 0.0 ? p[r][r] / column : 0.0;
}

// ------------------------------------------------------------------------------------------ noisy

EMONAV_INLINE std::string_view to_string(NoiseMode mode) { return mode == NoiseMode::sticky ? "sticky" : "per_tick"; }

EMONAV_INLINE NoiseMode parse_noise_mode(std::string_view text, std::string_view where) {
    if (text == "per_tick") return NoiseMode::per_tick;
    if (text == "sticky") return NoiseMode::sticky;
    throw field_error(where, "mode", text, "expected per_tick or sticky");
}

EMONAV_INLINE NoisyEmotionSource::NoisyEmotionSource(EmotionLookup truth, const ConfusionMatrix& matrix,
                                                     std::uint32_t seed, NoiseMode mode)
    : truth_(std::move(truth)), matrix_(matrix), mode_(mode), rng_(seed) {
    if (!truth_) throw Error("NoisyEmotionSource: truth lookup is empty");
    matrix_.validate();
}

EMONAV_INLINE Emotion NoisyEmotionSource::draw(Emotion truth) {
    // One 32-bit draw mapped to [0, 1) by hand, so the sequence is the same with every standard library.
    const double u = static_cast<double>(rng_()) * (1.0 / 4294967296.0);
    const auto& row = matrix_.p[detail::label_index(truth)];
    double acc = 0.0;
    for (std::size_t r = 0; r < 3; ++r) {
        acc += row[r];
        if (u < acc) return static_cast<Emotion>(r);
    }
    // Rounding left u above the row sum: the last column with non-zero probability.
    for (std::size_t r = 3; r-- > 0;)
        if (row[r] > 0.0) return static_cast<Emotion>(r);
    return truth;
}

EMONAV_INLINE void NoisyEmotionSource::annotate(std::vector<Person>& people, double time) {
    detail::check_time(time, "NoisyEmotionSource");
    ++call_;
    for (Person& p : people) {
        const Emotion truth = truth_(p).value_or(Emotion::unknown);
        Emotion reported = Emotion::unknown;
        if (truth != Emotion::unknown) {
            if (mode_ == NoiseMode::sticky && p.id >= 0) {
                Sticky& s = sticky_[p.id];
                if (s.seen + 1 != call_ || s.truth != truth || s.reported == Emotion::unknown) {
                    s.truth = truth;
                    s.reported = draw(truth);
                }
                s.seen = call_;
                reported = s.reported;
            } else {
                reported = draw(truth);
            }
        }
        p.emotion = reported;
        p.emotion_confidence = matrix_.posterior(reported);
    }
    if (mode_ == NoiseMode::sticky) {
        // Forget tracks absent from this call, so a reappearing id is drawn afresh.
        for (auto it = sticky_.begin(); it != sticky_.end();)
            it = (it->second.seen == call_) ? std::next(it) : sticky_.erase(it);
    }
}

}  // namespace emonav::proxemics
