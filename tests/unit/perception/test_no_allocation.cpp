// The per-scan paths (LegDetector::detect, PeopleTracker::update) do not allocate once warmed up.
// This file replaces the global allocation functions of the test executable with counting ones.
#include <catch2/catch.hpp>

#include "counting_allocator.hpp"
#include "emonav/perception/leg_dataset.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "scan_shapes.hpp"

namespace {
long allocations() { return emonav::test::allocation_count().load(); }
}  // namespace

using namespace emonav;
using namespace emonav::perception;

TEST_CASE("detector and tracker do not allocate per scan after warm-up") {
    // Scans of two people walking past each other in front of a wall, and a forest trained on such scans.
    std::vector<core::LaserScan> scans;
    std::vector<LabelledScan> labelled;
    for (int k = 0; k < 40; ++k) {
        const double t = 0.1 * k;
        const double s = 0.15 * std::sin(5.6 * t);
        const core::Vec2 a(0.5 + 0.8 * t, 0.3), b(3.5 - 0.8 * t, -0.3);
        std::vector<test::CircleShape> legs = {{a + core::Vec2(s, 0.1), 0.055},
                                               {a + core::Vec2(-s, -0.1), 0.055},
                                               {b + core::Vec2(-s, 0.1), 0.055},
                                               {b + core::Vec2(s, -0.1), 0.055}};
        scans.push_back(test::cast_scan(legs, {{{5.0, -3.0}, {5.0, 3.0}}, {{2.0, 2.0}, {3.0, 2.5}}}));
        LabelledScan ls;
        ls.scan = scans.back();
        ls.labels.assign(ls.scan.size(), kBeamNotLeg);
        for (std::size_t i = 0; i < ls.scan.size(); ++i)
            for (const auto& c : legs)
                if (ls.scan.is_valid(i) && std::abs((ls.scan.point(i) - c.center).norm() - c.radius) < 1e-3)
                    ls.labels[i] = kBeamLeg;
        labelled.push_back(ls);
    }
    LegSamples samples;
    extract_leg_samples(labelled, {}, samples);
    ForestParams fp;
    fp.trees = 10;
    LegDetector detector(RandomForest::train(samples.set, fp));
    PeopleTracker tracker;
    for (std::size_t k = 0; k < scans.size(); ++k) tracker.update(detector.detect(scans[k]), 0.1 * k);
    tracker.reset();

    const long before = allocations();
    REQUIRE(before > 0);  // the counter sees the allocations of the set-up above
    std::size_t people = 0;
    for (std::size_t k = 0; k < scans.size(); ++k)
        people += tracker.update(detector.detect(scans[k]), 10.0 + 0.1 * k).size();
    const long during = allocations() - before;
    CHECK(during == 0);
    CHECK(people > 40);  // the loop really tracked people
}
