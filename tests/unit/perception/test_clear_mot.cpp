// CLEAR MOT on hand-computed cases, and the tracks / truth / odometry CSV files.
#include <catch2/catch.hpp>

#include <sstream>

#include "emonav/perception/clear_mot.hpp"
#include "emonav/perception/tracking_csv.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
TrackRow track(double t, int id, double x, double y) { return {t, id, {x, y}, {0.0, 0.0}, 0.9}; }
TruthRow person(double t, int id, double x, double y) { return {t, id, {x, y}}; }
}  // namespace

TEST_CASE("CLEAR MOT: perfect tracks") {
    std::vector<TruthRow> truth;
    std::vector<TrackRow> tracks;
    for (int k = 0; k < 3; ++k) {
        truth.push_back(person(k, 7, k, 0.0));
        truth.push_back(person(k, 9, k, 2.0));
        tracks.push_back(track(k, 1, k, 0.0));
        tracks.push_back(track(k, 2, k, 2.0));
    }
    const auto r = evaluate_clear_mot(tracks, truth);
    CHECK(r.frames == 3);
    CHECK(r.truths == 6);
    CHECK(r.matches == 6);
    CHECK(r.misses + r.false_positives + r.id_switches + r.fragmentations == 0);
    CHECK(r.mota == 1.0);
    REQUIRE(r.motp);
    CHECK(*r.motp == 0.0);
}

TEST_CASE("CLEAR MOT: a hand-computed sequence with a miss, a false positive, switches and a fragment") {
    // t0: A-1 (0.1 m), B-2 (0.2 m). t1: A-1 (0.3 m), B missed, track 3 is a false positive. t2: the tracks
    // swap people: neither last correspondence holds, A-2 (0.1) and B-1 (0.4) are two identity switches.
    // t3: A keeps track 2 (0 m). The row at t = 1.5 is not a truth stamp and is ignored.
    const std::vector<TruthRow> truth = {person(0, 1, 0, 0), person(0, 2, 2, 0), person(1, 1, 0, 1), person(1, 2, 2, 1),
                                         person(2, 1, 0, 2), person(2, 2, 2, 2), person(3, 1, 0, 3)};
    const std::vector<TrackRow> tracks = {track(0, 1, 0.1, 0), track(0, 2, 2, 0.2), track(1, 1, 0, 1.3),
                                          track(1, 3, 5, 5),   track(1.5, 4, 0, 0), track(2, 2, 0, 2.1),
                                          track(2, 1, 2, 2.4), track(3, 2, 0, 3)};
    const auto r = evaluate_clear_mot(tracks, truth);
    CHECK(r.frames == 4);
    CHECK(r.truths == 7);
    CHECK(r.matches == 6);
    CHECK(r.misses == 1);
    CHECK(r.false_positives == 1);
    CHECK(r.id_switches == 2);
    CHECK(r.fragmentations == 1);
    CHECK(r.mota == Approx(1.0 - 4.0 / 7.0));
    REQUIRE(r.motp);
    CHECK(*r.motp == Approx(1.1 / 6.0));
    REQUIRE(r.people.size() == 2);
    const auto& a = r.people[0];
    CHECK(a.person_id == 1);
    CHECK(a.frames == 4);
    CHECK(a.matched == 4);
    CHECK(a.id_switches == 1);
    CHECK(a.fragmentations == 0);
    CHECK(a.track_ids == std::vector<int>{1, 2});
    const auto& b = r.people[1];
    CHECK(b.frames == 3);
    CHECK(b.matched == 2);
    CHECK(b.id_switches == 1);
    CHECK(b.fragmentations == 1);
    CHECK(b.track_ids == std::vector<int>{2, 1});
    // Row order does not matter.
    std::vector<TrackRow> shuffled(tracks.rbegin(), tracks.rend());
    CHECK(evaluate_clear_mot(shuffled, truth).mota == r.mota);
}

TEST_CASE("CLEAR MOT: a kept correspondence beats a nearer track; the assignment maximises matches") {
    // t1: track 1 (0.4 m from A) keeps A although track 2 is nearer (0.05 m): no switch, track 2 is a FP.
    const auto kept = evaluate_clear_mot({track(0, 1, 0, 0), track(1, 1, 0.4, 0), track(1, 2, 0.05, 0)},
                                         {person(0, 5, 0, 0), person(1, 5, 0, 0)});
    CHECK(kept.id_switches == 0);
    CHECK(kept.false_positives == 1);
    CHECK(*kept.motp == Approx(0.2));
    // A(0, 0), B(0.6, 0), tracks at 0.3 and 0.95: A-1, B-2 (both matched) although B-1 is nearer than B-2.
    const auto both =
        evaluate_clear_mot({track(0, 1, 0.3, 0), track(0, 2, 0.95, 0)}, {person(0, 1, 0, 0), person(0, 2, 0.6, 0)});
    CHECK(both.matches == 2);
    CHECK(*both.motp == Approx(0.325));
    // Beyond the match distance a track is no match: one miss and one false positive.
    ClearMotParams p;
    p.match_distance = 0.25;
    const auto far = evaluate_clear_mot({track(0, 1, 0.3, 0)}, {person(0, 1, 0, 0)}, p);
    CHECK(far.misses == 1);
    CHECK(far.false_positives == 1);
    CHECK(far.mota == -1.0);
    CHECK_FALSE(far.motp);
}

