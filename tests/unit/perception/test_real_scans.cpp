// Grouped cross-validation on the shared real scans (leg_tracker's training recordings); skipped when the
// file is not beside the checkout. Small forests keep the runtime modest; the floors were measured with them
// (docs/perception.md gives the full-size figures).
#include <catch2/catch.hpp>

#include "emonav/perception/leg_dataset.hpp"
#include "test_paths.hpp"

using namespace emonav;
using namespace emonav::perception;

TEST_CASE("grouped cross-validation on the real training scans") {
    const auto path = test::shared_file("data/legs/lt_train_scans.csv");
    EMONAV_SKIP_IF_EMPTY(path);
    const auto scans = read_scans_csv(path.string());
    REQUIRE(scans.size() == 2508);
    LegSamples samples;
    extract_leg_samples(scans, {}, samples);
    std::size_t positives = 0;
    for (auto y : samples.set.y) positives += y;
    // The reference counts 1852 positive and 40881 negative clusters with leg_tracker's own region growing;
    // the exact components here merge a few more points.
    CHECK(positives >= 1800);
    CHECK(positives <= 1900);
    CHECK(samples.set.rows() - positives >= 38000);
    CHECK(samples.set.rows() - positives <= 42000);

    const auto folds = grouped_folds(scans, 3);
    // No recording of positives is split across folds.
    for (std::size_t s = 1; s < scans.size(); ++s)
        if (scans[s].file == scans[s - 1].file && scans[s].file.rfind("positive", 0) == 0)
            CHECK(folds[s] == folds[s - 1]);

    ForestParams params;
    params.trees = 12;
    params.max_depth = 14;
    params.min_samples_leaf = 3;
    params.threads = 2;
    params.active_features = leg_feature_indices(LegFeatureSet::robust);
    std::vector<float> p;
    std::vector<std::uint8_t> y;
    for (int k = 0; k < 3; ++k) {
        TrainingSet train, test;
        train.dims = test.dims = samples.set.dims;
        for (std::size_t i = 0; i < samples.set.rows(); ++i)
            (folds[samples.scan[i]] == k ? test : train).add(samples.set.row(i), samples.set.y[i]);
        const auto forest = RandomForest::train(train, params);
        for (std::size_t i = 0; i < test.rows(); ++i) {
            p.push_back(forest.predict(test.row(i)));
            y.push_back(test.y[i]);
        }
    }
    const auto m = evaluate_binary(p, y);
    INFO("f1 " << m.f1 << " auc " << m.auc << " ap " << m.ap);
    // Measured with these settings: F1 ~0.55, AUC ~0.95, AP ~0.55 (the reference's leg_tracker-style
    // forest on the same split: F1 0.32, AUC 0.956, AP 0.465).
    CHECK(m.auc > 0.92);
    CHECK(m.f1 > 0.45);
    CHECK(m.ap > 0.45);
}
