// Inline definitions of emonav/perception/leg_features.hpp, which includes this file at its end: not for direct use.
// Leg features of a scan cluster (formulas in docs/perception.md).
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/perception/leg_features.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/perception/detail/fast_atan2.hpp"

namespace emonav::perception {
namespace detail {

// A table, five names a row.
// clang-format off
inline constexpr std::array<std::string_view, kLegFeatureCount> kNames = {
    "num_points",     "std",           "avg_median_dev",  "width",          "linearity",
    "circularity",    "radius",        "boundary_length", "boundary_regularity", "mean_curvature",
    "mean_ang_diff",  "iav",           "std_iav",         "distance",       "distance_per_point",
    "occluded_prev",  "occluded_next", "prev_jump",       "next_jump",      "circle_rms",
    "linearity_rms",  "aspect",        "angular_width",   "beam_fill",      "density_ratio",
    "depth_extent",   "bulge",         "occlusion_depth_prev", "occlusion_depth_next"};
// clang-format on

inline constexpr double kTwoPi = 2.0 * core::kPi;

EMONAV_INLINE double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The angle from a to b, mapped to [0, 2 pi).
EMONAV_INLINE double angle_from_to(const core::Vec2& a, const core::Vec2& b) {
    double t = detail::fast_atan2(cross(a, b), a.dot(b));
    if (t < 0.0) t += kTwoPi;
    if (t >= kTwoPi) t -= kTwoPi;
    return t;
}

/// Sample standard deviation from count, sum and sum of squares (0 when count < 2).
EMONAV_INLINE double sample_std(double count, double sum, double sum_sq) {
    if (count < 2.0) return 0.0;
    const double var = (sum_sq - sum * sum / count) / (count - 1.0);
    return var > 0.0 ? std::sqrt(var) : 0.0;
}

EMONAV_INLINE double median_of(std::vector<double>& v, std::size_t n) {
    const auto mid = static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(v.begin(), v.begin() + mid, v.begin() + static_cast<std::ptrdiff_t>(n));
    const double hi = v[static_cast<std::size_t>(mid)];
    if (n % 2 == 1) return hi;
    const double lo = *std::max_element(v.begin(), v.begin() + mid);
    return 0.5 * (lo + hi);
}

}  // namespace detail

EMONAV_INLINE std::string_view leg_feature_name(int index) {
    require(index >= 0 && index < kLegFeatureCount, "leg_feature_name", "index", index, "out of range");
    return detail::kNames[static_cast<std::size_t>(index)];
}

EMONAV_INLINE int leg_feature_index(std::string_view name) {
    for (int i = 0; i < kLegFeatureCount; ++i)
        if (detail::kNames[static_cast<std::size_t>(i)] == name) return i;
    throw field_error("leg features", "name", name, "not a leg feature (see docs/perception.md)");
}

EMONAV_INLINE std::vector<int> leg_feature_indices(LegFeatureSet set) {
    // A table, six features a row.
    // clang-format off
    if (set == LegFeatureSet::portable)
        return {kStd,          kAvgMedianDev, kWidth,        kRadius,          kIav,        kStdIav,
                kOccludedPrev, kOccludedNext, kPrevJump,     kNextJump,        kCircleRms,  kLinearityRms,
                kAspect,       kAngularWidth, kDensityRatio, kDepthExtent,     kBulge,      kOcclusionDepthPrev,
                kOcclusionDepthNext};
    // clang-format on
    std::vector<int> out;
    for (int i = 0; i < kLegFeatureCount; ++i) {
        if (set == LegFeatureSet::lt17 && i > kOccludedNext) break;
        if (set == LegFeatureSet::robust && (i == kNumPoints || i == kDistance || i == kDistancePerPoint)) continue;
        out.push_back(i);
    }
    return out;
}

EMONAV_INLINE LegFeatureSet parse_leg_feature_set(std::string_view text) {
    for (auto s : {LegFeatureSet::lt17, LegFeatureSet::all, LegFeatureSet::robust, LegFeatureSet::portable})
        if (text == to_string(s)) return s;
    throw field_error("feature set", "name", text, "expected lt17, all, robust or portable");
}

EMONAV_INLINE std::string_view to_string(LegFeatureSet set) {
    switch (set) {
        case LegFeatureSet::lt17: return "lt17";
        case LegFeatureSet::all: return "all";
        case LegFeatureSet::robust: return "robust";
        case LegFeatureSet::portable: return "portable";
    }
    return "robust";
}

namespace detail {

/// Mean and scatter matrix of the points, and the scatter matrix's eigenvalues.
struct Moments {
    core::Vec2 mean = core::Vec2::Zero();
    double sxx = 0.0, syy = 0.0, sxy = 0.0;
    double lambda_min = 0.0, lambda_max = 0.0;  // the smallest is the total-least-squares residual
};

EMONAV_INLINE Moments moments_of(const std::vector<core::Vec2>& p) {
    Moments m;
    for (const auto& q : p) m.mean += q;
    m.mean /= static_cast<double>(p.size());
    for (const auto& q : p) {
        const core::Vec2 d = q - m.mean;
        m.sxx += d.x() * d.x();
        m.syy += d.y() * d.y();
        m.sxy += d.x() * d.y();
    }
    const double tr = m.sxx + m.syy;
    const double disc = std::sqrt(std::max(0.0, 0.25 * (m.sxx - m.syy) * (m.sxx - m.syy) + m.sxy * m.sxy));
    m.lambda_max = 0.5 * tr + disc;
    m.lambda_min = std::max(0.0, 0.5 * tr - disc);
    return m;
}

/// Algebraic (Kasa) circle fit in centred coordinates u = p - mean: least squares of 2 u.a + c = |u|^2;
/// with sum u = 0 it decouples into S [a] = 0.5 sum u |u|^2 and c = mean |u|^2. Nearly straight clusters
/// get radius kMaxFitRadius and the residual of that limiting circle, a straight line.
struct CircleFit {
    double radius = kMaxFitRadius;
    double circularity = 0.0;  // sum of squared radial residuals
};

EMONAV_INLINE CircleFit circle_fit(const std::vector<core::Vec2>& p, const Moments& m) {
    double bx = 0.0, by = 0.0, zsum = 0.0;
    for (const auto& q : p) {
        const core::Vec2 u = q - m.mean;
        const double z = u.squaredNorm();
        bx += u.x() * z;
        by += u.y() * z;
        zsum += z;
    }
    const double tr = m.sxx + m.syy;
    const double det = m.sxx * m.syy - m.sxy * m.sxy;
    CircleFit c;
    c.circularity = m.lambda_min;
    if (!(det > 1e-12 * tr * tr && det > 0.0)) return c;
    const double ax = 0.5 * (m.syy * bx - m.sxy * by) / det;
    const double ay = 0.5 * (m.sxx * by - m.sxy * bx) / det;
    const double r = std::sqrt(std::max(0.0, zsum / static_cast<double>(p.size()) + ax * ax + ay * ay));
    if (r >= kMaxFitRadius) return c;
    c.radius = r;
    const core::Vec2 center = m.mean + core::Vec2(ax, ay);
    c.circularity = 0.0;
    for (const auto& q : p) {
        const double e = r - (q - center).norm();
        c.circularity += e * e;
    }
    return c;
}

/// Segment lengths along the boundary, and the angles at the interior points.
struct Boundary {
    double length = 0.0, regularity = 0.0;             // sum and sample std of the n - 1 segment lengths
    double mean_curvature = 0.0, mean_ang_diff = 0.0;  // over the n - 2 interior triples
    double mean_iav = 0.0, std_iav = 0.0;
};

EMONAV_INLINE Boundary boundary_of(const std::vector<core::Vec2>& p) {
    const std::size_t n = p.size();
    const double nd = static_cast<double>(n);
    Boundary b;
    double len_sq = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double d = (p[i + 1] - p[i]).norm();
        b.length += d;
        len_sq += d * d;
    }
    b.regularity = sample_std(nd - 1.0, b.length, len_sq);
    double curv = 0.0, ang = 0.0, iav = 0.0, iav_sq = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const core::Vec2 a = p[i + 1] - p[i];
        const core::Vec2 c = p[i - 1] - p[i];
        const double la = a.norm(), lc = c.norm(), lac = (p[i + 1] - p[i - 1]).norm();
        if (la > 0.0 && lc > 0.0 && lac > 0.0) curv += 2.0 * std::abs(cross(a, c)) / (la * lc * lac);
        ang += angle_from_to(a, c);
        const double phi = angle_from_to(p.back() - p[i], p.front() - p[i]);
        iav += phi;
        iav_sq += phi * phi;
    }
    const double triples = n >= 3 ? nd - 2.0 : 0.0;
    if (triples > 0.0) {
        b.mean_curvature = curv / triples;
        b.mean_ang_diff = ang / triples;
        b.mean_iav = iav / triples;
    }
    b.std_iav = sample_std(triples, iav, iav_sq);
    return b;
}

