// The leg training recipe, threshold calibration and recording-held-out cross-validation.
#include "emonav/perception/leg_training.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace emonav::perception {

ForestParams LegTrainingParams::leg_forest_defaults() {
    ForestParams p;
    p.features_per_split = 2;        // leg_tracker
    p.balance = ClassBalance::none;  // leg_tracker (with its 1/50 negatives)
    p.out_of_bag = false;            // model selection uses held-out recordings, never out-of-bag samples
    return p;
}

void LegTrainingParams::validate() const {
    forest.validate();
    segmentation.validate();
    require(negative_keep_every >= 1, "LegTrainingParams", "negative_keep_every", negative_keep_every, "must be >= 1");
    if (threshold)
        require(*threshold >= 0.0 && *threshold <= 1.0, "LegTrainingParams", "threshold", *threshold,
                "must lie in [0, 1]");
    require(calibration_folds >= 2, "LegTrainingParams", "calibration_folds", calibration_folds, "must be >= 2");
    for (int f : feature_indices)
        require(f >= 0 && f < kLegFeatureCount, "LegTrainingParams", "feature_indices", f, "not a leg feature index");
    for (int k : augment_decimation)
        require(k >= 2 && k <= 16, "LegTrainingParams", "augment_decimation", k, "each must lie in [2, 16]");
}

TrainingSet training_rows(const TrainingSet& all, int negative_keep_every) {
    require(negative_keep_every >= 1, "training_rows", "negative_keep_every", negative_keep_every, "must be >= 1");
    TrainingSet out;
    out.dims = all.dims;
    std::size_t negatives = 0;
    for (std::size_t i = 0; i < all.rows(); ++i) {
        if (all.y[i] == 0 && (negatives++ % static_cast<std::size_t>(negative_keep_every)) != 0) continue;
        out.add(all.row(i), all.y[i]);
    }
    return out;
}

