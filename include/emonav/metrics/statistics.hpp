#pragma once
/// \file
/// Paired statistics for comparing navigation conditions on the same episodes: bootstrap confidence
/// intervals of a mean difference, McNemar's exact test for paired binary outcomes, and the Wilcoxon
/// signed-rank test for paired continuous outcomes.

#include <cstdint>
#include <vector>

#include "emonav/core/error.hpp"

namespace emonav::metrics {

/// A two-sided confidence interval [lo, hi] around `estimate`.
struct ConfidenceInterval {
    double estimate = 0.0;  ///< the statistic on the full sample
    double lo = 0.0;
    double hi = 0.0;
};

/// Percentile-bootstrap confidence interval of the mean of `values` (e.g. paired differences aware minus
/// blind). `resamples` draws with replacement from a std::mt19937_64 seeded with `seed`, so the interval is
/// reproducible. `level` in (0, 1), e.g. 0.95. An empty sample gives {NaN, NaN, NaN}; a single value gives
/// a zero-width interval. Throws emonav::Error when resamples < 1 or level is outside (0, 1).
ConfidenceInterval bootstrap_mean_ci(const std::vector<double>& values, int resamples = 10000, double level = 0.95,
                                     std::uint64_t seed = 1);

/// McNemar's exact two-sided test for paired binary outcomes: `only_first` pairs where the first condition
/// had the event and the second did not, `only_second` the reverse. Under the null the discordant pairs
/// split as Binomial(n, 1/2); the p-value is twice the smaller tail, capped at 1. No discordant pairs: 1.
double mcnemar_exact_p(long only_first, long only_second);

/// Wilcoxon signed-rank test, two-sided, for paired differences `diffs`: zero differences are dropped
/// (Wilcoxon's convention), ties get average ranks, and the statistic is compared with its normal
/// approximation with tie and continuity corrections (exact enumeration for n <= 20 untied-or-tied pairs).
/// Returns 1 when no non-zero difference remains.
double wilcoxon_signed_rank_p(const std::vector<double>& diffs);

/// Standard normal cumulative distribution function.
double normal_cdf(double z);

}  // namespace emonav::metrics

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/metrics/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/metrics/impl/statistics.hpp"
#endif
