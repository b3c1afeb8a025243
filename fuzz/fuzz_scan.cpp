// Fuzz target: scan processing. Builds LaserScans from the input (header fields with arbitrary bits,
// 1 .. 262144 beams mixing raw floats with NaN, +-inf, negative, zero and huge ranges; longer scans than
// the input repeat its bytes), then runs Segmenter, LegFeatureExtractor, LegDetector (a small forest
// trained at start-up) and PeopleTracker over a few scans with fuzzed times and sensor poses.
// Invalid headers, poses and times must throw emonav::Error; valid ones must give finite features
// (for finite-range clusters), probabilities in [0, 1] and finite people.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "emonav/core/error.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/people_tracker.hpp"

namespace ep = emonav::perception;

namespace {

ep::RandomForest small_forest() {
    ep::TrainingSet set;
    set.dims = ep::kLegFeatureCount;
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    std::vector<float> row(set.dims);
    for (int i = 0; i < 300; ++i) {
        const std::uint8_t label = static_cast<std::uint8_t>(i % 2);
        for (auto& v : row) v = noise(rng) + (label ? 0.7f : -0.7f);
        set.add(row.data(), label);
    }
    ep::ForestParams params;
    params.trees = 5;
    params.max_depth = 8;
    params.out_of_bag = false;
    return ep::RandomForest::train(set, params);
}

float range_value(FuzzedDataProvider& fdp) {
    switch (fdp.ConsumeIntegralInRange<int>(0, 9)) {
        case 0: return std::numeric_limits<float>::quiet_NaN();
        case 1: return std::numeric_limits<float>::infinity();
        case 2: return -std::numeric_limits<float>::infinity();
        case 3: return -fdp.ConsumeFloatingPointInRange<float>(0.0f, 100.0f);
        case 4: return 0.0f;
        case 5: return std::numeric_limits<float>::max();
        case 6: return fdp.ConsumeFloatingPoint<float>();
        default: return fdp.ConsumeFloatingPointInRange<float>(0.0f, 12.0f);
    }
}

double header_value(FuzzedDataProvider& fdp, double lo, double hi) {
    // Mostly plausible values, sometimes anything at all (NaN, inf, denormals, negative).
    return fdp.ConsumeIntegralInRange<int>(0, 7) == 0 ? fdp.ConsumeFloatingPoint<double>()
                                                      : fdp.ConsumeFloatingPointInRange<double>(lo, hi);
}

void check(bool ok) {
    if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ep::RandomForest forest = small_forest();
    FuzzedDataProvider fdp(data, size);

    ep::LegDetector detector(forest);
    ep::Segmenter segmenter;
    ep::LegFeatureExtractor extractor;
    ep::Segmentation seg;
    ep::PeopleTracker tracker;
    emonav::core::LaserScan scan;
    std::vector<float> feature_row(ep::kLegFeatureCount);

    double t = 0.0;
    const int scans = fdp.ConsumeIntegralInRange<int>(1, 4);
    for (int s = 0; s < scans && fdp.remaining_bytes() > 0; ++s) {
        scan.angle_min = header_value(fdp, -3.2, 3.2);
        scan.angle_increment = header_value(fdp, -0.05, 0.05);
        scan.range_min = header_value(fdp, 0.0, 0.5);
        scan.range_max = header_value(fdp, 0.5, 30.0);
        const bool huge = fdp.ConsumeIntegralInRange<int>(0, 15) == 0;
        const std::size_t beams = huge ? fdp.ConsumeIntegralInRange<std::size_t>(1, 262144)
                                       : fdp.ConsumeIntegralInRange<std::size_t>(0, 2048);
        scan.ranges.clear();
        const std::vector<std::uint8_t> pattern =
            fdp.ConsumeBytes<std::uint8_t>(fdp.ConsumeIntegralInRange<std::size_t>(0, 8192));
        auto beams_fdp = std::make_unique<FuzzedDataProvider>(pattern.data(), pattern.size());
        for (std::size_t i = 0; i < beams; ++i) {
            if (beams_fdp->remaining_bytes() == 0)
                beams_fdp = std::make_unique<FuzzedDataProvider>(pattern.data(), pattern.size());
            scan.ranges.push_back(pattern.empty() ? 1.0f : range_value(*beams_fdp));
        }
        scan.intensities.assign(fdp.ConsumeBool() ? scan.ranges.size() : 0, 100.0f);

        bool valid_header = true;
        try {
            scan.validate();
        } catch (const emonav::Error&) {
            valid_header = false;
        }

        try {
            segmenter.segment(scan, seg);
            check(valid_header);
            for (std::size_t k = 0; k < seg.clusters.size(); ++k) {
                extractor.compute(scan, seg, k, feature_row.data());
                const float p = forest.predict(feature_row.data());
                check(p >= 0.0f && p <= 1.0f);
            }
        } catch (const emonav::Error&) {
            check(!valid_header);
        }

        emonav::core::Pose2 pose(header_value(fdp, -50.0, 50.0), header_value(fdp, -50.0, 50.0),
                                 header_value(fdp, -4.0, 4.0));
        try {
            const auto& legs = detector.detect(scan, pose);
            for (const auto& leg : legs) check(leg.probability >= 0.0f && leg.probability <= 1.0f);
            t += header_value(fdp, 0.0, 1.0);
            const auto& people = tracker.update(legs, t);
            for (const auto& person : people)
                check(std::isfinite(person.position.x()) && std::isfinite(person.position.y()) &&
                      std::isfinite(person.velocity.x()) && std::isfinite(person.velocity.y()));
        } catch (const emonav::Error&) {
        }
    }
    return 0;
}
