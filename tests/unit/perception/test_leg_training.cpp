// Model selection by held-out recordings: the cross-validation splits, the best-F1 threshold, resolution
// decimation, the training recipe's threshold calibration, and the model file's threshold.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "emonav/perception/leg_training.hpp"
#include "synthetic_leg_scans.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {

/// Scans of several recordings (files and topics) of two datasets, tagged so the split can be checked.
std::vector<LabelledScan> tagged_scans() {
    std::vector<LabelledScan> scans;
    auto add = [&](const char* dataset, const char* file, const char* topic, int n, bool positive) {
        for (int i = 0; i < n; ++i) {
            LabelledScan s;
            s.dataset = dataset;
            s.file = file;
            s.topic = topic;
            s.scan_id = i;
            s.labels = {static_cast<std::int8_t>(positive && i % 2 == 0 ? 1 : 0), 0};
            scans.push_back(s);
        }
    };
    add("real", "pos_a.bag", "/scan", 5, true);
    add("real", "neg.bag", "/left", 4, false);
    add("real", "pos_b.bag", "/scan", 3, true);
    add("real", "neg.bag", "/right", 4, false);
    add("real", "neg.bag", "/rear", 2, false);
    add("sim", "scene_1", "/scan", 3, true);
    add("sim", "pos_a.bag", "/scan", 2, true);  // same file name in another dataset: another recording
    // Interleave two recordings in time (leg_tracker's negative file interleaves its three scanners).
    std::swap(scans[6], scans[13]);
    return scans;
}

/// For every fold: no recording (dataset, file, topic) has scans both inside and outside it.
void check_no_recording_on_both_sides(const std::vector<LabelledScan>& scans, const CvFolds& f) {
    REQUIRE(f.fold_of_scan.size() == scans.size());
    std::map<std::string, std::set<int>> folds_of;
    for (std::size_t s = 0; s < scans.size(); ++s) {
        REQUIRE(f.fold_of_scan[s] >= 0);
        REQUIRE(static_cast<std::size_t>(f.fold_of_scan[s]) < f.count());
        folds_of[recording_of(scans[s])].insert(f.fold_of_scan[s]);
    }
    for (const auto& [recording, folds] : folds_of) {
        INFO(recording);
        CHECK(folds.size() == 1);
    }
    // The held-out names are exactly the recordings (or datasets) of each fold.
    for (std::size_t k = 0; k < f.count(); ++k)
        for (std::size_t s = 0; s < scans.size(); ++s)
            if (f.fold_of_scan[s] == static_cast<int>(k)) {
                const auto& names = f.held_out[k];
                const bool named = std::find(names.begin(), names.end(), recording_of(scans[s])) != names.end() ||
                                   std::find(names.begin(), names.end(), scans[s].dataset) != names.end();
                CHECK(named);
            }
}

/// A small recipe for the synthetic scans (few negatives: keep them all), independent of the defaults.
LegTrainingParams small_recipe(int trees) {
    LegTrainingParams p;
    p.forest.trees = trees;
    p.negative_keep_every = 1;
    p.augment_decimation.clear();
    return p;
}

}  // namespace

TEST_CASE("the training recipe's defaults are the ones model selection chose") {
    const LegTrainingParams p;
    CHECK(p.features == LegFeatureSet::all);
    CHECK(p.forest.trees == 100);
    CHECK(p.forest.max_depth == 20);
    CHECK(p.forest.features_per_split == 2);
    CHECK(p.forest.balance == ClassBalance::none);
    CHECK(p.negative_keep_every == 50);
    CHECK(p.augment_decimation == std::vector<int>{2, 3});
    CHECK_FALSE(p.threshold);
    CHECK(p.calibration_folds == 3);
    CHECK_NOTHROW(p.validate());
}

