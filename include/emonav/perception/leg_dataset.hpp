#pragma once
/// \file
/// From labelled scans to labelled cluster samples, grouped cross-validation folds, and the metrics of a
/// binary classifier (precision, recall, F1, ROC AUC, average precision).
/// Compiled: link emonav::emonav.

#include <cstdint>
#include <string>
#include <string_view>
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
    TrainingSet set;                  ///< kLegFeatureCount features per row, label 1 = leg
    std::vector<std::uint32_t> scan;  ///< index of the source scan of each row
    std::size_t ignored = 0;          ///< clusters left out by the labelling rule
};

/// Segments every scan, labels its clusters with label_cluster and appends the features of the positive
/// and negative ones to `out` (whose set.dims is set to kLegFeatureCount). Throws emonav::Error on
/// invalid params or a scan whose labels are not one per beam.
void extract_leg_samples(const std::vector<LabelledScan>& scans, const SegmentationParams& params, LegSamples& out);

/// `scan` seen by a sensor with `keep_every` times coarser angular resolution: beams offset, offset +
/// keep_every, ... with their labels (same dataset, file, topic, id and stamp; angle_min and
/// angle_increment adjusted). Throws emonav::Error when keep_every < 1, offset is not in [0, keep_every)
/// or fewer than two beams would remain.
LabelledScan decimate_scan(const LabelledScan& scan, int keep_every, int offset = 0);

/// The recording a scan belongs to, the unit that cross-validation never splits: its dataset, file and
/// topic ("dataset|file|topic"). One file can hold several sensors (leg_tracker's negative recording has
/// three scanners as three topics); each is a recording of its own.
std::string recording_of(const LabelledScan& scan);

/// How cross-validation holds data out. Every split holds out whole recordings (recording_of): no
/// recording has scans on both sides of a fold, and scans are never split at random or out of bag.
enum class CvSplit {
    recordings,  ///< leave one recording out: one fold per recording
    folds,       ///< k folds of whole recordings, dealt round-robin per class (see grouped_folds)
    datasets,    ///< leave one dataset out: one fold per dataset (e.g. simulated versus real, both ways)
};
/// "recordings" | "folds" | "datasets".
std::string_view to_string(CvSplit split);
/// Parses the names of to_string; throws emonav::Error naming the text otherwise.
CvSplit parse_cv_split(std::string_view text);

/// The folds of a split: one fold index per scan, in [0, fold count), and the held-out recordings (or
/// datasets) of each fold.
struct CvFolds {
    std::vector<int> fold_of_scan;                   ///< per scan
    std::vector<std::vector<std::string>> held_out;  ///< per fold: recording_of() names, or dataset names
    std::size_t count() const { return held_out.size(); }
};

/// Assigns every scan to a fold of `split`. For CvSplit::folds, recordings are dealt round-robin in order
/// of first appearance, the positive recordings (any beam labelled 1) first and then the negative ones
/// continuing the count, to `folds` folds; a fold may lack a class when there are fewer recordings of it
/// than folds. `folds` is used by CvSplit::folds only. Throws emonav::Error when there are fewer than two
/// folds (too few recordings or datasets, or folds < 2).
CvFolds make_cv_folds(const std::vector<LabelledScan>& scans, CvSplit split, int folds = 3);

/// make_cv_folds(scans, CvSplit::folds, folds).fold_of_scan: `folds` folds of whole recordings. For
/// leg_tracker's training scans (six positive recordings, one negative file of three scanners) 3 folds
/// hold two positive recordings and one negative scanner each.
std::vector<int> grouped_folds(const std::vector<LabelledScan>& scans, int folds);

/// Scores of a binary classifier on labelled samples.
struct BinaryMetrics {
    std::size_t clusters = 0;   ///< samples scored
    std::size_t positives = 0;  ///< of which label 1
    std::size_t true_positives = 0;
    std::size_t false_positives = 0;
    double threshold = 0.5;  ///< predicted positive when p > threshold
    /// Each metric below is NaN when it is undefined on these samples (never a made-up 0 or 0.5):
    double precision = 0.0;  ///< TP / (TP + FP); NaN when nothing is predicted positive
    double recall = 0.0;     ///< TP / positives; NaN when there are no positives
    double f1 = 0.0;         ///< 2 P R / (P + R), 0 when P + R = 0; NaN when P or R is undefined
    double auc = 0.0;        ///< ROC AUC (Mann-Whitney, ties count 1/2); NaN unless both classes occur
    double ap =
        0.0;  ///< average precision: sum over thresholds of (R_k - R_{k-1}) P_k (sklearn); NaN without positives

    /// The names of the undefined (NaN) metrics, e.g. "recall, f1, auc, ap"; empty when all are defined.
    std::string undefined() const;
    /// Why they are undefined, e.g. "120 clusters, 0 positive: recall, f1, auc and ap need a positive";
    /// empty when all are defined.
    std::string undefined_reason() const;
};

/// The threshold that maximises F1 (positive when p > threshold) and that F1: over every cut between two
/// consecutive distinct scores (the cut is their midpoint; below the lowest score it is half of it, 0 for a
/// lowest score of 0). Ties between cuts go to the higher threshold. Throws emonav::Error when the sizes
/// differ, a label is not 0/1 or there is no positive.
struct BestThreshold {
    double threshold = 0.5;
    double f1 = 0.0;
};
BestThreshold best_f1_threshold(const std::vector<float>& p, const std::vector<std::uint8_t>& y);

/// Computes BinaryMetrics of probabilities `p` against labels `y` (0/1) at `threshold`.
/// Throws emonav::Error when the sizes differ or a label is not 0/1.
BinaryMetrics evaluate_binary(const std::vector<float>& p, const std::vector<std::uint8_t>& y, double threshold = 0.5);

}  // namespace emonav::perception
