// Leg features of a scan cluster (formulas in docs/perception.md).
#include "emonav/perception/leg_features.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/perception/detail/fast_atan2.hpp"

namespace emonav::perception {
namespace {

constexpr std::array<std::string_view, kLegFeatureCount> kNames = {
    "num_points",     "std",           "avg_median_dev",  "width",          "linearity",
    "circularity",    "radius",        "boundary_length", "boundary_regularity", "mean_curvature",
    "mean_ang_diff",  "iav",           "std_iav",         "distance",       "distance_per_point",
    "occluded_prev",  "occluded_next", "prev_jump",       "next_jump",      "circle_rms",
    "linearity_rms",  "aspect",        "angular_width",   "beam_fill",      "density_ratio",
    "depth_extent",   "bulge",         "occlusion_depth_prev", "occlusion_depth_next"};

constexpr double kTwoPi = 2.0 * core::kPi;

double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The angle from a to b, mapped to [0, 2 pi).
double angle_from_to(const core::Vec2& a, const core::Vec2& b) {
    double t = detail::fast_atan2(cross(a, b), a.dot(b));
    if (t < 0.0) t += kTwoPi;
    if (t >= kTwoPi) t -= kTwoPi;
    return t;
}

/// Sample standard deviation from count, sum and sum of squares (0 when count < 2).
double sample_std(double count, double sum, double sum_sq) {
    if (count < 2.0) return 0.0;
    const double var = (sum_sq - sum * sum / count) / (count - 1.0);
    return var > 0.0 ? std::sqrt(var) : 0.0;
}

double median_of(std::vector<double>& v, std::size_t n) {
    const auto mid = static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(v.begin(), v.begin() + mid, v.begin() + static_cast<std::ptrdiff_t>(n));
    const double hi = v[static_cast<std::size_t>(mid)];
    if (n % 2 == 1) return hi;
    const double lo = *std::max_element(v.begin(), v.begin() + mid);
    return 0.5 * (lo + hi);
}

}  // namespace

std::string_view leg_feature_name(int index) {
    require(index >= 0 && index < kLegFeatureCount, "leg_feature_name", "index", index, "out of range");
    return kNames[static_cast<std::size_t>(index)];
}

int leg_feature_index(std::string_view name) {
    for (int i = 0; i < kLegFeatureCount; ++i)
        if (kNames[static_cast<std::size_t>(i)] == name) return i;
    throw field_error("leg features", "name", name, "not a leg feature (see docs/perception.md)");
}

std::vector<int> leg_feature_indices(LegFeatureSet set) {
    if (set == LegFeatureSet::portable)
        return {kStd,          kAvgMedianDev, kWidth,        kRadius,          kIav,        kStdIav,
                kOccludedPrev, kOccludedNext, kPrevJump,     kNextJump,        kCircleRms,  kLinearityRms,
                kAspect,       kAngularWidth, kDensityRatio, kDepthExtent,     kBulge,      kOcclusionDepthPrev,
                kOcclusionDepthNext};
    std::vector<int> out;
    for (int i = 0; i < kLegFeatureCount; ++i) {
        if (set == LegFeatureSet::lt17 && i > kOccludedNext) break;
        if (set == LegFeatureSet::robust && (i == kNumPoints || i == kDistance || i == kDistancePerPoint))
            continue;
        out.push_back(i);
    }
    return out;
}

LegFeatureSet parse_leg_feature_set(std::string_view text) {
    for (auto s : {LegFeatureSet::lt17, LegFeatureSet::all, LegFeatureSet::robust, LegFeatureSet::portable})
        if (text == to_string(s)) return s;
    throw field_error("feature set", "name", text, "expected lt17, all, robust or portable");
}

std::string_view to_string(LegFeatureSet set) {
    switch (set) {
        case LegFeatureSet::lt17: return "lt17";
        case LegFeatureSet::all: return "all";
        case LegFeatureSet::robust: return "robust";
        case LegFeatureSet::portable: return "portable";
    }
    return "robust";
}

namespace {

/// Mean and scatter matrix of the points, and the scatter matrix's eigenvalues.
struct Moments {
    core::Vec2 mean = core::Vec2::Zero();
    double sxx = 0.0, syy = 0.0, sxy = 0.0;
    double lambda_min = 0.0, lambda_max = 0.0;  // the smallest is the total-least-squares residual
};

Moments moments_of(const std::vector<core::Vec2>& p) {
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

CircleFit circle_fit(const std::vector<core::Vec2>& p, const Moments& m) {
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
    double length = 0.0, regularity = 0.0;          // sum and sample std of the n - 1 segment lengths
    double mean_curvature = 0.0, mean_ang_diff = 0.0;  // over the n - 2 interior triples
    double mean_iav = 0.0, std_iav = 0.0;
};

Boundary boundary_of(const std::vector<core::Vec2>& p) {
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

Neighbours neighbours_of(const core::LaserScan& scan, const Segmentation& seg, const Cluster& c,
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
double bulge_of(const std::vector<core::Vec2>& p, double width) {
    if (!(width > 1e-9)) return 0.0;
    const core::Vec2 chord = p.back() - p.front();
    const double sign = cross(chord, -p.front()) < 0.0 ? -1.0 : 1.0;
    double sum = 0.0;
    for (const auto& q : p) sum += cross(chord, q - p.front()) / width;
    return sign * sum / static_cast<double>(p.size()) / width;
}

}  // namespace

double LegFeatureExtractor::median(std::size_t axis) {
    const std::size_t n = pts_.size();
    scratch_.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = pts_[i][static_cast<Eigen::Index>(axis)];
    return median_of(scratch_, n);
}

void LegFeatureExtractor::compute(const core::LaserScan& scan, const Segmentation& seg, std::size_t k,
                                  float* out) {
    require(k < seg.clusters.size(), "LegFeatureExtractor::compute", "cluster", k, "out of range");
    require(seg.points.size() == scan.ranges.size() && seg.valid.size() == scan.ranges.size(),
            "LegFeatureExtractor::compute", "segmentation size", seg.points.size(), "does not match the scan");
    const Cluster& c = seg.clusters[k];
    const std::size_t n = c.count;
    if (pts_.capacity() < scan.ranges.size()) {  // once per scan size: no cluster is larger than the scan
        pts_.reserve(scan.ranges.size());
        scratch_.reserve(scan.ranges.size());
    }
    pts_.resize(n);
    for (std::size_t i = 0; i < n; ++i) pts_[i] = seg.points[seg.beams[c.begin + i]];
    const double nd = static_cast<double>(n);
    const auto& p = pts_;

    const Moments m = moments_of(p);
    const core::Vec2 median_point(median(0), median(1));
    double med_dev = 0.0;
    for (const auto& q : p) med_dev += (q - median_point).norm();
    med_dev /= nd;
    const double width = (p.front() - p.back()).norm();
    const CircleFit circle = circle_fit(p, m);
    const Boundary boundary = boundary_of(p);
    const Neighbours nb = neighbours_of(scan, seg, c, p);
    const double distance = median_point.norm();

    double rmin = scan.ranges[c.first_beam], rmax = rmin;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = scan.ranges[seg.beams[c.begin + i]];
        rmin = std::min(rmin, r);
        rmax = std::max(rmax, r);
    }
    const double inc = std::abs(scan.angle_increment);
    const double span = static_cast<double>(c.last_beam - c.first_beam);

    double f[kLegFeatureCount];
    f[kNumPoints] = nd;
    f[kStd] = n > 1 ? std::sqrt((m.sxx + m.syy) / (nd - 1.0)) : 0.0;
    f[kAvgMedianDev] = med_dev;
    f[kWidth] = width;
    f[kLinearity] = m.lambda_min;
    f[kCircularity] = circle.circularity;
    f[kRadius] = circle.radius;
    f[kBoundaryLength] = boundary.length;
    f[kBoundaryRegularity] = boundary.regularity;
    f[kMeanCurvature] = boundary.mean_curvature;
    f[kMeanAngDiff] = boundary.mean_ang_diff;
    f[kIav] = boundary.mean_iav;
    f[kStdIav] = boundary.std_iav;
    f[kDistance] = distance;
    f[kDistancePerPoint] = distance / nd;
    f[kOccludedPrev] = nb.occluded_prev;
    f[kOccludedNext] = nb.occluded_next;
    f[kPrevJump] = nb.prev_jump;
    f[kNextJump] = nb.next_jump;
    f[kCircleRms] = std::sqrt(circle.circularity / nd);
    f[kLinearityRms] = std::sqrt(m.lambda_min / nd);
    f[kAspect] = m.lambda_max > 0.0 ? m.lambda_min / m.lambda_max : 0.0;
    f[kAngularWidth] = span * inc * distance;
    f[kBeamFill] = nd / (span + 1.0);
    f[kDensityRatio] = width > 1e-9 ? std::min(10.0, (nd - 1.0) * inc * distance / width) : 10.0;
    f[kDepthExtent] = rmax - rmin;
    f[kBulge] = bulge_of(p, width);
    f[kOcclusionDepthPrev] = nb.depth_prev;
    f[kOcclusionDepthNext] = nb.depth_next;
    for (int i = 0; i < kLegFeatureCount; ++i) out[i] = static_cast<float>(f[i]);
}

}  // namespace emonav::perception
