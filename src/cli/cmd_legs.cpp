// `emonav legs train|eval|cv`: train a leg classifier on labelled scans, evaluate it, cross-validate it
// grouped by recording. Scans are in the scans CSV format (docs/perception.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bag_input.hpp"
#include "commands.hpp"
#include "emonav/perception/leg_dataset.hpp"

namespace emonav::cli {
namespace {

namespace ep = emonav::perception;

struct TrainOptions {
    std::vector<std::string> scans;
    std::uint64_t seed = 42;
    int trees = 100;
    int max_depth = 20;
    int min_samples_split = 2;
    int min_samples_leaf = 1;
    int features_per_split = 0;
    std::string feature_set = "robust";
    std::string balance = "weighted";
    int threads = 1;
    int negative_keep_every = 1;
    BagOptions bags;
};

void add_train_options(CLI::App* cmd, TrainOptions& o) {
    cmd->add_option("--scans", o.scans, "labelled scans CSV file(s) (or --bag)")->expected(1, -1);
    add_bag_options(cmd, o.bags);
    cmd->add_option("--seed", o.seed, "random seed")->capture_default_str();
    cmd->add_option("--trees", o.trees, "number of trees")->capture_default_str();
    cmd->add_option("--max-depth", o.max_depth, "maximum tree depth")->capture_default_str();
    cmd->add_option("--min-samples-split", o.min_samples_split, "minimum samples to split a node")->capture_default_str();
    cmd->add_option("--min-samples-leaf", o.min_samples_leaf, "minimum samples per leaf")->capture_default_str();
    cmd->add_option("--features-per-split", o.features_per_split, "features tried per split (0 = sqrt)")
        ->capture_default_str();
    cmd->add_option("--feature-set", o.feature_set, "lt17 | all | robust")->capture_default_str();
    cmd->add_option("--balance", o.balance, "weighted | none")->capture_default_str();
    cmd->add_option("--threads", o.threads, "training threads (results do not depend on it)")->capture_default_str();
    cmd->add_option("--negative-keep-every", o.negative_keep_every,
                    "keep every k-th negative cluster (leg_tracker undersamples with 50)")
        ->capture_default_str();
}

ep::ForestParams forest_params(const TrainOptions& o) {
    ep::ForestParams p;
    p.trees = o.trees;
    p.max_depth = o.max_depth;
    p.min_samples_split = o.min_samples_split;
    p.min_samples_leaf = o.min_samples_leaf;
    p.features_per_split = o.features_per_split;
    p.seed = o.seed;
    p.threads = o.threads;
    p.active_features = ep::leg_feature_indices(ep::parse_leg_feature_set(o.feature_set));
    if (o.balance == "weighted") p.balance = ep::ClassBalance::weighted;
    else if (o.balance == "none") p.balance = ep::ClassBalance::none;
    else throw field_error("--balance", "value", o.balance, "expected weighted or none");
    require(o.negative_keep_every >= 1, "--negative-keep-every", "value", o.negative_keep_every, "must be >= 1");
    p.validate();
    return p;
}

std::string describe(const TrainOptions& o) {
    std::ostringstream d;
    d << "legs train seed=" << o.seed << " trees=" << o.trees << " max_depth=" << o.max_depth
      << " min_samples_split=" << o.min_samples_split << " min_samples_leaf=" << o.min_samples_leaf
      << " features_per_split=" << o.features_per_split << " feature_set=" << o.feature_set
      << " balance=" << o.balance << " negative_keep_every=" << o.negative_keep_every << " scans=";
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

/// Keeps every positive and every k-th negative (in row order: deterministic).
ep::TrainingSet undersample(const ep::TrainingSet& in, int keep_every) {
    if (keep_every <= 1) return in;
    ep::TrainingSet out;
    out.dims = in.dims;
    std::size_t negatives = 0;
    for (std::size_t i = 0; i < in.rows(); ++i) {
        if (in.y[i] == 0 && (negatives++ % static_cast<std::size_t>(keep_every)) != 0) continue;
        out.add(in.row(i), in.y[i]);
    }
    return out;
}

nlohmann::json metrics_json(const ep::BinaryMetrics& m) {
    return {{"clusters", m.clusters}, {"positives", m.positives}, {"precision", m.precision},
            {"recall", m.recall},     {"f1", m.f1},               {"auc", m.auc},
            {"ap", m.ap},             {"threshold", m.threshold}};
}

void print_metrics(const ep::BinaryMetrics& m, const std::string& label) {
    std::printf("%s clusters=%zu positives=%zu precision=%.4f recall=%.4f f1=%.4f auc=%.4f ap=%.4f threshold=%.3f\n",
                label.c_str(), m.clusters, m.positives, m.precision, m.recall, m.f1, m.auc, m.ap, m.threshold);
}

std::vector<float> predict_all(const ep::RandomForest& forest, const ep::TrainingSet& set) {
    std::vector<float> p(set.rows());
    for (std::size_t i = 0; i < set.rows(); ++i) p[i] = forest.predict(set.row(i));
    return p;
}

void run_train(const TrainOptions& o, const std::string& out_path) {
    const ep::ForestParams params = forest_params(o);
    const auto scans = read_scan_inputs(o.scans, o.bags);
    ep::LegSamples samples;
    ep::extract_leg_samples(scans, {}, samples);
    const ep::TrainingSet set = undersample(samples.set, o.negative_keep_every);
    std::size_t pos = 0;
    for (auto v : set.y) pos += v;
    const auto t0 = std::chrono::steady_clock::now();
    ep::OutOfBag oob;
    auto forest = ep::RandomForest::train(set, params, &oob);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    forest.set_description(describe(o));
    forest.save(out_path);
    std::vector<float> p;
    std::vector<std::uint8_t> y;
    for (std::size_t i = 0; i < set.rows(); ++i)
        if (oob.probability[i] == oob.probability[i]) {
            p.push_back(oob.probability[i]);
            y.push_back(set.y[i]);
        }
    std::printf("trained %zu trees (%zu nodes) on %zu clusters (%zu positive, %zu ignored) from %zu scans in %.1f s\n",
                forest.tree_count(), forest.node_count(), set.rows(), pos, samples.ignored, scans.size(), secs);
    print_metrics(ep::evaluate_binary(p, y, 0.5), "out-of-bag");
    std::printf("saved %s\n", out_path.c_str());
}

void run_eval(const std::string& model, const std::vector<std::string>& files, const BagOptions& bags, bool json,
              double threshold) {
    require(threshold >= 0.0 && threshold <= 1.0, "--threshold", "value", threshold, "must lie in [0, 1]");
    const auto forest = ep::RandomForest::load(model, ep::kLegFeatureCount);
    const auto scans = read_scan_inputs(files, bags);
    ep::LegSamples samples;
    ep::extract_leg_samples(scans, {}, samples);
    const auto m = ep::evaluate_binary(predict_all(forest, samples.set), samples.set.y, threshold);
    if (json) std::cout << metrics_json(m).dump() << "\n";
    else print_metrics(m, "eval");
}

/// Keeps the rows whose cluster distance (median point range) lies in [lo, hi].
void keep_range(ep::TrainingSet& set, double lo, double hi) {
    ep::TrainingSet out;
    out.dims = set.dims;
    for (std::size_t i = 0; i < set.rows(); ++i) {
        const double d = set.row(i)[ep::kDistance];
        if (d >= lo && d <= hi) out.add(set.row(i), set.y[i]);
    }
    set = std::move(out);
}

void run_cv(const TrainOptions& o, int folds, bool json, double threshold, const std::vector<double>& range,
            const std::vector<std::string>& extra_train) {
    require(range.empty() || (range.size() == 2 && range[0] <= range[1]), "--eval-range", "values", range.size(),
            "expected two values LO HI with LO <= HI");
    const ep::ForestParams params = forest_params(o);
    const auto scans = read_scan_inputs(o.scans, o.bags);
    ep::LegSamples samples;
    ep::extract_leg_samples(scans, {}, samples);
    const auto fold_of_scan = ep::grouped_folds(scans, folds);
    ep::LegSamples extra;
    extra.set.dims = ep::kLegFeatureCount;
    if (!extra_train.empty()) ep::extract_leg_samples(read_all(extra_train), {}, extra);
    std::vector<float> pooled_p;
    std::vector<std::uint8_t> pooled_y;
    nlohmann::json per_fold = nlohmann::json::array();
    for (int k = 0; k < folds; ++k) {
        ep::TrainingSet train, test;
        train.dims = test.dims = samples.set.dims;
        for (std::size_t i = 0; i < samples.set.rows(); ++i) {
            auto& dst = fold_of_scan[samples.scan[i]] == k ? test : train;
            dst.add(samples.set.row(i), samples.set.y[i]);
        }
        for (std::size_t i = 0; i < extra.set.rows(); ++i) train.add(extra.set.row(i), extra.set.y[i]);
        const auto forest = ep::RandomForest::train(undersample(train, o.negative_keep_every), params);
        if (!range.empty()) keep_range(test, range[0], range[1]);
        const auto p = predict_all(forest, test);
        const auto m = ep::evaluate_binary(p, test.y, threshold);
        if (!json) print_metrics(m, "fold " + std::to_string(k));
        per_fold.push_back(metrics_json(m));
        pooled_p.insert(pooled_p.end(), p.begin(), p.end());
        pooled_y.insert(pooled_y.end(), test.y.begin(), test.y.end());
    }
    const auto m = ep::evaluate_binary(pooled_p, pooled_y, threshold);
    if (json) {
        auto j = metrics_json(m);
        j["folds"] = per_fold;
        std::cout << j.dump() << "\n";
    } else {
        print_metrics(m, "pooled");
    }
}

}  // namespace

void add_legs_command(CLI::App& app, int& exit_code) {
    auto* legs = app.add_subcommand("legs", "train and evaluate the leg classifier on labelled scans");
    legs->require_subcommand(1);

    auto train_opts = std::make_shared<TrainOptions>();
    auto out_path = std::make_shared<std::string>();
    auto* train = legs->add_subcommand("train", "train a random forest on labelled scans");
    add_train_options(train, *train_opts);
    train->add_option("--out", *out_path, "model file to write")->required();
    train->callback([train_opts, out_path, &exit_code]() {
        run_train(*train_opts, *out_path);
        exit_code = 0;
    });

    auto model = std::make_shared<std::string>();
    auto eval_scans = std::make_shared<std::vector<std::string>>();
    auto json = std::make_shared<bool>(false);
    auto threshold = std::make_shared<double>(0.5);
    auto* eval = legs->add_subcommand("eval", "evaluate a model on labelled scans");
    eval->add_option("--model", *model, "model file")->required();
    auto eval_bags = std::make_shared<BagOptions>();
    eval->add_option("--scans", *eval_scans, "labelled scans CSV file(s) (or --bag)")->expected(1, -1);
    add_bag_options(eval, *eval_bags);
    eval->add_flag("--json", *json, "print one JSON object");
    eval->add_option("--threshold", *threshold, "probability threshold (p > T is a leg)")->capture_default_str();
    eval->callback([model, eval_scans, eval_bags, json, threshold, &exit_code]() {
        run_eval(*model, *eval_scans, *eval_bags, *json, *threshold);
        exit_code = 0;
    });

    auto cv_opts = std::make_shared<TrainOptions>();
    auto folds = std::make_shared<int>(3);
    auto cv_json = std::make_shared<bool>(false);
    auto cv_threshold = std::make_shared<double>(0.5);
    auto cv_range = std::make_shared<std::vector<double>>();
    auto cv_extra = std::make_shared<std::vector<std::string>>();
    auto* cv = legs->add_subcommand("cv", "cross-validate grouped by recording (never by random scans)");
    add_train_options(cv, *cv_opts);
    cv->add_option("--folds", *folds, "number of folds")->capture_default_str();
    cv->add_flag("--json", *cv_json, "print one JSON object (pooled metrics and per-fold list)");
    cv->add_option("--threshold", *cv_threshold, "probability threshold")->capture_default_str();
    cv->add_option("--eval-range", *cv_range, "score only test clusters with distance in [LO, HI] m")->expected(2);
    cv->add_option("--extra-train", *cv_extra, "scans CSV file(s) added to the training set of every fold")
        ->expected(1, -1);
    cv->callback([cv_opts, folds, cv_json, cv_threshold, cv_range, cv_extra, &exit_code]() {
        run_cv(*cv_opts, *folds, *cv_json, *cv_threshold, *cv_range, *cv_extra);
        exit_code = 0;
    });
}

}  // namespace emonav::cli
