// Inline definitions of emonav/metrics/statistics.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/metrics/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "emonav/core/error.hpp"

namespace emonav::metrics {
namespace detail {

EMONAV_INLINE double mean_of(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// log of the binomial probability mass C(n, k) / 2^n.
EMONAV_INLINE double log_binomial_half(long n, long k) {
    return std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(static_cast<double>(k) + 1.0) -
           std::lgamma(static_cast<double>(n - k) + 1.0) - static_cast<double>(n) * std::log(2.0);
}

/// Average ranks (1-based) of |d| for the non-zero differences, in the order given.
EMONAV_INLINE std::vector<double> signed_rank_ranks(const std::vector<double>& nonzero) {
    const std::size_t n = nonzero.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return std::abs(nonzero[a]) < std::abs(nonzero[b]); });
    std::vector<double> ranks(n);
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j + 1 < n && std::abs(nonzero[order[j + 1]]) == std::abs(nonzero[order[i]])) ++j;
        const double average = 0.5 * static_cast<double>(i + j) + 1.0;
        for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = average;
        i = j + 1;
    }
    return ranks;
}

}  // namespace detail

EMONAV_INLINE double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

EMONAV_INLINE ConfidenceInterval bootstrap_mean_ci(const std::vector<double>& values, int resamples, double level,
                                                   std::uint64_t seed) {
    require(resamples >= 1, "bootstrap_mean_ci", "resamples", resamples, "must be >= 1");
    require(level > 0.0 && level < 1.0, "bootstrap_mean_ci", "level", level, "must lie in (0, 1)");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (values.empty()) return {nan, nan, nan};
    const double estimate = detail::mean_of(values);
    if (values.size() == 1) return {estimate, estimate, estimate};
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
    std::vector<double> means(static_cast<std::size_t>(resamples));
    for (double& m : means) {
        double sum = 0.0;
        for (std::size_t i = 0; i < values.size(); ++i) sum += values[pick(rng)];
        m = sum / static_cast<double>(values.size());
    }
    std::sort(means.begin(), means.end());
    const auto quantile = [&](double q) {
        // Linear interpolation between order statistics (type 7).
        const double h = q * static_cast<double>(means.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(h));
        const auto hi = std::min(lo + 1, means.size() - 1);
        return means[lo] + (h - static_cast<double>(lo)) * (means[hi] - means[lo]);
    };
    const double tail = 0.5 * (1.0 - level);
    return {estimate, quantile(tail), quantile(1.0 - tail)};
}

EMONAV_INLINE double mcnemar_exact_p(long only_first, long only_second) {
    require(only_first >= 0, "mcnemar_exact_p", "only_first", only_first, "must be >= 0");
    require(only_second >= 0, "mcnemar_exact_p", "only_second", only_second, "must be >= 0");
    const long n = only_first + only_second;
    if (n == 0) return 1.0;
    const long k = std::min(only_first, only_second);
    double tail = 0.0;
    for (long i = 0; i <= k; ++i) tail += std::exp(detail::log_binomial_half(n, i));
    return std::min(1.0, 2.0 * tail);
}

EMONAV_INLINE double wilcoxon_signed_rank_p(const std::vector<double>& diffs) {
    std::vector<double> nonzero;
    nonzero.reserve(diffs.size());
    for (double d : diffs) {
        require(std::isfinite(d), "wilcoxon_signed_rank_p", "difference", d, "must be finite");
        if (d != 0.0) nonzero.push_back(d);
    }
    const std::size_t n = nonzero.size();
    if (n == 0) return 1.0;
    const std::vector<double> ranks = detail::signed_rank_ranks(nonzero);
    double w_plus = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (nonzero[i] > 0.0) w_plus += ranks[i];

    if (n <= 20) {
        // Exact: enumerate all 2^n sign assignments over the (possibly tied) ranks, in doubled integer
        // units so that half ranks stay exact.
        std::vector<long> doubled(n);
        long total = 0;
        for (std::size_t i = 0; i < n; ++i) total += doubled[i] = std::lround(2.0 * ranks[i]);
        std::vector<double> counts(static_cast<std::size_t>(total) + 1, 0.0);
        counts[0] = 1.0;
        long reach = 0;
        for (long r : doubled) {
            for (long s = reach; s >= 0; --s)
                if (counts[static_cast<std::size_t>(s)] > 0.0)
                    counts[static_cast<std::size_t>(s + r)] += counts[static_cast<std::size_t>(s)];
            reach += r;
        }
        const double all = std::ldexp(1.0, static_cast<int>(n));
        const long observed = std::lround(2.0 * w_plus);
        const long mirrored = total - observed;
        const long low = std::min(observed, mirrored);
        double tail = 0.0;
        for (long s = 0; s <= low; ++s) tail += counts[static_cast<std::size_t>(s)];
        return std::min(1.0, 2.0 * tail / all);
    }

    const double nd = static_cast<double>(n);
    const double mean = nd * (nd + 1.0) / 4.0;
    double variance = nd * (nd + 1.0) * (2.0 * nd + 1.0) / 24.0;
    // Tie correction: subtract sum(t^3 - t) / 48 over groups of tied |d|.
    std::vector<double> sorted = ranks;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j + 1 < n && sorted[j + 1] == sorted[i]) ++j;
        const double t = static_cast<double>(j - i + 1);
        variance -= (t * t * t - t) / 48.0;
        i = j + 1;
    }
    if (variance <= 0.0) return 1.0;
    const double z = (std::abs(w_plus - mean) - 0.5) / std::sqrt(variance);
    return std::min(1.0, 2.0 * (1.0 - normal_cdf(std::max(z, 0.0))));
}

}  // namespace emonav::metrics