TEST_CASE("cross-validation splits never put a recording on both sides") {
    const auto scans = tagged_scans();
    SECTION("leave one recording out") {
        const auto f = make_cv_folds(scans, CvSplit::recordings);
        CHECK(f.count() == 7);  // pos_a, neg/left, pos_b, neg/right, neg/rear, scene_1, sim pos_a
        check_no_recording_on_both_sides(scans, f);
        for (const auto& names : f.held_out) CHECK(names.size() == 1);
    }
    SECTION("k folds of whole recordings, positives dealt first") {
        for (int k : {2, 3, 4}) {
            const auto f = make_cv_folds(scans, CvSplit::folds, k);
            CHECK(f.count() == static_cast<std::size_t>(k));
            check_no_recording_on_both_sides(scans, f);
        }
        const auto f3 = make_cv_folds(scans, CvSplit::folds, 3);
        // Positive recordings pos_a, pos_b, scene_1, sim pos_a -> folds 0, 1, 2, 0; negatives continue 1, 2, 0.
        CHECK(f3.fold_of_scan[0] == 0);  // real pos_a
        CHECK(f3.fold_of_scan[9] == 1);  // real pos_b
        CHECK(grouped_folds(scans, 3) == f3.fold_of_scan);
    }
    SECTION("leave one dataset out: sim to real and real to sim") {
        const auto f = make_cv_folds(scans, CvSplit::datasets);
        REQUIRE(f.count() == 2);
        CHECK(f.held_out[0] == std::vector<std::string>{"real"});
        CHECK(f.held_out[1] == std::vector<std::string>{"sim"});
        for (std::size_t s = 0; s < scans.size(); ++s) CHECK(f.fold_of_scan[s] == (scans[s].dataset == "sim" ? 1 : 0));
    }
    CHECK_THROWS_WITH(make_cv_folds(scans, CvSplit::folds, 1), Catch::Contains("folds = 1"));
    std::vector<LabelledScan> one(3, scans[0]);
    CHECK_THROWS_WITH(make_cv_folds(one, CvSplit::recordings), Catch::Contains("at least two"));
    CHECK(parse_cv_split("datasets") == CvSplit::datasets);
    CHECK_THROWS_WITH(parse_cv_split("random"), Catch::Contains("'random'"));
}

TEST_CASE("cross_validate_legs scores each scan once, never from a model that saw its recording") {
    auto scans = test::synthetic_leg_scans(48, 5, 4);
    const auto extra = test::synthetic_leg_scans(12, 6, 2);  // only ever in training
    LegTrainingParams params = small_recipe(6);
    params.forest.max_depth = 8;
    LegSamples all;
    extract_leg_samples(scans, params.segmentation, all);
    for (CvSplit split : {CvSplit::recordings, CvSplit::folds}) {
        CvOptions options;
        options.split = split;
        options.folds = 2;
        const auto r = cross_validate_legs(scans, extra, params, options);
        // Every labelled cluster of the scans is scored exactly once; none of the extra scans is.
        CHECK(r.probability.size() == all.set.rows());
        CHECK(r.pooled.clusters == all.set.rows());
        const auto folds = make_cv_folds(scans, split, 2);
        REQUIRE(r.folds.size() == folds.count());
        std::size_t scored = 0;
        for (std::size_t k = 0; k < r.folds.size(); ++k) {
            CHECK(r.folds[k].held_out == folds.held_out[k]);
            scored += r.folds[k].clusters;
            REQUIRE(r.folds[k].metrics);  // synthetic recordings hold both classes
            CHECK(r.folds[k].metrics->auc > 0.8);
        }
        CHECK(scored == all.set.rows());
        REQUIRE(r.best);
        CHECK(r.best->f1 >= r.pooled.f1);
    }
    // A fold whose training rows hold one class is an error naming the fold.
    std::vector<LabelledScan> two = {scans[0], scans[1]};
    for (auto& l : two[1].labels)
        if (l == kBeamLeg) l = kBeamNotLeg;
    CHECK_THROWS_WITH(cross_validate_legs(two, {}, params, CvOptions{}), Catch::Contains("single class"));
}