namespace {

ForestParams forest_of(const LegTrainingParams& params) {
    ForestParams fp = params.forest;
    fp.active_features = params.feature_indices.empty() ? leg_feature_indices(params.features) : params.feature_indices;
    return fp;
}

bool has_both_classes(const TrainingSet& set) {
    bool pos = false, neg = false;
    for (auto v : set.y) (v ? pos : neg) = true;
    return pos && neg;
}

/// `scans` at k times coarser resolution (offset scan_id mod k), one copy per k.
std::vector<LabelledScan> decimated(const std::vector<LabelledScan>& scans, int k) {
    std::vector<LabelledScan> out;
    out.reserve(scans.size());
    for (const auto& s : scans) {
        const int offset =
            static_cast<int>(static_cast<unsigned long long>(s.scan_id) % static_cast<unsigned long long>(k));
        out.push_back(decimate_scan(s, k, offset));
    }
    return out;
}

/// The samples of `scans` and of each augmentation copy; `scan` indices refer to `scans` throughout.
LegSamples training_samples(const std::vector<LabelledScan>& scans, const LegTrainingParams& params) {
    LegSamples out;
    extract_leg_samples(scans, params.segmentation, out);
    for (int k : params.augment_decimation) extract_leg_samples(decimated(scans, k), params.segmentation, out);
    return out;
}

/// Out-of-fold predictions over the folds (one model per fold): each fold trains on the rows of `train`
/// outside it (plus every row of `extra`) and scores the rows of `test` inside it. Returns false when a
/// fold's training rows hold a single class and `strict` is false (throws when it is true).
struct FoldRun {
    std::vector<float> p;
    std::vector<std::uint8_t> y;
    std::vector<int> fold;
    std::vector<std::uint32_t> scan;
    std::vector<std::size_t> train_rows;
};

bool run_folds(const LegSamples& train_samples, const LegSamples& test_samples, const std::vector<int>& fold_of_scan,
               std::size_t fold_count, const TrainingSet* extra, const LegTrainingParams& params,
               const CvOptions* options, bool strict, FoldRun& out) {
    const ForestParams fp = forest_of(params);
    for (std::size_t k = 0; k < fold_count; ++k) {
        TrainingSet train, test;
        std::vector<std::uint32_t> test_scan;
        train.dims = test.dims = kLegFeatureCount;
        for (std::size_t i = 0; i < train_samples.set.rows(); ++i)
            if (fold_of_scan[train_samples.scan[i]] != static_cast<int>(k))
                train.add(train_samples.set.row(i), train_samples.set.y[i]);
        for (std::size_t i = 0; i < test_samples.set.rows(); ++i) {
            if (fold_of_scan[test_samples.scan[i]] != static_cast<int>(k)) continue;
            if (options && options->eval_range) {
                const double d = test_samples.set.row(i)[kDistance];
                if (d < options->eval_range->first || d > options->eval_range->second) continue;
            }
            test.add(test_samples.set.row(i), test_samples.set.y[i]);
            test_scan.push_back(test_samples.scan[i]);
        }
        if (extra)
            for (std::size_t i = 0; i < extra->rows(); ++i) train.add(extra->row(i), extra->y[i]);
        train = training_rows(train, params.negative_keep_every);
        if (!has_both_classes(train)) {
            require(!strict, "cross-validation", "fold " + std::to_string(k) + " training rows", train.rows(),
                    "hold a single class: hold out fewer recordings or add --extra-train scans of the other class");
            return false;
        }
        out.train_rows.push_back(train.rows());
        if (test.rows() == 0) continue;
        const RandomForest forest = RandomForest::train(train, fp);
        const std::size_t at = out.p.size();
        out.p.resize(at + test.rows());
        forest.predict_batch(test.x.data(), test.rows(), test.dims, out.p.data() + at);
        out.y.insert(out.y.end(), test.y.begin(), test.y.end());
        out.fold.insert(out.fold.end(), test.rows(), static_cast<int>(k));
        out.scan.insert(out.scan.end(), test_scan.begin(), test_scan.end());
    }
    return true;
}

/// Mann-Whitney AUC of the positives against the negatives among rows selected by `use_pos`/`use_neg`.
double auc_of(const FoldRun& r, const std::vector<char>& use_pos, const std::vector<char>& use_neg) {
    std::vector<float> p;
    std::vector<std::uint8_t> y;
    for (std::size_t i = 0; i < r.p.size(); ++i)
        if ((r.y[i] && use_pos[i]) || (!r.y[i] && use_neg[i])) {
            p.push_back(r.p[i]);
            y.push_back(r.y[i]);
        }
    return evaluate_binary(p, y).auc;
}

}  // namespace

RandomForest train_leg_model(const std::vector<LabelledScan>& scans, const LegTrainingParams& params,
                             LegTrainingReport* report) {
    params.validate();
    const LegSamples samples = training_samples(scans, params);
    const TrainingSet rows = training_rows(samples.set, params.negative_keep_every);
    LegTrainingReport r;
    r.scans = scans.size();
    r.rows = rows.rows();
    for (auto v : rows.y) r.positives += v;
    r.ignored = samples.ignored;

    OutOfBag* oob = params.forest.out_of_bag ? &r.out_of_bag : nullptr;
    RandomForest forest = RandomForest::train(rows, forest_of(params), oob);
    if (params.threshold) {
        forest.set_decision_threshold(*params.threshold);
    } else {
        std::set<std::string> recordings;
        for (const auto& s : scans) recordings.insert(recording_of(s));
        const int folds = static_cast<int>(
            std::min<std::size_t>(static_cast<std::size_t>(params.calibration_folds), recordings.size()));
        FoldRun run;
        if (folds >= 2) {
            const CvFolds cv = make_cv_folds(scans, CvSplit::folds, folds);
            LegTrainingParams fold_params = params;
            fold_params.forest.out_of_bag = false;
            LegSamples test;
            extract_leg_samples(scans, params.segmentation, test);
            const bool ok =
                run_folds(samples, test, cv.fold_of_scan, cv.count(), nullptr, fold_params, nullptr, false, run);
            const bool any_positive = std::find(run.y.begin(), run.y.end(), 1) != run.y.end();
            if (ok && any_positive) {
                r.calibration = best_f1_threshold(run.p, run.y);
                r.calibrated = true;
                r.calibration_folds = cv.count();
                forest.set_decision_threshold(r.calibration.threshold);
            }
        }
    }
    if (report) *report = std::move(r);
    return forest;
}