/// The beams next to the cluster: leg_tracker's occlusion flags, leg_detector's jumps, the depth steps.
struct Neighbours {
    double occluded_prev = 1.0, occluded_next = 1.0;
    double prev_jump = 0.0, next_jump = 0.0;
    double depth_prev = 1.0, depth_next = 1.0;
};

EMONAV_INLINE Neighbours neighbours_of(const core::LaserScan& scan, const Segmentation& seg, const Cluster& c,
                                       const std::vector<core::Vec2>& p) {
    Neighbours nb;
    const double r_first = scan.ranges[c.first_beam];
    const double r_last = scan.ranges[c.last_beam];
    if (c.first_beam > 0 && seg.valid[c.first_beam - 1]) {
        const double r_prev = scan.ranges[c.first_beam - 1];
        nb.occluded_prev = r_first < r_prev ? 0.0 : 1.0;
        nb.prev_jump = (p.front() - seg.points[c.first_beam - 1]).norm();
        nb.depth_prev = std::clamp(r_prev - r_first, -1.0, 1.0);
    }
    if (c.last_beam + 1 < scan.ranges.size() && seg.valid[c.last_beam + 1]) {
        const double r_next = scan.ranges[c.last_beam + 1];
        nb.occluded_next = r_last < r_next ? 0.0 : 1.0;
        nb.next_jump = (p.back() - seg.points[c.last_beam + 1]).norm();
        nb.depth_next = std::clamp(r_next - r_last, -1.0, 1.0);
    }
    return nb;
}

