// `emonav legs train|eval|cv`: train a leg classifier on labelled scans, evaluate it, cross-validate it
// holding out whole recordings. Scans are in the scans CSV format (docs/perception.md). `legs track`,
// `legs mot` and `legs simulate` live in their own files.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bag_input.hpp"
#include "commands.hpp"
#include "emonav/perception/leg_training.hpp"
#include "emonav/report/output_folder.hpp"
#include "progress.hpp"

namespace emonav::cli {
namespace {

namespace ep = emonav::perception;

/// The training options of train and cv, with the recipe's defaults.
struct TrainOptions {
    std::vector<std::string> scans;
    std::uint64_t seed = ep::LegTrainingParams{}.forest.seed;
    int trees = ep::LegTrainingParams{}.forest.trees;
    int max_depth = ep::LegTrainingParams{}.forest.max_depth;
    int min_samples_split = ep::LegTrainingParams{}.forest.min_samples_split;
    int min_samples_leaf = ep::LegTrainingParams{}.forest.min_samples_leaf;
    int features_per_split = ep::LegTrainingParams{}.forest.features_per_split;
    std::string feature_set{ep::to_string(ep::LegTrainingParams{}.features)};
    std::string balance = ep::LegTrainingParams{}.forest.balance == ep::ClassBalance::weighted ? "weighted" : "none";
    int threads = 1;
    int negative_keep_every = ep::LegTrainingParams{}.negative_keep_every;
    std::vector<int> augment_decimation = ep::LegTrainingParams{}.augment_decimation;
    std::vector<std::string> features;
    BagOptions bags;
};

void add_train_options(CLI::App* cmd, TrainOptions& o) {
    cmd->add_option("--scans", o.scans, "labelled scans CSV file(s) (or --bag)")->expected(1, -1);
    add_bag_options(cmd, o.bags);
    cmd->add_option("--seed", o.seed, "random seed")->capture_default_str();
    cmd->add_option("--trees", o.trees, "number of trees")->capture_default_str();
    cmd->add_option("--max-depth", o.max_depth, "maximum tree depth")->capture_default_str();
    cmd->add_option("--min-samples-split", o.min_samples_split, "minimum samples to split a node")
        ->capture_default_str();
    cmd->add_option("--min-samples-leaf", o.min_samples_leaf, "minimum samples per leaf")->capture_default_str();
    cmd->add_option("--features-per-split", o.features_per_split, "features tried per split (0 = sqrt)")
        ->capture_default_str();
    cmd->add_option("--feature-set", o.feature_set, "lt17 | all | robust | portable")->capture_default_str();
    cmd->add_option("--features", o.features, "feature names to use instead of --feature-set (e.g. width,radius)")
        ->delimiter(',');
    cmd->add_option("--balance", o.balance, "weighted | none")->capture_default_str();
    cmd->add_option("--threads", o.threads, "training threads (results do not depend on it)")->capture_default_str();
    cmd->add_option("--negative-keep-every", o.negative_keep_every,
                    "keep every k-th negative cluster (leg_tracker undersamples with 50)")
        ->capture_default_str();
    cmd->add_option("--augment-decimation", o.augment_decimation,
                    "also train on every scan at K times coarser angular resolution, for each K given; 1: none")
        ->expected(1, -1)
        ->capture_default_str();
}

ep::LegTrainingParams recipe_of(const TrainOptions& o) {
    ep::LegTrainingParams p;
    p.augment_decimation.clear();
    p.forest.trees = o.trees;
    p.forest.max_depth = o.max_depth;
    p.forest.min_samples_split = o.min_samples_split;
    p.forest.min_samples_leaf = o.min_samples_leaf;
    p.forest.features_per_split = o.features_per_split;
    p.forest.seed = o.seed;
    p.forest.threads = o.threads;
    p.features = ep::parse_leg_feature_set(o.feature_set);
    for (const auto& name : o.features) p.feature_indices.push_back(ep::leg_feature_index(name));
    if (o.balance == "weighted") p.forest.balance = ep::ClassBalance::weighted;
    else if (o.balance == "none") p.forest.balance = ep::ClassBalance::none;
    else throw field_error("--balance", "value", o.balance, "expected weighted or none");
    require(o.negative_keep_every >= 1, "--negative-keep-every", "value", o.negative_keep_every, "must be >= 1");
    p.negative_keep_every = o.negative_keep_every;
    for (int k : o.augment_decimation)
        if (k != 1) p.augment_decimation.push_back(k);  // 1 = as recorded: `--augment-decimation 1` turns it off
    p.validate();
    return p;
}

std::string describe(const TrainOptions& o, const std::string& threshold) {
    std::ostringstream d;
    d << "legs train seed=" << o.seed << " trees=" << o.trees << " max_depth=" << o.max_depth
      << " min_samples_split=" << o.min_samples_split << " min_samples_leaf=" << o.min_samples_leaf
      << " features_per_split=" << o.features_per_split << " feature_set=" << o.feature_set;
    if (!o.features.empty()) {
        d << " features=";
        for (std::size_t i = 0; i < o.features.size(); ++i) d << (i ? "," : "") << o.features[i];
    }
    d << " balance=" << o.balance << " negative_keep_every=" << o.negative_keep_every << " augment_decimation=";
    for (std::size_t i = 0; i < o.augment_decimation.size(); ++i) d << (i ? "," : "") << o.augment_decimation[i];
    d << " threshold=" << threshold << " scans=";
    for (std::size_t i = 0; i < o.scans.size(); ++i) {
        const auto slash = o.scans[i].find_last_of('/');
        d << (i ? ";" : "") << (slash == std::string::npos ? o.scans[i] : o.scans[i].substr(slash + 1));
    }
    return d.str();
}

std::vector<ep::LabelledScan> read_all(const std::vector<std::string>& files) {
    std::vector<ep::LabelledScan> scans;
    for (const auto& f : files) {
        auto part = ep::read_scans_csv(f);
        scans.insert(scans.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
    }
    return scans;
}

// Undefined metrics (NaN) are null in JSON and n/a in text, and make the command fail (require_defined).
nlohmann::json metric(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

nlohmann::json metrics_json(const ep::BinaryMetrics& m) {
    return {{"clusters", m.clusters},     {"positives", m.positives}, {"precision", metric(m.precision)},
            {"recall", metric(m.recall)}, {"f1", metric(m.f1)},       {"auc", metric(m.auc)},
            {"ap", metric(m.ap)},         {"threshold", m.threshold}};
}

std::string text(double v) {
    if (std::isnan(v)) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

template <typename T>
nlohmann::json or_null(const std::optional<T>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

void print_metrics(const ep::BinaryMetrics& m, const std::string& label) {
    std::printf("%s clusters=%zu positives=%zu precision=%s recall=%s f1=%s auc=%s ap=%s threshold=%.3f\n",
                label.c_str(), m.clusters, m.positives, text(m.precision).c_str(), text(m.recall).c_str(),
                text(m.f1).c_str(), text(m.auc).c_str(), text(m.ap).c_str(), m.threshold);
}

/// Throws emonav::Error (exit status 1) when a metric is undefined on these scans; the metrics have been
/// printed (null / n/a) first.
void require_defined(const ep::BinaryMetrics& m, const std::string& what) {
    if (!m.undefined().empty()) throw Error(what + ": metrics undefined on these scans: " + m.undefined_reason());
}

/// Parses --threshold: "auto" (calibrated) or a probability in [0, 1].
std::optional<double> parse_threshold(const std::string& text) {
    if (text == "auto") return std::nullopt;
    double v = 0.0;
    std::size_t used = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    require(used == text.size() && v >= 0.0 && v <= 1.0, "--threshold", "value", text,
            "expected auto or a number in [0, 1]");
    return v;
}

void run_train(const TrainOptions& o, const std::string& out_path, const std::string& threshold,
               int calibration_folds) {
    ep::LegTrainingParams params = recipe_of(o);
    params.threshold = parse_threshold(threshold);
    params.calibration_folds = calibration_folds;
    params.validate();
    report::require_writable_file(out_path, "legs train --out");  // before the training, not after it
    const auto scans = read_scan_inputs(o.scans, o.bags);
    Progress progress(std::cerr, Progress::stderr_is_terminal(), "legs train", 1.0);
    ep::LegTrainingReport report;
    auto forest = ep::train_leg_model(scans, params, &report);
    const double secs = progress.elapsed();
    forest.set_description(describe(o, threshold));
    forest.save(out_path);
    progress.finish("legs train: " + std::to_string(forest.tree_count()) + " trees in " + clock_text(secs) +
                    "; model written to " + out_path);
    std::printf("trained %zu trees (%zu nodes) on %zu clusters (%zu positive, %zu ignored) from %zu scans in %.1f s\n",
                forest.tree_count(), forest.node_count(), report.rows, report.positives, report.ignored, report.scans,
                secs);
    if (params.threshold) std::printf("threshold %.4f (given)\n", forest.decision_threshold());
    else if (report.calibrated)
        std::printf("threshold %.4f: best F1 %.4f over %zu folds of whole held-out recordings\n",
                    forest.decision_threshold(), report.calibration.f1, report.calibration_folds);
    else std::printf("threshold 0.5000: not calibrated (too few recordings with both classes for held-out folds)\n");
    std::printf("saved %s\n", out_path.c_str());
}

void run_eval(const std::string& model, const std::vector<std::string>& files, const BagOptions& bags, bool json,
              const std::optional<double>& threshold) {
    if (threshold)
        require(*threshold >= 0.0 && *threshold <= 1.0, "--threshold", "value", *threshold, "must lie in [0, 1]");
    const auto forest = ep::RandomForest::load(model, ep::kLegFeatureCount);
    const auto scans = read_scan_inputs(files, bags);
    ep::LegSamples samples;
    ep::extract_leg_samples(scans, {}, samples);
    std::vector<float> p(samples.set.rows());
    if (!p.empty()) forest.predict_batch(samples.set.x.data(), samples.set.rows(), samples.set.dims, p.data());
    const double model_threshold = forest.decision_threshold();
    const auto m = ep::evaluate_binary(p, samples.set.y, threshold.value_or(model_threshold));
    const auto at_model = ep::evaluate_binary(p, samples.set.y, model_threshold);
    std::optional<ep::BestThreshold> best;
    if (m.positives > 0) best = ep::best_f1_threshold(p, samples.set.y);
    if (json) {
        auto j = metrics_json(m);
        j["model_threshold"] = model_threshold;
        j["f1_at_model_threshold"] = metric(at_model.f1);
        j["best_threshold"] = best ? nlohmann::json(best->threshold) : nlohmann::json(nullptr);
        j["best_f1"] = best ? nlohmann::json(best->f1) : nlohmann::json(nullptr);
        std::cout << j.dump() << "\n";
    } else {
        print_metrics(m, "eval");
        std::printf("model threshold %.3f: f1=%s", model_threshold, text(at_model.f1).c_str());
        if (best) std::printf("; best threshold %.4f: f1=%.4f", best->threshold, best->f1);
        std::printf("\n");
    }
    std::fflush(stdout);
    std::cout.flush();
    require_defined(m, "legs eval");
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

/// Writes the out-of-fold predictions: one row per scored cluster `fold,label,probability,dataset,file`.
void write_predictions(const ep::CvResult& r, const std::vector<ep::LabelledScan>& scans, const std::string& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot create predictions file");
    out << "fold,label,probability,dataset,file\n";
    char line[64];
    for (std::size_t i = 0; i < r.probability.size(); ++i) {
        std::snprintf(line, sizeof line, "%d,%d,%.9g,", r.fold[i], static_cast<int>(r.label[i]),
                      static_cast<double>(r.probability[i]));
        const auto& s = scans[r.scan[i]];
        out << line << s.dataset << ',' << s.file << '\n';
    }
    out.flush();
    if (!out) throw Error(path + ": write failed");
}

void run_cv(const TrainOptions& o, const ep::CvOptions& options, bool json, const std::vector<std::string>& extra_train,
            const std::string& predictions) {
    const ep::LegTrainingParams params = recipe_of(o);
    if (!predictions.empty()) report::require_writable_file(predictions, "legs cv --predictions");
    const auto scans = read_scan_inputs(o.scans, o.bags);
    const auto extra = extra_train.empty() ? std::vector<ep::LabelledScan>() : read_all(extra_train);
    Progress progress(std::cerr, Progress::stderr_is_terminal(), "legs cv", 1.0);
    const auto r = ep::cross_validate_legs(scans, extra, params, options);
    progress.finish("legs cv: " + std::to_string(r.folds.size()) + " folds in " + clock_text(progress.elapsed()));
    if (!predictions.empty()) write_predictions(r, scans, predictions);
    if (json) {
        auto j = metrics_json(r.pooled);
        j["split"] = ep::to_string(options.split);
        j["best_threshold"] = r.best ? nlohmann::json(r.best->threshold) : nlohmann::json(nullptr);
        j["best_f1"] = r.best ? nlohmann::json(r.best->f1) : nlohmann::json(nullptr);
        nlohmann::json folds = nlohmann::json::array();
        for (const auto& f : r.folds) {
            nlohmann::json fj = f.metrics ? metrics_json(*f.metrics) : nlohmann::json::object();
            fj["held_out"] = f.held_out;
            fj["clusters"] = f.clusters;
            fj["positives"] = f.positives;
            fj["train_rows"] = f.train_rows;
            fj["recall"] = or_null(f.recall);
            fj["false_positive_rate"] = or_null(f.false_positive_rate);
            fj["pooled_auc"] = or_null(f.pooled_auc);
            fj["best_threshold"] = f.best ? nlohmann::json(f.best->threshold) : nlohmann::json(nullptr);
            fj["best_f1"] = f.best ? nlohmann::json(f.best->f1) : nlohmann::json(nullptr);
            folds.push_back(fj);
        }
        j["folds"] = folds;
        std::cout << j.dump() << "\n";
        std::cout.flush();
        require_defined(r.pooled, "legs cv (pooled over the folds)");
        return;
    }
    for (std::size_t k = 0; k < r.folds.size(); ++k) {
        const auto& f = r.folds[k];
        std::printf("fold %zu [%s] clusters=%zu positives=%zu", k, joined(f.held_out).c_str(), f.clusters, f.positives);
        if (f.metrics) std::printf(" f1=%.4f auc=%.4f ap=%.4f", f.metrics->f1, f.metrics->auc, f.metrics->ap);
        if (f.best) std::printf(" best=%.4f@%.4f", f.best->f1, f.best->threshold);
        if (f.recall) std::printf(" recall=%.4f", *f.recall);
        if (f.false_positive_rate) std::printf(" fpr=%.4f", *f.false_positive_rate);
        if (f.pooled_auc) std::printf(" pooled_auc=%.4f", *f.pooled_auc);
        std::printf("\n");
    }
    print_metrics(r.pooled, "pooled");
    if (r.best) std::printf("best threshold %.4f: f1=%.4f\n", r.best->threshold, r.best->f1);
    std::fflush(stdout);
    require_defined(r.pooled, "legs cv (pooled over the folds)");
}

}  // namespace

void add_legs_command(CLI::App& app, int& exit_code) {
    auto* legs = app.add_subcommand("legs", "train, evaluate and run the leg detector and people tracker");
    legs->require_subcommand(1);

    auto train_opts = std::make_shared<TrainOptions>();
    auto out_path = std::make_shared<std::string>();
    auto train_threshold = std::make_shared<std::string>("auto");
    auto calibration_folds = std::make_shared<int>(ep::LegTrainingParams{}.calibration_folds);
    auto* train = legs->add_subcommand("train", "train a random forest on labelled scans");
    add_train_options(train, *train_opts);
    train->add_option("--out", *out_path, "model file to write")->required();
    train
        ->add_option("--threshold", *train_threshold,
                     "decision threshold stored with the model: auto (best F1 on held-out recordings) or a number")
        ->capture_default_str();
    train->add_option("--calibration-folds", *calibration_folds, "folds of whole recordings for --threshold auto")
        ->capture_default_str();
    train->callback([train_opts, out_path, train_threshold, calibration_folds, &exit_code]() {
        run_train(*train_opts, *out_path, *train_threshold, *calibration_folds);
        exit_code = 0;
    });

    auto model = std::make_shared<std::string>();
    auto eval_scans = std::make_shared<std::vector<std::string>>();
    auto json = std::make_shared<bool>(false);
    auto threshold = std::make_shared<std::optional<double>>();
    auto* eval = legs->add_subcommand("eval", "evaluate a model on labelled scans");
    eval->add_option("--model", *model, "model file")->required();
    auto eval_bags = std::make_shared<BagOptions>();
    eval->add_option("--scans", *eval_scans, "labelled scans CSV file(s) (or --bag)")->expected(1, -1);
    add_bag_options(eval, *eval_bags);
    eval->add_flag("--json", *json, "print one JSON object");
    eval->add_option("--threshold", *threshold, "probability threshold, p > T is a leg (default: the model's)");
    eval->callback([model, eval_scans, eval_bags, json, threshold, &exit_code]() {
        run_eval(*model, *eval_scans, *eval_bags, *json, *threshold);
        exit_code = 0;
    });

    auto cv_opts = std::make_shared<TrainOptions>();
    auto cv = std::make_shared<ep::CvOptions>();
    auto cv_split = std::make_shared<std::string>(ep::to_string(cv->split));
    auto cv_json = std::make_shared<bool>(false);
    auto cv_range = std::make_shared<std::vector<double>>();
    auto cv_extra = std::make_shared<std::vector<std::string>>();
    auto cv_predictions = std::make_shared<std::string>();
    auto* cv_cmd = legs->add_subcommand("cv", "cross-validate holding out whole recordings (never scans at random)");
    add_train_options(cv_cmd, *cv_opts);
    cv_cmd
        ->add_option("--split", *cv_split,
                     "recordings (leave one recording out) | folds (--folds folds of whole recordings) | datasets "
                     "(leave one dataset out: simulated versus real)")
        ->capture_default_str();
    cv_cmd->add_option("--folds", cv->folds, "number of folds for --split folds")->capture_default_str();
    cv_cmd->add_flag("--json", *cv_json, "print one JSON object (pooled metrics and per-fold list)");
    cv_cmd->add_option("--threshold", cv->threshold, "probability threshold")->capture_default_str();
    cv_cmd
        ->add_option("--test-decimation", cv->test_decimation,
                     "score the held-out scans at K times coarser angular resolution (a new sensor too)")
        ->capture_default_str();
    cv_cmd->add_option("--eval-range", *cv_range, "score only test clusters with distance in [LO, HI] m")->expected(2);
    cv_cmd->add_option("--extra-train", *cv_extra, "scans CSV file(s) added to the training set of every fold")
        ->expected(1, -1);
    cv_cmd->add_option(
        "--predictions", *cv_predictions,
        "also write the out-of-fold predictions (fold,label,probability per scored cluster) to this CSV");
    cv_cmd->callback([cv_opts, cv, cv_split, cv_json, cv_range, cv_extra, cv_predictions, &exit_code]() {
        cv->split = ep::parse_cv_split(*cv_split);
        require(cv_range->empty() || (cv_range->size() == 2 && (*cv_range)[0] <= (*cv_range)[1]), "--eval-range",
                "values", cv_range->size(), "expected two values LO HI with LO <= HI");
        if (!cv_range->empty()) cv->eval_range = std::make_pair((*cv_range)[0], (*cv_range)[1]);
        run_cv(*cv_opts, *cv, *cv_json, *cv_extra, *cv_predictions);
        exit_code = 0;
    });

    add_legs_track_command(*legs, exit_code);
    add_legs_mot_command(*legs, exit_code);
#ifdef EMONAV_WITH_SIM
    add_legs_simulate_command(*legs, exit_code);
#endif
}

}  // namespace emonav::cli