CvResult cross_validate_legs(const std::vector<LabelledScan>& scans, const std::vector<LabelledScan>& extra_train,
                             const LegTrainingParams& params, const CvOptions& options) {
    params.validate();
    require(options.threshold >= 0.0 && options.threshold <= 1.0, "CvOptions", "threshold", options.threshold,
            "must lie in [0, 1]");
    if (options.eval_range)
        require(options.eval_range->first <= options.eval_range->second, "CvOptions", "eval_range",
                options.eval_range->first, "expected LO <= HI");
    require(options.test_decimation >= 1 && options.test_decimation <= 16, "CvOptions", "test_decimation",
            options.test_decimation, "must lie in [1, 16]");
    const CvFolds cv = make_cv_folds(scans, options.split, options.folds);
    const LegSamples train_samples = training_samples(scans, params);
    LegSamples test_samples;
    extract_leg_samples(options.test_decimation > 1 ? decimated(scans, options.test_decimation) : scans,
                        params.segmentation, test_samples);
    LegSamples extra;
    extra.set.dims = kLegFeatureCount;
    if (!extra_train.empty()) extra = training_samples(extra_train, params);
    LegTrainingParams fold_params = params;
    fold_params.forest.out_of_bag = false;
    FoldRun run;
    run_folds(train_samples, test_samples, cv.fold_of_scan, cv.count(), extra_train.empty() ? nullptr : &extra.set,
              fold_params, &options, true, run);

    CvResult out;
    out.pooled = evaluate_binary(run.p, run.y, options.threshold);
    if (out.pooled.positives > 0) out.best = best_f1_threshold(run.p, run.y);
    const bool pooled_both = out.pooled.positives > 0 && out.pooled.positives < out.pooled.clusters;
    for (std::size_t k = 0; k < cv.count(); ++k) {
        CvFoldScore f;
        f.held_out = cv.held_out[k];
        f.train_rows = run.train_rows[k];
        std::vector<float> p;
        std::vector<std::uint8_t> y;
        std::vector<char> in_fold(run.p.size(), 0), everywhere(run.p.size(), 1);
        std::size_t above_pos = 0, above_neg = 0;
        for (std::size_t i = 0; i < run.p.size(); ++i) {
            if (run.fold[i] != static_cast<int>(k)) continue;
            in_fold[i] = 1;
            p.push_back(run.p[i]);
            y.push_back(run.y[i]);
            f.positives += run.y[i];
            if (run.p[i] > options.threshold) (run.y[i] ? above_pos : above_neg) += 1;
        }
        f.clusters = p.size();
        const std::size_t negatives = f.clusters - f.positives;
        if (f.positives > 0 && negatives > 0) {
            f.metrics = evaluate_binary(p, y, options.threshold);
            f.best = best_f1_threshold(p, y);
        }
        if (f.positives > 0) f.recall = static_cast<double>(above_pos) / static_cast<double>(f.positives);
        if (negatives > 0) f.false_positive_rate = static_cast<double>(above_neg) / static_cast<double>(negatives);
        if (pooled_both && f.clusters > 0) {
            if (negatives == 0) f.pooled_auc = auc_of(run, in_fold, everywhere);
            else if (f.positives == 0) f.pooled_auc = auc_of(run, everywhere, in_fold);
            else f.pooled_auc = f.metrics->auc;
        }
        out.folds.push_back(std::move(f));
    }
    out.probability = std::move(run.p);
    out.label = std::move(run.y);
    out.fold = std::move(run.fold);
    out.scan = std::move(run.scan);
    return out;
}

}  // namespace emonav::perception
