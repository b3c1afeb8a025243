#pragma once
/// \file
/// From labelled scans to labelled cluster samples, grouped cross-validation folds, and the metrics of a
/// binary classifier (precision, recall, F1, ROC AUC, average precision).

#include <cstdint>
#include <string>
#include <vector>

#include "emonav/perception/leg_features.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/segmentation.hpp"

namespace emonav::perception {

/// The label of a cluster derived from its beams' labels.
enum class ClusterLabel : std::int8_t { ignored = -1, negative = 0, positive = 1 };

/// The cluster labelling rule: positive when at least half of the cluster's valid beams carry 1,
/// negative when none carries 1 and at least half carry 0, ignored otherwise. Every beam of a cluster
/// made by Segmenter is valid. Throws emonav::Error when `beam_labels` is shorter than the scan or `k`
/// is out of range.
ClusterLabel label_cluster(const std::vector<std::int8_t>& beam_labels, const Segmentation& seg, std::size_t k);

/// Labelled cluster samples of a set of scans.
struct LegSamples {
    TrainingSet set;                       ///< kLegFeatureCount features per row, label 1 = leg
    std::vector<std::uint32_t> scan;       ///< index of the source scan of each row
    std::size_t ignored = 0;               ///< clusters left out by the labelling rule
};

/// Segments every scan, labels its clusters with label_cluster and appends the features of the positive
/// and negative ones to `out` (whose set.dims is set to kLegFeatureCount). Throws emonav::Error on
/// invalid params or a scan whose labels are not one per beam.
void extract_leg_samples(const std::vector<LabelledScan>& scans, const SegmentationParams& params, LegSamples& out);

/// Assigns every scan to one of `folds` cross-validation folds, grouped by source recording (`file`):
/// recordings are dealt round-robin (in order of first appearance, by class) so that each fold holds whole
/// recordings; a class whose scans come from fewer than `folds` recordings (e.g. one negative recording)
/// has each of those recordings cut into `folds` contiguous blocks in row (time) order instead, block j
/// going to fold j. A recording's class is "positive" when any of its beams is labelled 1. Returns one
/// fold index in [0, folds) per scan. Throws emonav::Error when folds < 2.
std::vector<int> grouped_folds(const std::vector<LabelledScan>& scans, int folds);

/// Scores of a binary classifier on labelled samples.
struct BinaryMetrics {
    std::size_t clusters = 0;   ///< samples scored
    std::size_t positives = 0;  ///< of which label 1
    std::size_t true_positives = 0;
    std::size_t false_positives = 0;
    double threshold = 0.5;     ///< predicted positive when p > threshold
    /// Each metric below is NaN when it is undefined on these samples (never a made-up 0 or 0.5):
    double precision = 0.0;     ///< TP / (TP + FP); NaN when nothing is predicted positive
    double recall = 0.0;        ///< TP / positives; NaN when there are no positives
    double f1 = 0.0;            ///< 2 P R / (P + R), 0 when P + R = 0; NaN when P or R is undefined
    double auc = 0.0;           ///< ROC AUC (Mann-Whitney, ties count 1/2); NaN unless both classes occur
    double ap = 0.0;            ///< average precision: sum over thresholds of (R_k - R_{k-1}) P_k (sklearn); NaN without positives

    /// The names of the undefined (NaN) metrics, e.g. "recall, f1, auc, ap"; empty when all are defined.
    std::string undefined() const;
    /// Why they are undefined, e.g. "120 clusters, 0 positive: recall, f1, auc and ap need a positive";
    /// empty when all are defined.
    std::string undefined_reason() const;
};

/// Computes BinaryMetrics of probabilities `p` against labels `y` (0/1) at `threshold`.
/// Throws emonav::Error when the sizes differ or a label is not 0/1.
BinaryMetrics evaluate_binary(const std::vector<float>& p, const std::vector<std::uint8_t>& y, double threshold = 0.5);

}  // namespace emonav::perception