/// Mean signed distance of the points from the chord p_1 p_n, positive on the sensor's side, over the
/// width squared (0 for a cluster without width).
EMONAV_INLINE double bulge_of(const std::vector<core::Vec2>& p, double width) {
    if (!(width > 1e-9)) return 0.0;
    const core::Vec2 chord = p.back() - p.front();
    const double sign = cross(chord, -p.front()) < 0.0 ? -1.0 : 1.0;
    double sum = 0.0;
    for (const auto& q : p) sum += cross(chord, q - p.front()) / width;
    return sign * sum / static_cast<double>(p.size()) / width;
}

/// Copies the points of cluster `c` into `pts` (reserving `pts` and `scratch` once per scan size: no
/// cluster is larger than the scan).
EMONAV_INLINE void gather_points(const core::LaserScan& scan, const Segmentation& seg, const Cluster& c,
                                 std::vector<core::Vec2>& pts, std::vector<double>& scratch) {
    if (pts.capacity() < scan.ranges.size()) {
        pts.reserve(scan.ranges.size());
        scratch.reserve(scan.ranges.size());
    }
    pts.resize(c.count);
    for (std::size_t i = 0; i < c.count; ++i) pts[i] = seg.points[seg.beams[c.begin + i]];
}

/// Mean distance of the points from `centre`.
EMONAV_INLINE double mean_distance(const std::vector<core::Vec2>& p, const core::Vec2& centre) {
    double sum = 0.0;
    for (const auto& q : p) sum += (q - centre).norm();
    return sum / static_cast<double>(p.size());
}

/// The spread of the cluster's ranges, max - min.
EMONAV_INLINE double depth_extent(const core::LaserScan& scan, const Segmentation& seg, const Cluster& c) {
    double rmin = scan.ranges[c.first_beam], rmax = rmin;
    for (std::size_t i = 0; i < c.count; ++i) {
        const double r = scan.ranges[seg.beams[c.begin + i]];
        rmin = std::min(rmin, r);
        rmax = std::max(rmax, r);
    }
    return rmax - rmin;
}

/// What the features of one cluster are made of.
struct ClusterMeasures {
    std::size_t n = 0;  // number of points
    Moments moments;
    CircleFit circle;
    Boundary boundary;
    Neighbours neighbours;
    double median_deviation = 0.0;  // mean distance from the median point
    double width = 0.0;             // first to last point
    double distance = 0.0;          // of the median point from the sensor
    double angle_increment = 0.0;   // |scan.angle_increment|
    double span = 0.0;              // last_beam - first_beam
    double depth_extent = 0.0;
    double bulge = 0.0;
};

