#pragma once
/// \file
/// splitmix64 (Steele, Lea and Flood 2014), the one small, fully specified random mix of the project: the
/// forest's bootstrap, the simulator's seeds and its generated scenes draw from it, so their streams are
/// the same with every compiler and standard library.

#include <cstdint>

namespace emonav::core::detail {

/// splitmix64's increment (2^64 / golden ratio).
inline constexpr std::uint64_t kSplitMix64Increment = 0x9E3779B97F4A7C15ULL;

/// splitmix64's output function of a state `z` (a bijection on 64-bit words).
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/// The next output of the splitmix64 stream whose state is `state` (advances it by one step).
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) {
    state += kSplitMix64Increment;
    return splitmix64_mix(state);
}

/// splitmix64 as a hash of one word: the first output of the stream whose state is `x`.
constexpr std::uint64_t splitmix64_hash(std::uint64_t x) { return splitmix64_mix(x + kSplitMix64Increment); }

}  // namespace emonav::core::detail