TEST_CASE("single-class folds report what is defined and the pooled AUC against the other class") {
    // Three positive-only and three negative-only recordings (the shape of leg_tracker's training data).
    auto scans = test::synthetic_leg_scans(60, 9, 6);
    for (auto& s : scans) {
        const int k = s.file.back() - '0';
        if (k >= 3)
            for (auto& l : s.labels) l = l == kBeamLeg ? kBeamUnknown : l;  // negatives only
        else
            for (auto& l : s.labels) l = l == kBeamNotLeg ? kBeamUnknown : l;  // positives only
    }
    const LegTrainingParams params = small_recipe(6);
    const auto r = cross_validate_legs(scans, {}, params, CvOptions{});
    REQUIRE(r.folds.size() == 6);
    for (const auto& f : r.folds) {
        CHECK_FALSE(f.metrics);
        CHECK(f.pooled_auc);
        CHECK(f.recall.has_value() == (f.positives > 0));
        CHECK(f.false_positive_rate.has_value() == (f.positives == 0));
    }
    CHECK(r.pooled.auc > 0.8);
}

TEST_CASE("best_f1_threshold matches brute force") {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> score(0, 20);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<float> p;
        std::vector<std::uint8_t> y;
        const int n = 1 + trial % 30;
        for (int i = 0; i < n; ++i) {
            p.push_back(static_cast<float>(score(rng)) / 20.0f);
            y.push_back(static_cast<std::uint8_t>(rng() % 3 == 0));
        }
        if (std::find(y.begin(), y.end(), 1) == y.end()) y[0] = 1;
        const auto best = best_f1_threshold(p, y);
        // Brute force over every cut of the sorted distinct scores, p > t.
        double brute = 0.0;
        std::vector<float> cuts(p);
        cuts.push_back(0.0f);
        for (float t0 : cuts) {
            const double t = static_cast<double>(t0) - 1e-6;
            if (t < 0.0) continue;
            brute = std::max(brute, evaluate_binary(p, y, t).f1);
        }
        INFO("trial " << trial);
        CHECK(best.f1 == Approx(brute));
        CHECK(evaluate_binary(p, y, best.threshold).f1 == Approx(best.f1));
        CHECK(best.threshold >= 0.0);
        CHECK(best.threshold <= 1.0);
    }
    CHECK(best_f1_threshold({0.9f, 0.8f, 0.2f}, {1, 1, 0}).threshold == Approx(0.5));
    CHECK_THROWS_WITH(best_f1_threshold({0.1f}, {0}), Catch::Contains("without positives"));
    CHECK_THROWS_AS(best_f1_threshold({0.1f}, {}), Error);
}

TEST_CASE("decimate_scan keeps every k-th beam with its label") {
    LabelledScan s;
    s.file = "f";
    s.scan.angle_min = -1.0;
    s.scan.angle_increment = 0.01;
    s.scan.range_min = 0.1;
    s.scan.range_max = 10.0;
    for (int i = 0; i < 10; ++i) {
        s.scan.ranges.push_back(1.0f + static_cast<float>(i));
        s.labels.push_back(static_cast<std::int8_t>(i % 3 - 1));
    }
    const auto d = decimate_scan(s, 3, 1);
    CHECK(d.scan.ranges == std::vector<float>{2.0f, 5.0f, 8.0f});
    CHECK(d.labels == std::vector<std::int8_t>{0, 0, 0});
    CHECK(d.scan.angle_min == Approx(-0.99));
    CHECK(d.scan.angle_increment == Approx(0.03));
    CHECK(d.scan.angle(2) == Approx(s.scan.angle(7)));
    CHECK(decimate_scan(s, 1).scan.ranges == s.scan.ranges);
    CHECK_THROWS_WITH(decimate_scan(s, 3, 3), Catch::Contains("offset = 3"));
    CHECK_THROWS_WITH(decimate_scan(s, 0), Catch::Contains("keep_every = 0"));
    CHECK_THROWS_WITH(decimate_scan(s, 9, 1), Catch::Contains("too few"));
}

