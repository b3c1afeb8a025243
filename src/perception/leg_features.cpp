// Leg features of a scan cluster (formulas in docs/perception.md).
#include "emonav/perception/leg_features.hpp"

#include <algorithm>
#include <cmath>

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
    double t = std::atan2(cross(a, b), a.dot(b));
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

std::vector<int> leg_feature_indices(LegFeatureSet set) {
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
    for (auto s : {LegFeatureSet::lt17, LegFeatureSet::all, LegFeatureSet::robust})
        if (text == to_string(s)) return s;
    throw field_error("feature set", "name", text, "expected lt17, all or robust");
}

std::string_view to_string(LegFeatureSet set) {
    switch (set) {
        case LegFeatureSet::lt17: return "lt17";
        case LegFeatureSet::all: return "all";
        case LegFeatureSet::robust: return "robust";
    }
    return "robust";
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

    // Mean, scatter matrix, coordinate-wise median.
    core::Vec2 mean = core::Vec2::Zero();
    for (const auto& q : p) mean += q;
    mean /= nd;
    double sxx = 0.0, syy = 0.0, sxy = 0.0;
    for (const auto& q : p) {
        const core::Vec2 d = q - mean;
        sxx += d.x() * d.x();
        syy += d.y() * d.y();
        sxy += d.x() * d.y();
    }
    scratch_.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = p[i].x();
    const double mdx = median_of(scratch_, n);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = p[i].y();
    const double mdy = median_of(scratch_, n);
    const core::Vec2 median(mdx, mdy);

    const double std_dev = n > 1 ? std::sqrt((sxx + syy) / (nd - 1.0)) : 0.0;
    double med_dev = 0.0;
    for (const auto& q : p) med_dev += (q - median).norm();
    med_dev /= nd;
    const double width = (p.front() - p.back()).norm();

    // Eigenvalues of the 2x2 scatter matrix: the smallest is the total-least-squares residual.
    const double tr = sxx + syy;
    const double disc = std::sqrt(std::max(0.0, 0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy));
    const double lambda_max = 0.5 * tr + disc;
    const double lambda_min = std::max(0.0, 0.5 * tr - disc);

    // Algebraic (Kasa) circle fit in centred coordinates u = p - mean: least squares of
    // 2 u.a + c = |u|^2; with sum u = 0 it decouples into S [a] = 0.5 sum u |u|^2 and c = mean |u|^2.
    double bx = 0.0, by = 0.0, zsum = 0.0;
    for (const auto& q : p) {
        const core::Vec2 u = q - mean;
        const double z = u.squaredNorm();
        bx += u.x() * z;
        by += u.y() * z;
        zsum += z;
    }
    const double det = sxx * syy - sxy * sxy;
    double radius = kMaxFitRadius;
    double circularity = lambda_min;  // the residual of the limiting circle, a straight line
    if (det > 1e-12 * tr * tr && det > 0.0) {
        const double ax = 0.5 * (syy * bx - sxy * by) / det;
        const double ay = 0.5 * (sxx * by - sxy * bx) / det;
        const double r2 = zsum / nd + ax * ax + ay * ay;
        const double r = std::sqrt(std::max(0.0, r2));
        if (r < kMaxFitRadius) {
            radius = r;
            const core::Vec2 center = mean + core::Vec2(ax, ay);
            circularity = 0.0;
            for (const auto& q : p) {
                const double e = r - (q - center).norm();
                circularity += e * e;
            }
        }
    }

    // Boundary: segment lengths.
    double blen = 0.0, blen_sq = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double d = (p[i + 1] - p[i]).norm();
        blen += d;
        blen_sq += d * d;
    }
    const double regularity = sample_std(nd - 1.0, blen, blen_sq);

    // Interior triples: curvature, angle differences, inscribed angles.
    double curv = 0.0, ang = 0.0, iav = 0.0, iav_sq = 0.0;
    const double triples = n >= 3 ? nd - 2.0 : 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const core::Vec2 a = p[i + 1] - p[i];
        const core::Vec2 b = p[i - 1] - p[i];
        const double la = a.norm(), lb = b.norm(), lc = (p[i + 1] - p[i - 1]).norm();
        if (la > 0.0 && lb > 0.0 && lc > 0.0) curv += 2.0 * std::abs(cross(a, b)) / (la * lb * lc);
        ang += angle_from_to(a, b);
        const double phi = angle_from_to(p.back() - p[i], p.front() - p[i]);
        iav += phi;
        iav_sq += phi * phi;
    }
    const double mean_curv = triples > 0.0 ? curv / triples : 0.0;
    const double mean_ang = triples > 0.0 ? ang / triples : 0.0;
    const double mean_iav = triples > 0.0 ? iav / triples : 0.0;
    const double std_iav = sample_std(triples, iav, iav_sq);

    const double distance = median.norm();

    // Neighbouring beams: occlusion flags, jumps, depths.
    const std::size_t nb = scan.ranges.size();
    const double r_first = scan.ranges[c.first_beam];
    const double r_last = scan.ranges[c.last_beam];
    const bool has_prev = c.first_beam > 0 && seg.valid[c.first_beam - 1];
    const bool has_next = c.last_beam + 1 < nb && seg.valid[c.last_beam + 1];
    const double r_prev = has_prev ? static_cast<double>(scan.ranges[c.first_beam - 1]) : 0.0;
    const double r_next = has_next ? static_cast<double>(scan.ranges[c.last_beam + 1]) : 0.0;
    const double occluded_prev = (has_prev && r_first < r_prev) ? 0.0 : 1.0;
    const double occluded_next = (has_next && r_last < r_next) ? 0.0 : 1.0;
    const double prev_jump = has_prev ? (p.front() - seg.points[c.first_beam - 1]).norm() : 0.0;
    const double next_jump = has_next ? (p.back() - seg.points[c.last_beam + 1]).norm() : 0.0;
    const double depth_prev = has_prev ? std::clamp(r_prev - r_first, -1.0, 1.0) : 1.0;
    const double depth_next = has_next ? std::clamp(r_next - r_last, -1.0, 1.0) : 1.0;

    double rmin = r_first, rmax = r_first;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = scan.ranges[seg.beams[c.begin + i]];
        rmin = std::min(rmin, r);
        rmax = std::max(rmax, r);
    }

    const double inc = std::abs(scan.angle_increment);
    const double span = static_cast<double>(c.last_beam - c.first_beam);
    const double angular_width = span * inc * distance;
    const double beam_fill = nd / (span + 1.0);
    const double density = width > 1e-9 ? std::min(10.0, (nd - 1.0) * inc * distance / width) : 10.0;

    // Bulge: mean signed distance from the chord, positive on the sensor's side.
    double bulge = 0.0;
    if (width > 1e-9) {
        const core::Vec2 chord = p.back() - p.front();
        const double s0 = cross(chord, -p.front());
        const double sign = s0 < 0.0 ? -1.0 : 1.0;
        double sum = 0.0;
        for (const auto& q : p) sum += cross(chord, q - p.front()) / width;
        bulge = sign * sum / nd / width;
    }

    double f[kLegFeatureCount];
    f[kNumPoints] = nd;
    f[kStd] = std_dev;
    f[kAvgMedianDev] = med_dev;
    f[kWidth] = width;
    f[kLinearity] = lambda_min;
    f[kCircularity] = circularity;
    f[kRadius] = radius;
    f[kBoundaryLength] = blen;
    f[kBoundaryRegularity] = regularity;
    f[kMeanCurvature] = mean_curv;
    f[kMeanAngDiff] = mean_ang;
    f[kIav] = mean_iav;
    f[kStdIav] = std_iav;
    f[kDistance] = distance;
    f[kDistancePerPoint] = distance / nd;
    f[kOccludedPrev] = occluded_prev;
    f[kOccludedNext] = occluded_next;
    f[kPrevJump] = prev_jump;
    f[kNextJump] = next_jump;
    f[kCircleRms] = std::sqrt(circularity / nd);
    f[kLinearityRms] = std::sqrt(lambda_min / nd);
    f[kAspect] = lambda_max > 0.0 ? lambda_min / lambda_max : 0.0;
    f[kAngularWidth] = angular_width;
    f[kBeamFill] = beam_fill;
    f[kDensityRatio] = density;
    f[kDepthExtent] = rmax - rmin;
    f[kBulge] = bulge;
    f[kOcclusionDepthPrev] = depth_prev;
    f[kOcclusionDepthNext] = depth_next;
    for (int i = 0; i < kLegFeatureCount; ++i) out[i] = static_cast<float>(f[i]);
}

}  // namespace emonav::perception
