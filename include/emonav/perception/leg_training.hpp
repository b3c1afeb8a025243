#pragma once
/// \file
/// The training recipe of a leg model (features, rows, forest, decision threshold), training on labelled
/// scans with the threshold calibrated on held-out recordings, and cross-validation that holds out whole
/// recordings. One recipe for `emonav legs train|cv`, the simulator's in-process forest and the shipped
/// model; its defaults were chosen by held-out recordings (docs/perception.md, "Model selection").
/// Compiled: link emonav::emonav.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "emonav/perception/leg_dataset.hpp"
#include "emonav/perception/leg_features.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/segmentation.hpp"

namespace emonav::perception {

/// The recipe. Defaults: chosen by held-out recordings (docs/perception.md, "Model selection"): leave one
/// recording out of leg_tracker's training recordings at their own and at 2x and 3x coarser resolution,
/// and real-to-simulated transfer. They coincide with leg_tracker's recipe (2 features per split, 1 negative
/// in 50, no class weights) plus all features and resolution augmentation.
struct LegTrainingParams {
    /// The forest: ForestParams' leg_tracker defaults (100 trees, depth 20, min split 2) with
    /// features_per_split 2 and balance none (leg_tracker's), see leg_forest_defaults().
    ForestParams forest = leg_forest_defaults();
    /// The features the trees may split on (sets forest.active_features when training); model selection:
    /// `all` transferred to new recordings and sensors better than `robust` and `lt17`.
    LegFeatureSet features = LegFeatureSet::all;
    /// When not empty: these feature indices (LegFeature) instead of `features`.
    std::vector<int> feature_indices;
    /// [-] keep every k-th negative cluster (in row order); 1 keeps all. 50 (leg_tracker's undersampling):
    /// model selection found it transfers to new scenes far better than all negatives with class weights.
    /// >= 1
    int negative_keep_every = 50;
    /// The decision threshold stored with the model; empty: calibrated (best F1 over the pooled
    /// out-of-fold predictions of calibration_folds folds of whole recordings). In [0, 1] when set.
    std::optional<double> threshold;
    /// [folds] folds of whole recordings for the calibration; >= 2
    int calibration_folds = 3;
    /// Resolution augmentation: for each k here, every training scan also joins the training set seen
    /// at k times coarser angular resolution (decimate_scan, offset scan_id mod k). Each k in [2, 16].
    /// {2, 3}: leg_tracker's 0.35 deg scans also teach 0.7 and 1.05 deg (low-cost lidars).
    std::vector<int> augment_decimation{2, 3};
    SegmentationParams segmentation;  ///< leg_tracker's segmentation

    /// The forest defaults of the recipe (ForestParams with the fields model selection changed).
    static ForestParams leg_forest_defaults();
    /// Throws emonav::Error naming LegTrainingParams (or the nested struct), the field and the value.
    void validate() const;
};

/// The rows a recipe trains on: every positive and every negative_keep_every-th negative, in row order.
TrainingSet training_rows(const TrainingSet& all, int negative_keep_every);

/// What train_leg_model did.
struct LegTrainingReport {
    std::size_t scans = 0;      ///< scans read
    std::size_t rows = 0;       ///< training rows (after negative sampling)
    std::size_t positives = 0;  ///< of which positive
    std::size_t ignored = 0;    ///< clusters the labelling rule left out
    bool calibrated = false;    ///< the threshold came from held-out recordings
    std::size_t calibration_folds = 0;
    BestThreshold calibration;  ///< the chosen threshold and its pooled out-of-fold F1
    OutOfBag out_of_bag;        ///< when params.forest.out_of_bag
};

/// Trains a leg model on `scans`: samples (extract_leg_samples), rows (training_rows), forest, and the
/// decision threshold (fixed, or calibrated on held-out recordings; when the scans have too few
/// recordings for calibration_folds folds with positives held out, 0.5 and report->calibrated = false).
/// Throws emonav::Error on invalid params or data the forest cannot train on (e.g. a single class).
RandomForest train_leg_model(const std::vector<LabelledScan>& scans, const LegTrainingParams& params,
                             LegTrainingReport* report = nullptr);

/// What cross-validation scores and how.
struct CvOptions {
    CvSplit split = CvSplit::recordings;  ///< leave one recording out
    int folds = 3;                        ///< for CvSplit::folds
    double threshold = 0.5;               ///< metrics at p > threshold; in [0, 1]
    /// [m] when set, only held-out clusters whose distance (median point range) lies in [first, second]
    /// are scored.
    std::optional<std::pair<double, double>> eval_range;
    /// Held-out scans are scored at this many times coarser angular resolution (decimate_scan, offset
    /// scan_id mod k): a new sensor's resolution on top of a new recording. >= 1 (1: as recorded).
    int test_decimation = 1;
};

/// The held-out scores of one fold.
struct CvFoldScore {
    std::vector<std::string> held_out;  ///< recordings (or datasets) of the fold
    std::size_t train_rows = 0;
    std::size_t clusters = 0;  ///< scored held-out clusters
    std::size_t positives = 0;
    /// All metrics, when the fold holds both classes.
    std::optional<BinaryMetrics> metrics;
    /// The fold's own best-F1 threshold, when it holds both classes.
    std::optional<BestThreshold> best;
    /// Recall at the threshold, when the fold holds positives; false-positive rate when it holds negatives.
    std::optional<double> recall, false_positive_rate;
    /// ROC AUC of this fold's held-out clusters against the other class's held-out clusters of all folds
    /// (its positives against every out-of-fold negative, or its negatives against every positive).
    std::optional<double> pooled_auc;
};

/// Cross-validation results.
struct CvResult {
    std::vector<CvFoldScore> folds;
    BinaryMetrics pooled;               ///< over all out-of-fold predictions
    std::optional<BestThreshold> best;  ///< best-F1 threshold of the pooled predictions (needs positives)
    std::vector<float> probability;     ///< out-of-fold prediction per scored cluster
    std::vector<std::uint8_t> label;
    std::vector<int> fold;            ///< its fold
    std::vector<std::uint32_t> scan;  ///< its source scan (index into the scans given)
};

/// For each fold of options.split: trains params' recipe on the other folds' scans plus `extra_train`
/// (which is never scored), and scores the held-out fold. The threshold is not calibrated per fold;
/// metrics use options.threshold and `best` reports the pooled best-F1 threshold. Throws emonav::Error on
/// invalid options or params, or a fold whose training rows hold a single class.
CvResult cross_validate_legs(const std::vector<LabelledScan>& scans, const std::vector<LabelledScan>& extra_train,
                             const LegTrainingParams& params, const CvOptions& options);

}  // namespace emonav::perception
