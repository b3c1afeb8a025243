// Leg detection: one 768-beam scan through segmentation, features and a 100-tree forest; and the forest
// against OpenCV's cv::ml::RTrees (the classifier of the ROS leg_detector) trained with the same settings on
// the same data, side by side: training time, per-sample inference, accuracy on held-out recordings.
// Data: the shared real scans (../shared/data/legs/lt_train_scans.csv) when present, else synthetic scans.
#include <emonav/perception.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "harness.hpp"

#ifdef EMONAV_HAVE_OPENCV
#include <opencv2/ml.hpp>
#endif

namespace en = emonav;
namespace ep = emonav::perception;

namespace {

/// Synthetic labelled scans (circles for legs, segments for walls and furniture), for machines without
/// the shared data.
std::vector<ep::LabelledScan> synthetic_scans(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<ep::LabelledScan> out;
    for (int s = 0; s < count; ++s) {
        struct C {
            en::core::Vec2 c;
            double r;
        };
        struct S {
            en::core::Vec2 a, b;
        };
        std::vector<C> legs;
        std::vector<S> segs;
        for (int k = 0; k < 4; ++k) {
            const double r = 0.8 + 5.0 * u(rng), a = -2.0 + 4.0 * u(rng);
            legs.push_back({{r * std::cos(a), r * std::sin(a)}, 0.04 + 0.04 * u(rng)});
        }
        for (int k = 0; k < 12; ++k) {
            const double r = 0.8 + 8.0 * u(rng), a = -2.3 + 4.6 * u(rng), len = 0.1 + 2.0 * u(rng), o = 6.3 * u(rng);
            const en::core::Vec2 c(r * std::cos(a), r * std::sin(a)), d(std::cos(o), std::sin(o));
            segs.push_back({c - 0.5 * len * d, c + 0.5 * len * d});
        }
        ep::LabelledScan ls;
        ls.file = "synthetic_" + std::to_string(s % 6);
        ls.scan.angle_min = -2.356194496;
        ls.scan.angle_increment = 0.006135923;
        ls.scan.range_min = 0.03;
        ls.scan.range_max = 11.0;
        ls.scan.ranges.resize(768);
        ls.labels.resize(768);
        for (int i = 0; i < 768; ++i) {
            const double ang = ls.scan.angle_min + ls.scan.angle_increment * i;
            const en::core::Vec2 d(std::cos(ang), std::sin(ang));
            double best = std::numeric_limits<double>::infinity();
            bool leg = false;
            for (const auto& c : legs) {
                const double b = d.dot(c.c), disc = b * b - (c.c.squaredNorm() - c.r * c.r);
                if (disc >= 0.0 && b - std::sqrt(disc) > 0.0 && b - std::sqrt(disc) < best) {
                    best = b - std::sqrt(disc);
                    leg = true;
                }
            }
            for (const auto& g : segs) {
                const en::core::Vec2 e = g.b - g.a;
                const double den = d.x() * e.y() - d.y() * e.x();
                if (std::abs(den) < 1e-12) continue;
                const double t = (g.a.x() * e.y() - g.a.y() * e.x()) / den;
                const double v = (g.a.x() * d.y() - g.a.y() * d.x()) / den;
                if (t > 0.0 && v >= 0.0 && v <= 1.0 && t < best) {
                    best = t;
                    leg = false;
                }
            }
            const bool hit = best < 11.0;
            ls.scan.ranges[static_cast<std::size_t>(i)] =
                hit ? static_cast<float>(best + noise(rng)) : std::numeric_limits<float>::quiet_NaN();
            ls.labels[static_cast<std::size_t>(i)] = hit ? (leg ? ep::kBeamLeg : ep::kBeamNotLeg) : ep::kBeamUnknown;
        }
        out.push_back(std::move(ls));
    }
    return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    const auto options = en::bench::parse_options(argc, argv);
    const std::filesystem::path shared = std::filesystem::path(EMONAV_SHARED_DIR) / "data/legs/lt_train_scans.csv";
    std::vector<ep::LabelledScan> scans;
    std::string source = "synthetic";
    if (!options.smoke && std::filesystem::exists(shared)) {
        scans = ep::read_scans_csv(shared.string());
        source = "lt_train";
    } else {
        scans = synthetic_scans(options.smoke ? 60 : 600, 7);
    }

    // Held-out split by recording: fold 0 of a grouped 3-fold split is the test set.
    const auto folds = ep::grouped_folds(scans, 3);
    ep::LegSamples samples;
    ep::extract_leg_samples(scans, {}, samples);
    ep::TrainingSet train, test;
    train.dims = test.dims = samples.set.dims;
    for (std::size_t i = 0; i < samples.set.rows(); ++i)
        (folds[samples.scan[i]] == 0 ? test : train).add(samples.set.row(i), samples.set.y[i]);

    // leg_tracker's forest settings (100 trees, depth 20, min 2 samples, 2 features per split), both sides.
    ep::ForestParams params;
    params.trees = options.smoke ? 10 : 100;
    params.max_depth = 20;
    params.min_samples_split = 2;
    params.features_per_split = 2;
    params.balance = ep::ClassBalance::weighted;
    params.active_features = ep::leg_feature_indices(ep::LegFeatureSet::robust);
    [[maybe_unused]] const auto& active = params.active_features;  // read by the OpenCV peer only

    auto t0 = std::chrono::steady_clock::now();
    const auto forest = ep::RandomForest::train(train, params);
    const double ours_train_s = seconds_since(t0);

    std::vector<float> ours_p(test.rows());
    for (std::size_t i = 0; i < test.rows(); ++i) ours_p[i] = forest.predict(test.row(i));
    const auto ours_m = ep::evaluate_binary(ours_p, test.y);

    // 1. A full 768-beam scan: segmentation + features + forest, on the scan with the median cluster count.
    ep::LegDetector detector(forest);
    std::vector<std::pair<std::size_t, std::size_t>> by_clusters;
    for (std::size_t s = 0; s < scans.size(); ++s) by_clusters.push_back({detector.detect(scans[s].scan).size(), s});
    std::sort(by_clusters.begin(), by_clusters.end());
    const auto& scan = scans[by_clusters[by_clusters.size() / 2].second].scan;
    const std::size_t clusters = detector.detect(scan).size();
    const int repeats = options.smoke ? 3 : std::max(options.repeats, 2001);
    std::size_t sink = 0;
    const double detect_ns = en::bench::median_ns([&] { sink += detector.detect(scan).size(); }, repeats, 200);

    ep::Segmenter segmenter;
    ep::Segmentation seg;
    const double seg_ns = en::bench::median_ns(
        [&] {
            segmenter.segment(scan, seg);
            sink += seg.clusters.size();
        },
        repeats, 5);
    ep::LegFeatureExtractor extractor;
    std::vector<float> rows(seg.clusters.size() * ep::kLegFeatureCount);
    const double feat_ns = en::bench::median_ns(
        [&] {
            for (std::size_t k = 0; k < seg.clusters.size(); ++k)
                extractor.compute(scan, seg, k, rows.data() + k * ep::kLegFeatureCount);
        },
        repeats, 5);
    float fsink = 0.0f;
    std::vector<float> probs(seg.clusters.size());
    const double forest_ns = en::bench::median_ns(
        [&] {
            forest.predict_batch(rows.data(), seg.clusters.size(), ep::kLegFeatureCount, probs.data());
            fsink += probs[0];
        },
        repeats, 5);

    char extra[256];
    std::snprintf(extra, sizeof extra, "source=%s beams=%zu clusters=%zu trees=%zu nodes=%zu", source.c_str(),
                  scan.size(), clusters, forest.tree_count(), forest.node_count());
    en::bench::report("legs_detect_scan768", detect_ns, "", 0.0, extra);
    en::bench::report("legs_segment_scan768", seg_ns, "", 0.0, extra);
    en::bench::report("legs_features_scan768", feat_ns, "", 0.0, extra);
    en::bench::report("legs_forest_scan768", forest_ns, "", 0.0, extra);

    // 1b. The same scan through the shipped default model (models/legs_default.forest, 100 trees).
    const std::filesystem::path model = std::filesystem::path(EMONAV_SOURCE_DIR) / "models/legs_default.forest";
    if (std::filesystem::exists(model)) {
        ep::LegDetector shipped(ep::RandomForest::load(model.string(), ep::kLegFeatureCount));
        const double shipped_ns = en::bench::median_ns([&] { sink += shipped.detect(scan).size(); }, repeats, 200);
        std::snprintf(extra, sizeof extra, "source=%s beams=%zu clusters=%zu trees=%zu nodes=%zu model=legs_default",
                      source.c_str(), scan.size(), clusters, shipped.forest().tree_count(),
                      shipped.forest().node_count());
        en::bench::report("legs_detect_scan768_default_model", shipped_ns, "", 0.0, extra);
    }

    // 2. Forest inference on 1000 held-out samples, one predict() call per sample as OpenCV's predict()
    //    below (per-sample time = median / 1000), and with predict_batch.
    const std::size_t batch = std::min<std::size_t>(1000, test.rows());
    std::vector<float> batch_out(batch);
    const double ours_vec_ns = en::bench::median_ns(
        [&] {
            forest.predict_batch(test.x.data(), batch, test.dims, batch_out.data());
            fsink += batch_out[0];
        },
        options.smoke ? 3 : options.repeats);
    const double ours_batch_ns = en::bench::median_ns(
        [&] {
            for (std::size_t i = 0; i < batch; ++i) fsink += forest.predict(test.row(i));
        },
        options.smoke ? 3 : options.repeats);

    std::snprintf(extra, sizeof extra,
                  "source=%s batch=%zu train_rows=%zu test_rows=%zu train_s=%.2f f1=%.4f auc=%.4f ap=%.4f "
                  "precision=%.4f recall=%.4f",
                  source.c_str(), batch, train.rows(), test.rows(), ours_train_s, ours_m.f1, ours_m.auc, ours_m.ap,
                  ours_m.precision, ours_m.recall);
#ifdef EMONAV_HAVE_OPENCV
    // The same data (active feature columns only), the same settings; priors = the same class weights.
    auto to_mat = [&](const ep::TrainingSet& set) {
        cv::Mat m(static_cast<int>(set.rows()), static_cast<int>(active.size()), CV_32F);
        for (std::size_t i = 0; i < set.rows(); ++i)
            for (std::size_t j = 0; j < active.size(); ++j)
                m.at<float>(static_cast<int>(i), static_cast<int>(j)) = set.row(i)[active[j]];
        return m;
    };
    const cv::Mat xtr = to_mat(train), xte = to_mat(test);
    cv::Mat ytr(static_cast<int>(train.rows()), 1, CV_32S);
    std::size_t pos = 0;
    for (std::size_t i = 0; i < train.rows(); ++i) {
        ytr.at<int>(static_cast<int>(i)) = train.y[i];
        pos += train.y[i];
    }
    const double n = static_cast<double>(train.rows());
    cv::Mat priors = (cv::Mat_<float>(1, 2) << static_cast<float>(n / (2.0 * static_cast<double>(train.rows() - pos))),
                      static_cast<float>(n / (2.0 * static_cast<double>(pos))));
    auto rt = cv::ml::RTrees::create();
    rt->setMaxDepth(params.max_depth);
    rt->setMinSampleCount(params.min_samples_split);
    rt->setRegressionAccuracy(0);
    rt->setUseSurrogates(false);
    rt->setMaxCategories(2);
    rt->setPriors(priors);
    rt->setCalculateVarImportance(false);
    rt->setActiveVarCount(params.features_per_split);
    rt->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.trees, 0.0));
    cv::theRNG().state = 42;
    t0 = std::chrono::steady_clock::now();
    rt->train(cv::ml::TrainData::create(xtr, cv::ml::ROW_SAMPLE, ytr));
    const double cv_train_s = seconds_since(t0);
    // Probability = fraction of trees voting "leg" (leg_tracker's getVotes formula).
    std::vector<float> cv_p(test.rows());
    cv::Mat votes;
    rt->getVotes(xte, votes, 0);
    int col1 = 1;  // the header row of getVotes holds the class labels
    if (votes.at<int>(0, 0) == 1) col1 = 0;
    for (std::size_t i = 0; i < test.rows(); ++i) {
        const int v1 = votes.at<int>(static_cast<int>(i) + 1, col1),
                  v0 = votes.at<int>(static_cast<int>(i) + 1, 1 - col1);
        cv_p[i] = static_cast<float>(v1) / static_cast<float>(std::max(1, v0 + v1));
    }
    const auto cv_m = ep::evaluate_binary(cv_p, test.y);
    float csink = 0.0f;
    const double cv_batch_ns = en::bench::median_ns(
        [&] {
            for (std::size_t i = 0; i < batch; ++i) csink += rt->predict(xte.row(static_cast<int>(i)));
        },
        options.smoke ? 3 : options.repeats);
    en::bench::do_not_optimize(csink);
    en::bench::report("legs_forest_predict_1000", ours_batch_ns, "opencv_rtrees_predict", cv_batch_ns, extra);
    en::bench::report("legs_forest_predict_batch_1000", ours_vec_ns, "opencv_rtrees_predict", cv_batch_ns);
    std::snprintf(extra, sizeof extra,
                  "peer_train_s=%.2f peer_f1=%.4f peer_auc=%.4f peer_ap=%.4f peer_precision=%.4f peer_recall=%.4f "
                  "train_ratio=%.3f",
                  cv_train_s, cv_m.f1, cv_m.auc, cv_m.ap, cv_m.precision, cv_m.recall, ours_train_s / cv_train_s);
    en::bench::report("legs_forest_vs_opencv_accuracy", ours_batch_ns, "opencv_rtrees_predict", cv_batch_ns, extra);
#else
    en::bench::report("legs_forest_predict_1000", ours_batch_ns, "", 0.0, extra);
    en::bench::report("legs_forest_predict_batch_1000", ours_vec_ns);
#endif
    en::bench::do_not_optimize(sink);
    en::bench::do_not_optimize(fsink);
    return 0;
}
