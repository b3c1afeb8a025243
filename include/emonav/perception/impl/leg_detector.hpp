// Inline definitions of emonav/perception/leg_detector.hpp, which includes this file at its end: not for direct use.
// LegDetector: segmentation, features and forest per scan.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/perception/leg_detector.hpp"

#include <cmath>
#include <utility>

namespace emonav::perception {

EMONAV_INLINE void LegDetectorParams::validate() const {
    segmentation.validate();
    require(min_probability >= 0.0 && min_probability <= 1.0, "LegDetectorParams", "min_probability", min_probability,
            "must lie in [0, 1]");
    if (leg_threshold)
        require(*leg_threshold >= 0.0 && *leg_threshold <= 1.0, "LegDetectorParams", "leg_threshold", *leg_threshold,
                "must lie in [0, 1]");
}

namespace detail {
EMONAV_INLINE const LegDetectorParams& checked(const LegDetectorParams& p) {
    p.validate();
    return p;
}
}  // namespace detail

EMONAV_INLINE LegDetector::LegDetector(RandomForest forest, const LegDetectorParams& params)
    : forest_(std::move(forest)), params_(detail::checked(params)), segmenter_(params.segmentation) {
    require(!forest_.empty(), "LegDetector", "forest", "empty", "needs a trained or loaded forest");
    require(forest_.input_count() == static_cast<std::size_t>(kLegFeatureCount), "LegDetector", "forest.input_count()",
            forest_.input_count(), "does not match the leg feature count " + std::to_string(kLegFeatureCount));
}

EMONAV_INLINE const std::vector<LegCandidate>& LegDetector::detect(const core::LaserScan& scan) {
    segmenter_.segment(scan, seg_);
    const std::size_t n = seg_.clusters.size();
    features_.resize(n * kLegFeatureCount);
    probabilities_.resize(n);
    candidates_.clear();
    for (std::size_t k = 0; k < n; ++k) extractor_.compute(scan, seg_, k, features_.data() + k * kLegFeatureCount);
    forest_.predict_batch(features_.data(), n, kLegFeatureCount, probabilities_.data());
    for (std::size_t k = 0; k < n; ++k) {
        const float p = probabilities_[k];
        if (p < params_.min_probability) continue;
        const Cluster& c = seg_.clusters[k];
        candidates_.push_back({c.centroid, p, c.first_beam, c.last_beam, c.count});
    }
    return candidates_;
}

EMONAV_INLINE const std::vector<LegCandidate>& LegDetector::detect(const core::LaserScan& scan,
                                                                   const core::Pose2& sensor_pose) {
    sensor_pose.validate("LegDetector::detect: sensor_pose");
    detect(scan);
    for (auto& c : candidates_) c.position = sensor_pose.to_parent(c.position);
    return candidates_;
}

}  // namespace emonav::perception
