#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "emonav/perception/detail/fast_atan2.hpp"
#include "emonav/perception/leg_features.hpp"
#include "scan_shapes.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
struct Result {
    std::vector<float> f;
    std::vector<core::Vec2> pts;
    Cluster c;
};

/// Features of the single cluster in the scan whose centroid is nearest to `near`.
Result features_near(const core::LaserScan& scan, const core::Vec2& near) {
    Segmenter seg;
    Segmentation out;
    seg.segment(scan, out);
    REQUIRE(!out.clusters.empty());
    std::size_t best = 0;
    for (std::size_t k = 1; k < out.clusters.size(); ++k)
        if ((out.clusters[k].centroid - near).norm() < (out.clusters[best].centroid - near).norm()) best = k;
    Result r;
    r.f.assign(kLegFeatureCount, -99.0f);
    LegFeatureExtractor ex;
    ex.compute(scan, out, best, r.f.data());
    r.c = out.clusters[best];
    for (std::uint32_t m = 0; m < r.c.count; ++m) r.pts.push_back(out.points[out.beams[r.c.begin + m]]);
    return r;
}

double smallest_scatter_eigenvalue(const std::vector<core::Vec2>& p) {
    core::Vec2 m = core::Vec2::Zero();
    for (const auto& q : p) m += q;
    m /= static_cast<double>(p.size());
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    for (const auto& q : p) s += (q - m) * (q - m).transpose();
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(s).eigenvalues()(0);
}
}  // namespace

TEST_CASE("features of a circle arc recover its radius") {
    for (double R : {0.05, 0.08, 0.12}) {
        for (double dist : {0.8, 2.0, 4.0}) {
            const core::Vec2 center(dist * std::cos(0.3), dist * std::sin(0.3));
            const auto r = features_near(test::cast_scan({{center, R}}, {}), center);
            const auto& f = r.f;
            CHECK(f[kRadius] == Approx(R).epsilon(2e-3));
            CHECK(f[kCircularity] < 1e-9);
            CHECK(f[kCircleRms] < 1e-4);
            CHECK(f[kNumPoints] == static_cast<float>(r.c.count));
            CHECK(f[kLinearity] == Approx(smallest_scatter_eigenvalue(r.pts)).epsilon(1e-3));
            CHECK(f[kLinearity] > 0.0f);
            CHECK(f[kWidth] == Approx((r.pts.front() - r.pts.back()).norm()).epsilon(1e-5));
            // Every point of an arc sees the chord under the same inscribed angle.
            CHECK(f[kStdIav] < 1e-3);
            const double half_angle = std::asin(std::min(1.0, 0.5 * f[kWidth] / R));  // half the central angle
            const double iav_a = core::kPi - half_angle, iav_b = core::kPi + half_angle;
            CHECK(std::min(std::abs(f[kIav] - iav_a), std::abs(f[kIav] - iav_b)) < 2e-3);
            // Menger curvature of points on a circle is 1 / R.
            CHECK(f[kMeanCurvature] == Approx(1.0 / R).epsilon(2e-2));
            CHECK(f[kBulge] > 0.0f);          // convex toward the sensor
            CHECK(f[kOccludedPrev] == 1.0f);  // nothing behind: no return on either side
            CHECK(f[kOcclusionDepthNext] == 1.0f);
            CHECK(f[kDistance] == Approx(dist - R).epsilon(0.02));
            CHECK(f[kAngularWidth] == Approx(f[kWidth]).epsilon(0.25));
        }
    }
}

TEST_CASE("features of a straight line") {
    const auto r = features_near(test::cast_scan({}, {{{2.0, -0.3}, {2.0, 0.3}}}), {2.0, 0.0});
    const auto& f = r.f;
    CHECK(f[kLinearity] < 1e-9);
    CHECK(f[kLinearityRms] < 1e-5);
    CHECK(f[kAspect] < 1e-6);
    CHECK(f[kRadius] == Approx(kMaxFitRadius));
    CHECK(f[kMeanCurvature] < 1e-2);
    CHECK(f[kMeanAngDiff] == Approx(core::kPi).margin(1e-3));
    CHECK(std::abs(f[kBulge]) < 1e-5);
    CHECK(f[kWidth] == Approx(0.6).margin(0.02));
    CHECK(f[kBoundaryLength] == Approx(f[kWidth]).epsilon(1e-4));
    CHECK(f[kBeamFill] == 1.0f);
    CHECK(f[kDensityRatio] == Approx(1.0).margin(0.02));
    // Points along a segment facing the sensor: regular spacing up to the 1/cos^2 growth.
    CHECK(f[kBoundaryRegularity] < 2e-3);
    CHECK(f[kStd] > 0.15f);
}

