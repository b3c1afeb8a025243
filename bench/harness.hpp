#pragma once
// The benchmark harness: time a callable repeatedly, report the median in one machine-readable line
//   BENCH name=<id> median_ns=<n> [peer=<id> ratio=<r>] [key=value ...]
// ratio is ours / peer's (below 1 means emonav is faster). `--smoke` runs each case a few times only,
// so that scripts/test checks that every benchmark still runs without spending minutes on it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace emonav::bench {

struct Options {
    bool smoke = false;  ///< --smoke: a quick pass, figures not meaningful
    int repeats = 21;    ///< timed runs per case (odd, so the median is one of them)
};

inline Options parse_options(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0) o.smoke = true;
        else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) o.repeats = std::max(1, std::atoi(argv[++i]));
    }
    if (o.smoke) o.repeats = 3;
    return o;
}

/// Keeps the compiler from discarding a computed value.
template <typename T>
inline void do_not_optimize(const T& value) {
    asm volatile("" : : "r,m"(value) : "memory");
}

/// Median wall time of `repeats` calls of `f` after `warmup` untimed calls [ns].
template <typename F>
double median_ns(F&& f, int repeats, int warmup = 1) {
    for (int i = 0; i < warmup; ++i) f();
    std::vector<double> samples;
    samples.reserve(static_cast<std::size_t>(repeats));
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        const auto t1 = std::chrono::steady_clock::now();
        samples.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    }
    std::nth_element(samples.begin(), samples.begin() + static_cast<long>(samples.size() / 2), samples.end());
    return samples[samples.size() / 2];
}

/// Prints one BENCH line. `extra` is appended verbatim (e.g. "cells=1019 path_m=50.9").
inline void report(const std::string& name, double median, const std::string& peer = "", double peer_median = 0.0,
                   const std::string& extra = "") {
    std::printf("BENCH name=%s median_ns=%.0f", name.c_str(), median);
    if (!peer.empty() && peer_median > 0.0) std::printf(" peer=%s ratio=%.3f", peer.c_str(), median / peer_median);
    if (!extra.empty()) std::printf(" %s", extra.c_str());
    std::printf("\n");
    std::fflush(stdout);
}

}  // namespace emonav::bench