/// The feature table, in double precision, from the cluster's measures.
EMONAV_INLINE void fill_features(const ClusterMeasures& s, double* f) {
    const double nd = static_cast<double>(s.n);
    const Moments& m = s.moments;
    f[kNumPoints] = nd;
    f[kStd] = s.n > 1 ? std::sqrt((m.sxx + m.syy) / (nd - 1.0)) : 0.0;
    f[kAvgMedianDev] = s.median_deviation;
    f[kWidth] = s.width;
    f[kLinearity] = m.lambda_min;
    f[kCircularity] = s.circle.circularity;
    f[kRadius] = s.circle.radius;
    f[kBoundaryLength] = s.boundary.length;
    f[kBoundaryRegularity] = s.boundary.regularity;
    f[kMeanCurvature] = s.boundary.mean_curvature;
    f[kMeanAngDiff] = s.boundary.mean_ang_diff;
    f[kIav] = s.boundary.mean_iav;
    f[kStdIav] = s.boundary.std_iav;
    f[kDistance] = s.distance;
    f[kDistancePerPoint] = s.distance / nd;
    f[kOccludedPrev] = s.neighbours.occluded_prev;
    f[kOccludedNext] = s.neighbours.occluded_next;
    f[kPrevJump] = s.neighbours.prev_jump;
    f[kNextJump] = s.neighbours.next_jump;
    f[kCircleRms] = std::sqrt(s.circle.circularity / nd);
    f[kLinearityRms] = std::sqrt(m.lambda_min / nd);
    f[kAspect] = m.lambda_max > 0.0 ? m.lambda_min / m.lambda_max : 0.0;
    f[kAngularWidth] = s.span * s.angle_increment * s.distance;
    f[kBeamFill] = nd / (s.span + 1.0);
    f[kDensityRatio] = s.width > 1e-9 ? std::min(10.0, (nd - 1.0) * s.angle_increment * s.distance / s.width) : 10.0;
    f[kDepthExtent] = s.depth_extent;
    f[kBulge] = s.bulge;
    f[kOcclusionDepthPrev] = s.neighbours.depth_prev;
    f[kOcclusionDepthNext] = s.neighbours.depth_next;
}

}  // namespace detail

EMONAV_INLINE double LegFeatureExtractor::median(std::size_t axis) {
    const std::size_t n = pts_.size();
    scratch_.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = pts_[i][static_cast<Eigen::Index>(axis)];
    return detail::median_of(scratch_, n);
}

EMONAV_INLINE void LegFeatureExtractor::compute(const core::LaserScan& scan, const Segmentation& seg, std::size_t k,
                                                float* out) {
    require(k < seg.clusters.size(), "LegFeatureExtractor::compute", "cluster", k, "out of range");
    require(seg.points.size() == scan.ranges.size() && seg.valid.size() == scan.ranges.size(),
            "LegFeatureExtractor::compute", "segmentation size", seg.points.size(), "does not match the scan");
    const Cluster& c = seg.clusters[k];
    detail::gather_points(scan, seg, c, pts_, scratch_);
    const auto& p = pts_;
    detail::ClusterMeasures s;
    s.n = c.count;
    s.moments = detail::moments_of(p);
    const core::Vec2 median_point(median(0), median(1));
    s.median_deviation = detail::mean_distance(p, median_point);
    s.width = (p.front() - p.back()).norm();
    s.circle = detail::circle_fit(p, s.moments);
    s.boundary = detail::boundary_of(p);
    s.neighbours = detail::neighbours_of(scan, seg, c, p);
    s.distance = median_point.norm();
    s.depth_extent = detail::depth_extent(scan, seg, c);
    s.angle_increment = std::abs(scan.angle_increment);
    s.span = static_cast<double>(c.last_beam - c.first_beam);
    s.bulge = detail::bulge_of(p, s.width);

    double f[kLegFeatureCount];
    detail::fill_features(s, f);
    for (int i = 0; i < kLegFeatureCount; ++i) out[i] = static_cast<float>(f[i]);
}

}  // namespace emonav::perception