TEST_CASE("features of a corner") {
    // An inner corner (concave toward the sensor) and an outer one (convex toward it).
    for (bool convex : {false, true}) {
        const double tip = convex ? 1.7 : 2.3;
        const auto r =
            features_near(test::cast_scan({}, {{{2.0, -0.3}, {tip, 0.0}}, {{tip, 0.0}, {2.0, 0.3}}}), {2.0, 0.0});
        const auto& f = r.f;
        CHECK(f[kLinearity] == Approx(smallest_scatter_eigenvalue(r.pts)).epsilon(1e-3));
        CHECK(f[kLinearity] > 1e-3);
        CHECK((f[kBulge] > 0.0f) == convex);
        // The angle at interior points is pi on the straight parts and pi -+ pi/2 at the tip only.
        CHECK(std::abs(f[kMeanAngDiff] - core::kPi) < 0.1);
        CHECK(std::abs(f[kMeanAngDiff] - core::kPi) > 1e-4);
        const double r_end = std::hypot(2.0, 0.3);
        CHECK(f[kDepthExtent] == Approx(std::abs(tip - r_end)).margin(0.01));
        CHECK(f[kWidth] == Approx(0.6).margin(0.03));
    }
}

TEST_CASE("occlusion cues see a nearer neighbour") {
    // A box edge hidden behind a nearer pole on the previous-beam side.
    const core::Vec2 pole(1.0, -0.09);
    const auto r = features_near(test::cast_scan({{pole, 0.04}}, {{{2.0, -0.2}, {2.0, 0.3}}}), {2.0, 0.1});
    const auto& f = r.f;
    CHECK(f[kOccludedPrev] == 1.0f);
    CHECK(f[kOcclusionDepthPrev] < -0.5f);
    CHECK(f[kPrevJump] > 0.5f);
    CHECK(f[kOccludedNext] == 1.0f);  // no return beyond the segment's end
    CHECK(f[kOcclusionDepthNext] == 1.0f);
    CHECK(f[kNextJump] == 0.0f);
    // The pole itself has the farther segment on its next side: not occluded there.
    const auto q = features_near(test::cast_scan({{pole, 0.04}}, {{{2.0, -0.2}, {2.0, 0.3}}}), pole);
    CHECK(q.f[kOccludedNext] == 0.0f);
    CHECK(q.f[kOcclusionDepthNext] > 0.5f);
}

TEST_CASE("feature sets and names") {
    CHECK(leg_feature_indices(LegFeatureSet::lt17).size() == 17);
    CHECK(leg_feature_indices(LegFeatureSet::all).size() == static_cast<std::size_t>(kLegFeatureCount));
    const auto robust = leg_feature_indices(LegFeatureSet::robust);
    CHECK(robust.size() == static_cast<std::size_t>(kLegFeatureCount) - 3);
    CHECK(std::find(robust.begin(), robust.end(), static_cast<int>(kDistance)) == robust.end());
    CHECK(leg_feature_name(kLinearity) == "linearity");
    CHECK(leg_feature_name(kOcclusionDepthNext) == "occlusion_depth_next");
    CHECK(parse_leg_feature_set("lt17") == LegFeatureSet::lt17);
    CHECK_THROWS_AS(parse_leg_feature_set("x"), Error);
    CHECK_THROWS_AS(leg_feature_name(kLegFeatureCount), Error);
}

TEST_CASE("fast_atan2 agrees with std::atan2 to 1e-9 rad in every octant") {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const double scale = std::pow(10.0, 6.0 * u(rng));
        const double y = u(rng) * scale, x = u(rng) * scale;
        worst = std::max(worst, std::abs(perception::detail::fast_atan2(y, x) - std::atan2(y, x)));
    }
    CHECK(worst < 1e-9);
    // Axes, diagonals and the reduction's boundary tan(pi/8).
    for (double a = -core::kPi; a <= core::kPi; a += core::kPi / 8.0) {
        const double y = std::sin(a), x = std::cos(a);
        CHECK(std::abs(perception::detail::fast_atan2(y, x) - std::atan2(y, x)) < 1e-9);
    }
    CHECK(perception::detail::fast_atan2(0.0, 0.0) == 0.0);
    CHECK(perception::detail::fast_atan2(0.0, -1.0) == Approx(core::kPi));
}
