#pragma once
/// \file
/// LegDetector: laser scan -> leg candidates (segmentation, features, random forest).

#include <cstdint>
#include <optional>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/leg_features.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/perception/segmentation.hpp"

namespace emonav::perception {

/// Parameters of the leg detector.
struct LegDetectorParams {
    SegmentationParams segmentation;  ///< leg_tracker's segmentation defaults
    /// [probability] candidates below are not reported; leg_tracker `detection_threshold` -1 reports all
    /// clusters, emonav reports all (0). In [0, 1].
    double min_probability = 0.0;
    /// [probability] a candidate is a leg when its probability is > this (threshold()). Empty (the
    /// default): the forest's decision_threshold(), chosen on held-out recordings when the model was
    /// trained (0.5 for an uncalibrated model). In [0, 1] when set.
    std::optional<double> leg_threshold;

    /// Throws emonav::Error naming LegDetectorParams (or SegmentationParams), the field and the value.
    void validate() const;
};

/// One cluster scored by the classifier.
struct LegCandidate {
    core::Vec2 position = core::Vec2::Zero();  ///< cluster centroid [m]: sensor frame, or the parent frame of
                                               ///< the pose given to detect()
    float probability = 0.0f;                  ///< forest probability of being a leg, [0, 1]
    std::uint32_t first_beam = 0;              ///< beam span of the cluster
    std::uint32_t last_beam = 0;
    std::uint32_t points = 0;  ///< number of points
};

/// Detects leg candidates in scans. Owns the forest and all scratch buffers: no allocation per scan after
/// the first scans of the largest size. Not thread-safe; one detector per thread (copies are independent).
class LegDetector {
public:
    /// Throws emonav::Error when the forest is empty or does not take kLegFeatureCount inputs, or when
    /// `params` are invalid.
    explicit LegDetector(RandomForest forest, const LegDetectorParams& params = {});

    /// Candidates of `scan` with positions in the sensor frame, in beam order. The reference stays valid
    /// until the next call. Throws emonav::Error when scan.validate() fails.
    const std::vector<LegCandidate>& detect(const core::LaserScan& scan);
    /// As detect(scan), with positions mapped into the parent frame of `sensor_pose` (e.g. the map).
    const std::vector<LegCandidate>& detect(const core::LaserScan& scan, const core::Pose2& sensor_pose);

    /// The segmentation of the last scan.
    const Segmentation& segmentation() const { return seg_; }
    /// Feature rows (kLegFeatureCount floats each) of all clusters of the last scan, in cluster order.
    const std::vector<float>& features() const { return features_; }
    /// Forest probability of every cluster of the last scan, in cluster order.
    const std::vector<float>& probabilities() const { return probabilities_; }
    const RandomForest& forest() const { return forest_; }
    const LegDetectorParams& params() const { return params_; }
    /// The decision threshold in use: params().leg_threshold, else forest().decision_threshold(). Feed it
    /// to PeopleTrackerParams::min_leg_probability so that the tracker uses the calibrated threshold.
    double threshold() const { return params_.leg_threshold ? *params_.leg_threshold : forest_.decision_threshold(); }

private:
    RandomForest forest_;
    LegDetectorParams params_;
    Segmenter segmenter_;
    LegFeatureExtractor extractor_;
    Segmentation seg_;
    std::vector<float> features_;
    std::vector<float> probabilities_;
    std::vector<LegCandidate> candidates_;
};

}  // namespace emonav::perception

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/perception/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/perception/impl/leg_detector.hpp"
#endif
