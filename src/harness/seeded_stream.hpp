#pragma once
// Internal to emonav::sim: a small, fully specified random stream (splitmix64), so that generated
// scenarios are the same on every platform (the standard library's distributions are not specified).

#include <cstdint>

#include "emonav/core/detail/splitmix64.hpp"

namespace emonav::sim::detail {

/// splitmix64 over a seed; uniform doubles from the top 53 bits.
class SeededStream {
public:
    explicit SeededStream(std::uint64_t seed) : state_(seed ^ 0x6a09e667f3bcc909ULL) {}
    std::uint64_t next() { return core::detail::splitmix64_next(state_); }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform integer in [lo, hi].
    int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }

private:
    std::uint64_t state_;
};

}  // namespace emonav::sim::detail