TEST_CASE("CLEAR MOT: stamps, tolerance and bad input") {
    const std::vector<TruthRow> truth = {person(1.0, 1, 0, 0)};
    CHECK(evaluate_clear_mot({track(1.0004, 1, 0, 0)}, truth).matches == 1);
    ClearMotParams exact;
    exact.stamp_tolerance = 0.0;
    CHECK(evaluate_clear_mot({track(1.0004, 1, 0, 0)}, truth, exact).misses == 1);
    // The nearest track stamp within the tolerance wins.
    const auto nearest = evaluate_clear_mot({track(0.9995, 1, 9, 9), track(1.0001, 2, 0, 0)}, truth);
    CHECK(nearest.matches == 1);
    CHECK(nearest.false_positives == 0);
    CHECK_THROWS_WITH(evaluate_clear_mot({}, {}), Catch::Contains("undefined"));
    ClearMotParams bad;
    bad.match_distance = 0.0;
    CHECK_THROWS_WITH(evaluate_clear_mot({}, truth, bad), Catch::Contains("match_distance = 0"));
    CHECK_THROWS_WITH(evaluate_clear_mot({}, {person(0, 1, 0, 0), person(0, 1, 1, 0)}), Catch::Contains("person_id"));
    CHECK_THROWS_WITH(evaluate_clear_mot({track(0, 3, 0, 0), track(0, 3, 1, 0)}, {person(0, 1, 0, 0)}),
                      Catch::Contains("track_id"));
}

TEST_CASE("tracks, truth and odometry CSV round trip") {
    std::stringstream io;
    {
        TrackingCsvWriter w(TrackingCsvWriter::Kind::tracks, io, "mem");
        w.write(TrackRow{1.25, 3, {0.5, -1.25}, {0.1, -0.2}, 0.75});
        w.write(TrackRow{1.5, 4, {2.0, 0.0}, {0.0, 0.0}, 1.0});
        CHECK_THROWS_WITH(w.write(TruthRow{1.0, 1, {0.0, 0.0}}), Catch::Contains("this writer writes"));
        CHECK_THROWS_WITH(w.write(TrackRow{1.0, 1, {0.0, 0.0}, {0.0, 0.0}, 1.5}), Catch::Contains("confidence"));
        CHECK_THROWS_WITH(w.write(TrackRow{NAN, 1, {0.0, 0.0}, {0.0, 0.0}, 0.5}), Catch::Contains("finite"));
        CHECK(w.rows() == 2);
    }
    CHECK(io.str().rfind(
              "stamp,track_id,x,y,vx,vy,confidence\n1.250000000,3,0.500000,-1.250000,0.100000,-0.200000,0.750000\n",
              0) == 0);
    const auto tracks = read_tracks_csv(io, "mem");
    REQUIRE(tracks.size() == 2);
    CHECK(tracks[0].track_id == 3);
    CHECK(tracks[0].position.y() == -1.25);
    CHECK(tracks[0].velocity.x() == 0.1);
    CHECK(tracks[1].confidence == 1.0);

    std::stringstream truth_io, odom_io;
    TrackingCsvWriter(TrackingCsvWriter::Kind::truth, truth_io, "t").write(TruthRow{2.0, 8, {1.0, 2.0}});
    CHECK(read_truth_csv(truth_io, "t").at(0).person_id == 8);
    {
        TrackingCsvWriter w(TrackingCsvWriter::Kind::odometry, odom_io, "o");
        w.write(OdometrySample{0.0, core::Pose2(1.0, 2.0, 0.5)});
        w.write(OdometrySample{0.1, core::Pose2(1.5, 2.0, -3.0)});
    }
    const auto odom = read_odometry_csv(odom_io, "o");
    REQUIRE(odom.size() == 2);
    CHECK(odom[1].pose.yaw == -3.0);
}

TEST_CASE("tracks, truth and odometry CSV errors name the line and the column") {
    auto tracks_error = [](const std::string& text) {
        std::istringstream in(text);
        try {
            read_tracks_csv(in, "t.csv");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string h = "stamp,track_id,x,y,vx,vy,confidence\n";
    CHECK_THAT(tracks_error(""), Catch::Contains("t.csv: empty file"));
    CHECK_THAT(tracks_error("stamp,id,x,y\n"), Catch::Contains("t.csv:1: header"));
    CHECK_THAT(tracks_error(h + "1,2,3\n"), Catch::Contains("t.csv:2: columns = 3"));
    CHECK_THAT(tracks_error(h + "1,2,x,0,0,0,1\n"), Catch::Contains("t.csv:2: x = 'x'"));
    CHECK_THAT(tracks_error(h + "1,2,nan,0,0,0,1\n"), Catch::Contains("not a finite number"));
    CHECK_THAT(tracks_error(h + "1,-2,0,0,0,0,1\n"), Catch::Contains("track_id = -2"));
    CHECK_THAT(tracks_error(h + "1,2.5,0,0,0,0,1\n"), Catch::Contains("track_id = 2.5"));
    CHECK_THAT(tracks_error(h + "1,2,0,0,0,0,1.5\n"), Catch::Contains("confidence = 1.5"));
    CHECK_THAT(tracks_error(h + "1,2,0,0,0,0,1\n\n1,2,1,1,0,0,1\n"), Catch::Contains("t.csv:4: track_id = 2"));
    CHECK(tracks_error(h + "1,2,0,0,0,0,1\r\n").empty());
    std::istringstream odom("stamp,x,y,yaw\n1,0,0,0\n1,1,0,0\n");
    CHECK_THROWS_WITH(read_odometry_csv(odom, "o.csv"),
                      Catch::Contains("o.csv:3: stamp = 1") && Catch::Contains("increase"));
    std::istringstream truth("stamp,person_id,x,y\n0,1,0,0\n0,1,1,1\n");
    CHECK_THROWS_WITH(read_truth_csv(truth, "g.csv"), Catch::Contains("g.csv:3: person_id = 1"));
    CHECK_THROWS_WITH(read_truth_csv("/nonexistent/truth.csv"), Catch::Contains("cannot open"));
}