TEST_CASE("train_leg_model calibrates its threshold on held-out recordings and stores it") {
    const auto scans = test::synthetic_leg_scans(60, 21, 6);
    LegTrainingParams params = small_recipe(8);
    LegTrainingReport report;
    const auto forest = train_leg_model(scans, params, &report);
    CHECK(report.calibrated);
    CHECK(report.calibration_folds == 3);
    CHECK(forest.decision_threshold() == report.calibration.threshold);
    CHECK(report.calibration.f1 > 0.8);
    // The same calibration by hand: pooled out-of-fold predictions of 3 folds of whole recordings.
    CvOptions options;
    options.split = CvSplit::folds;
    options.folds = 3;
    const auto cv = cross_validate_legs(scans, {}, params, options);
    REQUIRE(cv.best);
    CHECK(cv.best->threshold == report.calibration.threshold);

    // A fixed threshold is stored as given; one recording cannot be calibrated (0.5, said so).
    params.threshold = 0.3;
    CHECK(train_leg_model(scans, params).decision_threshold() == 0.3);
    params.threshold.reset();
    std::vector<LabelledScan> one_recording(scans.begin(), scans.end());
    for (auto& s : one_recording) s.file = "only";
    LegTrainingReport single;
    CHECK(train_leg_model(one_recording, params, &single).decision_threshold() == 0.5);
    CHECK_FALSE(single.calibrated);
    params.calibration_folds = 1;
    CHECK_THROWS_WITH(train_leg_model(scans, params), Catch::Contains("calibration_folds = 1"));
    params.calibration_folds = 3;
    params.augment_decimation = {1};
    CHECK_THROWS_WITH(train_leg_model(scans, params), Catch::Contains("augment_decimation = 1"));
}

TEST_CASE("resolution augmentation adds the decimated scans' clusters to training") {
    const auto scans = test::synthetic_leg_scans(12, 4, 3);
    LegTrainingParams params = small_recipe(2);
    params.threshold = 0.5;
    LegTrainingReport plain, augmented;
    train_leg_model(scans, params, &plain);
    params.augment_decimation = {2, 3};
    train_leg_model(scans, params, &augmented);
    LegSamples by_hand;
    extract_leg_samples(scans, params.segmentation, by_hand);
    for (int k : {2, 3}) {
        std::vector<LabelledScan> d;
        for (const auto& s : scans) d.push_back(decimate_scan(s, k, static_cast<int>(s.scan_id % k)));
        extract_leg_samples(d, params.segmentation, by_hand);
    }
    CHECK(augmented.rows == by_hand.set.rows());
    CHECK(augmented.rows > plain.rows);
}

TEST_CASE("the model file stores the decision threshold; version 1 files load with 0.5") {
    TrainingSet t;
    t.dims = 2;
    t.x = {0.0f, 0.0f, 1.0f, 1.0f, 0.2f, 0.1f, 0.9f, 0.8f};
    t.y = {0, 1, 0, 1};
    ForestParams p;
    p.trees = 3;
    auto forest = RandomForest::train(t, p);
    CHECK(forest.decision_threshold() == 0.5);
    forest.set_decision_threshold(0.3137254901960784);
    std::stringstream io;
    forest.save(io);
    const std::string text = io.str();
    CHECK(text.rfind("emonav_forest 2\n", 0) == 0);
    CHECK(text.find("\nthreshold ") != std::string::npos);
    const auto back = RandomForest::load(io, "mem");
    CHECK(back.decision_threshold() == forest.decision_threshold());
    // Version 1: no threshold line.
    std::string v1 = text;
    v1.replace(0, 15, "emonav_forest 1");
    const auto at = v1.find("threshold ");
    v1.erase(at, v1.find('\n', at) - at + 1);
    std::istringstream in1(v1);
    const auto old = RandomForest::load(in1, "v1");
    CHECK(old.decision_threshold() == 0.5);
    CHECK(old.node_count() == forest.node_count());
    // A threshold outside [0, 1] or missing in version 2 is an error naming the line.
    std::string bad = text;
    bad.replace(bad.find("threshold ") + 10, bad.find('\n', bad.find("threshold ")) - bad.find("threshold ") - 10,
                "1.5");
    std::istringstream in_bad(bad);
    CHECK_THROWS_WITH(RandomForest::load(in_bad, "bad"), Catch::Contains("bad:4") && Catch::Contains("threshold"));
    std::istringstream in_missing(v1.replace(0, 15, "emonav_forest 2"));
    CHECK_THROWS_WITH(RandomForest::load(in_missing, "missing"), Catch::Contains("missing:4"));
    CHECK_THROWS_AS(forest.set_decision_threshold(-0.1), Error);
}
