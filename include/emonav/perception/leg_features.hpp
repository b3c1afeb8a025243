#pragma once
/// \file
/// Geometric features of a scan cluster for leg classification: the 17 of leg_tracker (computed
/// correctly: true total-least-squares linearity, the real fitted radius), leg_detector's two jump
/// distances, and range-robust extras. Formulas are in docs/perception.md.

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/segmentation.hpp"

namespace emonav::perception {

/// Index of each feature in a feature vector. 0..16 are leg_tracker's 17 in its order.
enum LegFeature : int {
    kNumPoints = 0,       ///< n [points]
    kStd,                 ///< sqrt(sum |p - mean|^2 / (n - 1)) [m]
    kAvgMedianDev,        ///< mean |p - coordinate-wise median| [m]
    kWidth,               ///< |p_1 - p_n| [m]
    kLinearity,           ///< smallest eigenvalue of the scatter matrix (TLS residual sum of squares) [m^2]
    kCircularity,         ///< sum (r_c - |p - c|)^2 of the algebraic circle fit [m^2]
    kRadius,              ///< fitted circle radius r_c, capped at kMaxFitRadius [m]
    kBoundaryLength,      ///< sum |p_{k+1} - p_k| [m]
    kBoundaryRegularity,  ///< sample std of the n - 1 segment lengths [m]
    kMeanCurvature,       ///< mean Menger curvature of consecutive triples [1/m]
    kMeanAngDiff,         ///< mean angle at p_k from p_{k+1} - p_k to p_{k-1} - p_k, in [0, 2 pi) [rad]
    kIav,                 ///< mean inscribed angle at p_k from p_n - p_k to p_1 - p_k, in [0, 2 pi) [rad]
    kStdIav,              ///< sample std of those inscribed angles [rad]
    kDistance,            ///< |coordinate-wise median point| [m]
    kDistancePerPoint,    ///< distance / n [m]
    kOccludedPrev,        ///< 1 unless beam first-1 is valid and farther than beam first (leg_tracker) [0/1]
    kOccludedNext,        ///< 1 unless beam last+1 is valid and farther than beam last [0/1]
    kPrevJump,            ///< |p_first - p_{first-1}|, 0 when that beam is absent or invalid (leg_detector) [m]
    kNextJump,            ///< |p_last - p_{last+1}|, same rule [m]
    kCircleRms,           ///< sqrt(circularity / n) [m]
    kLinearityRms,        ///< sqrt(linearity / n) [m]
    kAspect,              ///< smallest / largest scatter eigenvalue, in [0, 1]
    kAngularWidth,        ///< (last_beam - first_beam) |angle_increment| distance [m]
    kBeamFill,            ///< n / (last_beam - first_beam + 1), in (0, 1]
    kDensityRatio,        ///< (n - 1) |angle_increment| distance / width, capped at 10
    kDepthExtent,         ///< max range - min range over the cluster's beams [m]
    kBulge,               ///< mean signed distance from the chord p_1 p_n (toward the sensor > 0) / width
    kOcclusionDepthPrev,  ///< clamp(r_{first-1} - r_first, -1, 1); +1 when that beam is absent or invalid [m]
    kOcclusionDepthNext,  ///< clamp(r_{last+1} - r_last, -1, 1); same rule [m]
    kLegFeatureCount      ///< number of features (29)
};

/// Cap of the fitted circle radius (nearly straight clusters) [m].
inline constexpr double kMaxFitRadius = 10.0;

/// Short snake_case names of the features, by index.
std::string_view leg_feature_name(int index);
/// The index of the feature called `name` (leg_feature_name); throws emonav::Error naming it otherwise.
int leg_feature_index(std::string_view name);

/// Named subsets of the features a forest may split on.
enum class LegFeatureSet {
    lt17,    ///< leg_tracker's 17 (indices 0..16)
    all,     ///< all kLegFeatureCount features
    robust,  ///< all but the range-dependent num_points, distance and distance_per_point
    /// the features that keep their meaning across angular resolutions, range noise and ranges: shape in
    /// metres and angles (no point counts, sums over points or point-to-point curvature) and the
    /// neighbouring beams' occlusion
    portable,
};

/// The feature indices of a set, ascending.
std::vector<int> leg_feature_indices(LegFeatureSet set);
/// Parses "lt17" | "all" | "robust" | "portable"; throws emonav::Error naming the text otherwise.
LegFeatureSet parse_leg_feature_set(std::string_view text);
/// "lt17" | "all" | "robust" | "portable".
std::string_view to_string(LegFeatureSet set);

/// Computes feature vectors of clusters. Holds scratch buffers: no allocation per call once they have
/// grown to the largest cluster. Not thread-safe; one extractor per thread.
class LegFeatureExtractor {
public:
    /// Writes the kLegFeatureCount features of cluster `k` of `seg` (made from `scan` by a Segmenter)
    /// into out[0 .. kLegFeatureCount). `out` is caller-owned. Throws emonav::Error when k is out of range
    /// or the segmentation does not match the scan's size.
    void compute(const core::LaserScan& scan, const Segmentation& seg, std::size_t k, float* out);

private:
    /// The median of the current cluster's x (axis 0) or y (axis 1) coordinates.
    double median(std::size_t axis);

    std::vector<core::Vec2> pts_;
    std::vector<double> scratch_;
};

}  // namespace emonav::perception

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/perception/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/perception/impl/leg_features.hpp"
#endif
