#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "emonav/metrics/statistics.hpp"

using namespace emonav::metrics;

TEST_CASE("normal_cdf matches tabulated values") {
    CHECK(normal_cdf(0.0) == Approx(0.5));
    CHECK(normal_cdf(1.959963985) == Approx(0.975).margin(1e-9));
    CHECK(normal_cdf(-1.0) == Approx(0.1586552539).margin(1e-9));
}

TEST_CASE("McNemar exact test against hand-computed binomial tails") {
    CHECK(mcnemar_exact_p(0, 0) == 1.0);
    // n = 10 discordant, 1 vs 9: 2 * (1 + 10) / 1024.
    CHECK(mcnemar_exact_p(1, 9) == Approx(22.0 / 1024.0));
    CHECK(mcnemar_exact_p(9, 1) == Approx(22.0 / 1024.0));
    // Balanced split: p = 1.
    CHECK(mcnemar_exact_p(5, 5) == Approx(1.0));
    // 0 vs 6: 2 / 64.
    CHECK(mcnemar_exact_p(0, 6) == Approx(2.0 / 64.0));
    CHECK_THROWS_AS(mcnemar_exact_p(-1, 3), emonav::Error);
}

TEST_CASE("Wilcoxon signed-rank exact small samples") {
    // All 5 differences positive: W+ = 15 is the most extreme of 32 assignments: p = 2/32.
    CHECK(wilcoxon_signed_rank_p({1, 2, 3, 4, 5}) == Approx(2.0 / 32.0));
    // Zeros are dropped.
    CHECK(wilcoxon_signed_rank_p({0, 0, 1, 2, 3, 4, 5}) == Approx(2.0 / 32.0));
    CHECK(wilcoxon_signed_rank_p({0, 0}) == 1.0);
    // Symmetric sample: p = 1 (W+ equals its mean).
    CHECK(wilcoxon_signed_rank_p({-1, 1, -2, 2}) == Approx(1.0));
    // Negative differences have ranks 1 and 3, so W- = 4. The subsets of ranks 1..8 summing to at most 4
    // are {}, {1}, {2}, {3}, {4}, {1,2}, {1,3}: 7 of 256, two-sided p = 14 / 256.
    CHECK(wilcoxon_signed_rank_p({1.8, -0.4, 2.2, 3.1, 0.7, 1.5, -0.9, 2.6}) == Approx(14.0 / 256.0));
    // Ties get average ranks: |d| = 1, 1, 2 -> ranks 1.5, 1.5, 3; signs +, -, +: W- = 1.5.
    // Of the 8 sign assignments, 3 give a negative-rank sum <= 1.5 ({}, either 1.5): p = 2 * 3 / 8.
    CHECK(wilcoxon_signed_rank_p({1.0, -1.0, 2.0}) == Approx(6.0 / 8.0));
}

TEST_CASE("Wilcoxon signed-rank normal approximation is calibrated under the null") {
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 1.0);
    int rejections = 0;
    const int trials = 400;
    for (int t = 0; t < trials; ++t) {
        std::vector<double> d(60);
        for (double& x : d) x = noise(rng);
        rejections += wilcoxon_signed_rank_p(d) < 0.05;
    }
    CHECK(rejections > trials * 0.02);
    CHECK(rejections < trials * 0.09);
    // A clear shift is detected.
    std::vector<double> shifted(60);
    for (double& x : shifted) x = noise(rng) + 1.0;
    CHECK(wilcoxon_signed_rank_p(shifted) < 1e-6);
}

TEST_CASE("bootstrap CI covers the mean and is reproducible") {
    std::mt19937 rng(5);
    std::normal_distribution<double> g(2.0, 1.0);
    std::vector<double> v(200);
    for (double& x : v) x = g(rng);
    const ConfidenceInterval a = bootstrap_mean_ci(v, 4000, 0.95, 9);
    const ConfidenceInterval b = bootstrap_mean_ci(v, 4000, 0.95, 9);
    CHECK(a.lo == b.lo);
    CHECK(a.hi == b.hi);
    CHECK(a.lo < a.estimate);
    CHECK(a.hi > a.estimate);
    // Width close to the analytic 2 * 1.96 * s / sqrt(n) = 0.277 for s = 1.
    CHECK(a.hi - a.lo == Approx(2 * 1.96 / std::sqrt(200.0)).epsilon(0.2));
    CHECK(bootstrap_mean_ci({3.0}).lo == 3.0);
    CHECK(std::isnan(bootstrap_mean_ci({}).estimate));
    CHECK_THROWS_AS(bootstrap_mean_ci(v, 0), emonav::Error);
    CHECK_THROWS_AS(bootstrap_mean_ci(v, 100, 1.5), emonav::Error);
}
