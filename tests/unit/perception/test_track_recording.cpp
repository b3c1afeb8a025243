// Tracking over a recording: odometry interpolation, and odometry compensating the sensor's own motion.
#include <catch2/catch.hpp>

#include <sstream>

#include "emonav/perception/track_recording.hpp"
#include "scan_shapes.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
/// A forest that calls every cluster a leg (one leaf, probability 1).
RandomForest always_leg() {
    std::istringstream in(
        "emonav_forest 1\ninputs 29\ndescription always a leg\ntrees 1\ntree 0 1\n-1 0x1p+0 0\nend\n");
    return RandomForest::load(in, "always_leg", kLegFeatureCount);
}

/// Scans of a person standing at world (3, 0) (legs 0.24 m apart) seen by a sensor driving along +x at
/// 0.5 m/s, 10 Hz, with its odometry.
struct MovingSensorRecording {
    std::vector<LabelledScan> scans;
    std::vector<OdometrySample> odometry;
};

MovingSensorRecording moving_sensor(int n) {
    MovingSensorRecording r;
    for (int k = 0; k < n; ++k) {
        const double t = 0.1 * k, x = 0.5 * t;
        LabelledScan s;
        s.file = "moving.bag";
        s.topic = "/scan";
        s.scan_id = k;
        s.stamp = t;
        s.scan = test::cast_scan({{{3.0 - x, 0.12}, 0.05}, {{3.0 - x, -0.12}, 0.05}}, {});
        s.labels.assign(s.scan.size(), kBeamUnknown);
        r.scans.push_back(s);
        r.odometry.push_back({t, core::Pose2(x, 0.0, 0.0)});
    }
    return r;
}
}  // namespace

TEST_CASE("odometry interpolation: position linear, yaw along the shorter arc, bounded extrapolation") {
    const OdometryInterpolator odom({{0.0, core::Pose2(0.0, 0.0, 3.0)}, {1.0, core::Pose2(2.0, -1.0, -3.0)}}, 0.2,
                                    "o.csv");
    const core::Pose2 mid = odom.at(0.5);
    CHECK(mid.position.x() == Approx(1.0));
    CHECK(mid.position.y() == Approx(-0.5));
    CHECK(std::abs(mid.yaw) == Approx(core::kPi));  // 3.0 -> -3.0 passes through pi, not 0
    CHECK(odom.at(-0.1).position.x() == 0.0);
    CHECK(odom.at(1.15).position.x() == 2.0);
    CHECK_THROWS_WITH(odom.at(1.5), Catch::Contains("o.csv: stamp = 1.5") && Catch::Contains("outside"));
    CHECK_THROWS_WITH(OdometryInterpolator({}, 0.2, "e.csv"), Catch::Contains("e.csv"));
    CHECK_THROWS_AS(OdometryInterpolator({{1.0, {}}, {0.5, {}}}), Error);
}

TEST_CASE("track_recording: odometry removes the sensor's own motion from a standing person") {
    const auto rec = moving_sensor(20);
    const OdometryInterpolator odom(rec.odometry);
    for (const bool with_odometry : {true, false}) {
        LegDetector detector(always_leg());
        PeopleTracker tracker;
        LabelledScanSource source(rec.scans, with_odometry ? &odom : nullptr);
        std::vector<TrackRow> rows;
        CHECK(track_recording(source, detector, tracker, [&](const TrackRow& r) { rows.push_back(r); }) == 20);
        REQUIRE(!rows.empty());
        const TrackRow& last = rows.back();
        CHECK(last.stamp == Approx(1.9));
        // Position: in the scan's own frame either way (the person is 3 - 0.95 m ahead).
        CHECK(last.position.x() == Approx(3.0 - 0.95).margin(0.08));
        CHECK(std::abs(last.position.y()) < 0.05);
        if (with_odometry) {
            CHECK(last.velocity.norm() < 0.1);  // standing still over the ground
        } else {
            CHECK(last.velocity.x() == Approx(-0.5).margin(0.15));  // the sensor's motion, seen in its frame
        }
        for (const auto& r : rows) CHECK(r.track_id == rows.front().track_id);
    }
    // A scan of another sensor in the same file is refused.
    auto mixed = rec.scans;
    mixed[3].topic = "/other";
    LegDetector detector(always_leg());
    PeopleTracker tracker;
    LabelledScanSource source(mixed);
    CHECK_THROWS_WITH(track_recording(source, detector, tracker, [](const TrackRow&) {}),
                      Catch::Contains("scans row 4") && Catch::Contains("one sensor"));
}

TEST_CASE("the detector's threshold comes from the model unless given") {
    auto forest = always_leg();
    forest.set_decision_threshold(0.37);
    CHECK(LegDetector(forest).threshold() == 0.37);
    LegDetectorParams p;
    p.leg_threshold = 0.6;
    CHECK(LegDetector(forest, p).threshold() == 0.6);
    p.leg_threshold = 1.5;
    CHECK_THROWS_WITH(LegDetector(forest, p), Catch::Contains("leg_threshold = 1.5"));
}
