#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "emonav/perception/leg_dataset.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "scan_shapes.hpp"
#include "synthetic_leg_scans.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
std::vector<LabelledScan> synthetic_scans(int count, unsigned seed) {
    return test::synthetic_leg_scans(count, seed, 4);
}

RandomForest train_synthetic() {
    LegSamples samples;
    extract_leg_samples(synthetic_scans(120, 11), {}, samples);
    ForestParams p;
    p.trees = 30;
    return RandomForest::train(samples.set, p);
}
}  // namespace

TEST_CASE("cluster labelling rule") {
    Segmentation seg;
    seg.valid.assign(6, 1);
    seg.points.assign(6, core::Vec2::Zero());
    seg.beams = {0, 1, 2, 3, 4, 5};
    seg.clusters = {{0, 4, 0, 3, core::Vec2::Zero()}, {4, 2, 4, 5, core::Vec2::Zero()}};
    CHECK(label_cluster({1, 1, 0, 0, 0, 0}, seg, 0) == ClusterLabel::positive);    // half carry 1
    CHECK(label_cluster({1, 0, 0, 0, 0, 0}, seg, 0) == ClusterLabel::ignored);     // some 1 but < half
    CHECK(label_cluster({0, 0, -1, -1, 0, 0}, seg, 0) == ClusterLabel::negative);  // no 1, half 0
    CHECK(label_cluster({0, -1, -1, -1, 0, 0}, seg, 0) == ClusterLabel::ignored);  // no 1, < half 0
    CHECK(label_cluster({-1, -1, -1, -1, 1, -1}, seg, 1) == ClusterLabel::positive);
    CHECK_THROWS_AS(label_cluster({0, 0}, seg, 0), Error);
    CHECK_THROWS_AS(label_cluster({0, 0, 0, 0, 0, 0}, seg, 2), Error);
}

TEST_CASE("binary metrics equal brute force definitions") {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> q(0, 10);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<float> p;
        std::vector<std::uint8_t> y;
        for (int i = 0; i < 60; ++i) {
            y.push_back(static_cast<std::uint8_t>(q(rng) < 3));
            p.push_back(static_cast<float>(q(rng) + (y.back() ? 2 : 0)) / 12.0f);  // ties on purpose
        }
        const auto m = evaluate_binary(p, y, 0.5);
        double pairs = 0.0, wins = 0.0;
        std::size_t tp = 0, fp = 0, pos = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            pos += y[i];
            if (p[i] > 0.5f) (y[i] ? tp : fp) += 1;
            for (std::size_t j = 0; j < p.size(); ++j)
                if (y[i] && !y[j]) {
                    pairs += 1.0;
                    wins += p[i] > p[j] ? 1.0 : (p[i] == p[j] ? 0.5 : 0.0);
                }
        }
        CHECK(m.auc == Approx(wins / pairs));
        CHECK(m.precision == Approx(tp + fp ? double(tp) / double(tp + fp) : 0.0));
        CHECK(m.recall == Approx(double(tp) / double(pos)));
        // AP: sum over distinct thresholds of (R_k - R_{k-1}) P_k, brute force.
        double ap = 0.0, prev_r = 0.0;
        std::vector<float> th(p);
        std::sort(th.begin(), th.end(), std::greater<float>());
        th.erase(std::unique(th.begin(), th.end()), th.end());
        for (float t : th) {
            std::size_t a = 0, b = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
                if (p[i] >= t) (y[i] ? a : b) += 1;
            const double r = double(a) / double(pos);
            ap += (r - prev_r) * double(a) / double(a + b);
            prev_r = r;
        }
        CHECK(m.ap == Approx(ap));
    }
    const auto perfect = evaluate_binary({0.9f, 0.8f, 0.1f}, {1, 1, 0});
    CHECK(perfect.auc == 1.0);
    CHECK(perfect.ap == 1.0);
    CHECK(perfect.f1 == 1.0);
    CHECK_THROWS_AS(evaluate_binary({0.1f}, {}), Error);
}

TEST_CASE("binary metrics that are undefined are NaN, never a made-up 0.5") {
    const auto none = evaluate_binary({}, {});
    CHECK(std::isnan(none.auc));
    CHECK(std::isnan(none.precision));
    CHECK(std::isnan(none.recall));
    CHECK(none.undefined() == "precision, recall, f1, auc, ap");
    CHECK_THAT(none.undefined_reason(), Catch::Contains("0 clusters") && Catch::Contains("nothing to score"));
    const auto no_positive = evaluate_binary({0.9f, 0.2f}, {0, 0});
    CHECK(std::isnan(no_positive.auc));
    CHECK(std::isnan(no_positive.recall));
    CHECK(std::isnan(no_positive.ap));
    CHECK(no_positive.precision == 0.0);  // one predicted positive, wrong
    CHECK(no_positive.undefined() == "recall, f1, auc, ap");
    CHECK_THAT(no_positive.undefined_reason(), Catch::Contains("2 clusters, 0 positive"));
    const auto only_positive = evaluate_binary({0.9f, 0.7f}, {1, 1});
    CHECK(std::isnan(only_positive.auc));
    CHECK(only_positive.ap == 1.0);
    CHECK(only_positive.recall == 1.0);
    CHECK(only_positive.undefined() == "auc");
    const auto none_predicted = evaluate_binary({0.1f, 0.2f}, {1, 0});
    CHECK(std::isnan(none_predicted.precision));
    CHECK(std::isnan(none_predicted.f1));
    CHECK(none_predicted.recall == 0.0);
    CHECK(none_predicted.auc == 0.0);  // the ranking is defined (the positive scores below the negative)
    CHECK(none_predicted.undefined() == "precision, f1");
    const auto defined = evaluate_binary({0.9f, 0.1f}, {1, 0});
    CHECK(defined.undefined().empty());
    CHECK(defined.undefined_reason().empty());
}

TEST_CASE("leg detector finds legs among walls and boxes") {
    const auto forest = train_synthetic();
    LegDetector detector(forest);
    const auto test = synthetic_scans(40, 99);
    LegSamples samples;
    extract_leg_samples(test, {}, samples);
    std::vector<float> p;
    for (std::size_t i = 0; i < samples.set.rows(); ++i) p.push_back(forest.predict(samples.set.row(i)));
    const auto m = evaluate_binary(p, samples.set.y);
    CHECK(m.auc > 0.95);
    CHECK(m.f1 > 0.8);

    // Two legs in front of a wall, detected in the sensor frame and in the map frame.
    const auto scan = test::cast_scan({{{2.0, 0.15}, 0.06}, {{2.0, -0.15}, 0.06}}, {{{3.5, -3.0}, {3.5, 3.0}}});
    const auto& legs = detector.detect(scan);
    CHECK(legs.size() == detector.segmentation().clusters.size());
    int found = 0;
    for (const auto& l : legs) {
        if (l.position.x() < 2.5) {
            ++found;
            CHECK(l.probability > 0.5f);
            CHECK(std::abs(std::abs(l.position.y()) - 0.15) < 0.05);
        } else {
            CHECK(l.probability < 0.5f);
        }
    }
    CHECK(found == 2);
    CHECK(detector.features().size() == legs.size() * kLegFeatureCount);
    const core::Pose2 pose(1.0, 2.0, core::kPi / 2);
    const auto& in_map = detector.detect(scan, pose);
    for (const auto& l : in_map)
        if (l.position.y() < 4.5) CHECK(std::abs(l.position.y() - 4.0) < 0.1);  // legs 2 m ahead along +y
}

TEST_CASE("leg detector validates its forest and params") {
    TrainingSet t;
    t.dims = 2;
    t.x = {0.0f, 0.0f, 1.0f, 1.0f};
    t.y = {0, 1};
    ForestParams p;
    p.trees = 2;
    CHECK_THROWS_WITH(LegDetector(RandomForest::train(t, p)), Catch::Contains("forest.input_count() = 2"));
    CHECK_THROWS_AS(LegDetector(RandomForest()), Error);
    LegDetectorParams dp;
    dp.min_probability = 2.0;
    CHECK_THROWS_AS(dp.validate(), Error);
}
