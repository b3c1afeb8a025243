// Simulated leg recordings: clothing, posts and mixed pixels in the laser; the domain-randomised scenes;
// the recording files; and the tracker on a simulated recording with ground-truth people, scored by
// CLEAR MOT.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "emonav/perception/clear_mot.hpp"
#include "emonav/perception/default_model.hpp"
#include "emonav/perception/track_recording.hpp"
#include "emonav/sim.hpp"
#include "emonav_harness/leg_scene.hpp"
#include "emonav_harness/scan_recording.hpp"
#include "test_paths.hpp"

using namespace emonav;
using core::Vec2;

namespace {

sim::Scenario room_with(const std::vector<sim::PersonSpec>& people) {
    sim::Scenario s;
    s.name = "room";
    s.bounds_min = Vec2(0, 0);
    s.bounds_max = Vec2(10, 6);
    s.robot_start = core::Pose2(2.0, 3.0, 0.0);
    s.goal = core::Pose2(8.0, 3.0, 0.0);
    s.laser.noise_std = 0.0;
    s.people = people;
    return s;
}

sim::PersonSpec standing_at(int id, Vec2 at, sim::Clothing clothing) {
    sim::PersonSpec p;
    p.id = id;
    p.start = core::Pose2(at, 0.0);  // facing +x: the legs side by side across the robot's beams
    p.body.clothing = clothing;
    return p;
}

/// The leg-labelled beams of one scan: their count and the angular span (first to last) [rad].
struct LegBeams {
    int count = 0;
    double span = 0.0;
    double min_range = INFINITY, max_range = 0.0;
};

LegBeams leg_beams(const sim::Scenario& s) {
    sim::World w(s);
    core::LaserScan scan;
    sim::BeamLabels labels;
    w.laser_scan(scan, &labels);
    LegBeams out;
    int first = -1, last = -1;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (labels[i] != 1) continue;
        ++out.count;
        if (first < 0) first = static_cast<int>(i);
        last = static_cast<int>(i);
        out.min_range = std::min(out.min_range, static_cast<double>(scan.ranges[i]));
        out.max_range = std::max(out.max_range, static_cast<double>(scan.ranges[i]));
    }
    out.span = first < 0 ? 0.0 : (last - first) * scan.angle_increment;
    return out;
}

}  // namespace

TEST_CASE("clothing: a skirt is one wide outline, a coat bridges the legs, all labelled legs") {
    const auto bare = leg_beams(room_with({standing_at(1, {5.0, 3.0}, sim::Clothing::none)}));
    const auto skirt = leg_beams(room_with({standing_at(1, {5.0, 3.0}, sim::Clothing::skirt)}));
    const auto coat = leg_beams(room_with({standing_at(1, {5.0, 3.0}, sim::Clothing::coat)}));
    // Bare legs at 3 m: two circles of r 0.06 with a 0.13 m gap between them.
    CHECK(bare.count > 6);
    // Skirt: a circle of radius 0.25 / 2 + 0.06 + 0.03 = 0.215 m about the legs' midpoint.
    const double skirt_half = std::asin(0.215 / 3.0);
    CHECK(skirt.span == Approx(2.0 * skirt_half).margin(0.01));
    CHECK(skirt.min_range == Approx(3.0 - 0.215).margin(0.005));
    // Coat: the hull of the legs: as wide as both legs, no gap (more beams than the bare legs).
    CHECK(coat.span == Approx(bare.span).margin(0.01));
    CHECK(coat.count > bare.count);
    CHECK(sim::parse_clothing("coat") == sim::Clothing::coat);
    CHECK_THROWS_WITH(sim::parse_clothing("cape", "p.yaml"), Catch::Contains("p.yaml: clothing = 'cape'"));
}

TEST_CASE("mixed pixels: ranges between a leg and the wall behind it, labelled as the nearer surface") {
    sim::Scenario s = room_with({standing_at(1, {5.0, 3.0}, sim::Clothing::none)});
    const auto exact = leg_beams(s);
    CHECK(exact.max_range < 3.0);
    s.laser.mixed_pixels = 1.0;
    sim::World w(s);
    core::LaserScan scan;
    sim::BeamLabels labels;
    w.laser_scan(scan, &labels);
    int between = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double r = scan.ranges[i];
        if (!(r > 3.0 && r < 7.9)) continue;  // neither the leg (~2.95 m) nor the wall (8 m) ahead
        if (std::abs(scan.angle(i)) > 0.2) continue;
        ++between;
        const double mid = 0.5 * (2.95 + 8.0);  // nearer the leg or the wall (the leg's face is at 2.94-3.0 m)
        if (std::abs(r - mid) > 0.1) CHECK(labels[i] == (r < mid ? 1 : 0));
    }
    CHECK(between >= 2);  // every edge of the two legs gets one
    s.laser.mixed_pixels = 1.5;
    CHECK_THROWS_WITH(s.laser.validate(), Catch::Contains("mixed_pixels = 1.5"));
}

TEST_CASE("posts are round, solid and not legs; scenario YAML reads clothing, posts and mixed pixels") {
    const auto s = sim::parse_scenario(R"(
name: t
world: {bounds: [0, 0, 6, 6], furniture: [{type: post, center: [4, 3], leg_radius: 0.2}]}
robot: {start: [1, 3, 0], goal: [5, 5]}
laser: {mixed_pixels: 0.25, noise_std: 0}
people: [{id: 1, start: [2.5, 1], clothing: skirt}]
)",
                                       "p.yaml");
    REQUIRE(s.furniture.size() == 1);
    CHECK(s.furniture[0].kind == sim::Furniture::Kind::post);
    CHECK(s.furniture[0].size.x() == Approx(0.4));
    CHECK(s.laser.mixed_pixels == 0.25);
    CHECK(s.people[0].body.clothing == sim::Clothing::skirt);
    sim::World w(s);
    core::LaserScan scan;
    sim::BeamLabels labels;
    w.laser_scan(scan, &labels);
    const std::size_t ahead = static_cast<std::size_t>(std::lround(-scan.angle_min / scan.angle_increment));
    CHECK(scan.ranges[ahead] == Approx(2.8).margin(1e-3));  // 3 m to the centre, radius 0.2
    CHECK(labels[ahead] == 0);
    auto error_of = [](const std::string& text) {
        try {
            sim::parse_scenario(text, "bad.yaml");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string head = "name: t\nrobot: {start: [1, 3, 0], goal: [5, 5]}\n";
    CHECK_THAT(error_of(head + "world: {bounds: [0, 0, 6, 6], furniture: [{type: post, center: [4, 3]}]}\n"),
               Catch::Contains("leg_radius") && Catch::Contains("required"));
    CHECK_THAT(
        error_of(head + "world: {bounds: [0, 0, 6, 6], furniture: [{type: post, center: [4, 3], leg_radius: 0.1, "
                        "size: [1, 1]}]}\n"),
        Catch::Contains("size"));
    CHECK_THAT(error_of(head + "world: {bounds: [0, 0, 6, 6]}\npeople: [{id: 1, start: [2, 2], clothing: kilt}]\n"),
               Catch::Contains("clothing = 'kilt'"));
    CHECK_THAT(error_of(head + "world: {bounds: [0, 0, 6, 6]}\nlaser: {mixed_pixels: 2}\n"),
               Catch::Contains("laser.mixed_pixels"));
}

TEST_CASE("domain-randomised leg scenes: deterministic, valid, and varied") {
    sim::LegSceneParams p;
    std::set<int> beams;
    double finest = 10.0, coarsest = 0.0;
    int skirts = 0, coats = 0, posts = 0, standing_sensors = 0, with_people = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const auto scene = sim::random_leg_scene(seed, p);
        const auto again = sim::random_leg_scene(seed, p);
        CHECK(scene.scenario.laser.beams == again.scenario.laser.beams);
        CHECK(scene.scenario.people.size() == again.scenario.people.size());
        CHECK(scene.robot_speed == again.robot_speed);
        CHECK_NOTHROW(scene.scenario.validate());
        const double res = core::rad_to_deg(scene.scenario.laser.angle_increment());
        CHECK(res >= p.min_resolution_deg - 1e-6);
        CHECK(res <= p.max_resolution_deg + 0.02);
        finest = std::min(finest, res);
        coarsest = std::max(coarsest, res);
        beams.insert(scene.scenario.laser.beams);
        for (const auto& person : scene.scenario.people) {
            skirts += person.body.clothing == sim::Clothing::skirt;
            coats += person.body.clothing == sim::Clothing::coat;
            CHECK(person.body.leg_radius >= p.min_leg_radius);
            CHECK(person.body.leg_radius <= p.max_leg_radius);
        }
        for (const auto& f : scene.scenario.furniture) posts += f.kind == sim::Furniture::Kind::post;
        standing_sensors += scene.robot_speed == 0.0;
        with_people += !scene.scenario.people.empty();
    }
    CHECK(finest < 0.4);
    CHECK(coarsest > 0.85);
    CHECK(beams.size() > 30);
    CHECK(skirts > 0);
    CHECK(coats > 0);
    CHECK(posts > 20);
    CHECK(standing_sensors > 3);
    CHECK(standing_sensors < 30);
    CHECK(with_people == 40);
    // A scene records, with legs among its labels.
    const auto scene = sim::random_leg_scene(7, p);
    long legs = 0;
    const long scans = sim::record_labelled_scans(
        scene.scenario,
        [&](const sim::ScanRecord& r) { legs += std::count(r.labels.begin(), r.labels.end(), std::int8_t{1}); },
        scene.robot_speed);
    CHECK(scans > 5);
    CHECK(legs > 0);
    p.max_resolution_deg = 0.1;
    CHECK_THROWS_WITH(sim::random_leg_scene(1, p), Catch::Contains("max_resolution_deg = 0.1"));
}

TEST_CASE("a simulated recording: files read back, and the tracker scores well against its truth") {
    // Two people walking across the room in opposite directions, the sensor driving forward.
    sim::Scenario s = room_with({});
    s.duration = 8.0;
    s.laser.noise_std = 0.01;
    for (int k = 0; k < 2; ++k) {
        sim::PersonSpec p;
        p.id = 10 + k;
        p.behaviour = sim::Behaviour::waypoints;
        p.start = core::Pose2(k == 0 ? Vec2(4.0, 1.0) : Vec2(6.0, 5.0), k == 0 ? core::kPi / 2 : -core::kPi / 2);
        p.waypoints = {k == 0 ? Vec2(4.0, 5.0) : Vec2(6.0, 1.0)};
        p.speed = 0.8;
        s.people.push_back(p);
    }
    const auto dir = test::binary_dir() / "test_scratch" / "sim_recording";
    std::filesystem::create_directories(dir);
    const std::string scans_path = (dir / "scans.csv").string(), truth_path = (dir / "truth.csv").string(),
                      odom_path = (dir / "odom.csv").string();
    {
        sim::RecordingWriter writer(scans_path, truth_path, odom_path);
        long long id = 0;
        sim::record_labelled_scans(
            s, [&](const sim::ScanRecord& r) { writer.write("emonav_sim", "walkers", "/scan", id++, r); }, 0.3);
        writer.flush();
    }
    const auto scans = perception::read_scans_csv(scans_path);
    const auto truth = perception::read_truth_csv(truth_path);
    const auto odom = perception::read_odometry_csv(odom_path);
    REQUIRE(scans.size() > 50);
    CHECK(odom.size() == scans.size());
    CHECK(truth.size() > scans.size());  // both people are visible most of the time
    for (const auto& t : truth) CHECK((t.person_id == 10 || t.person_id == 11));

    perception::LegDetector detector(perception::RandomForest::load(
        (test::source_dir() / "models/legs_default.forest").string(), perception::kLegFeatureCount));
    perception::PeopleTrackerParams tp;
    tp.min_leg_probability = detector.threshold();
    perception::PeopleTracker tracker(tp);
    const perception::OdometryInterpolator interpolator(odom);
    perception::LabelledScanSource source(scans, &interpolator);
    std::vector<perception::TrackRow> tracks;
    perception::track_recording(source, detector, tracker, [&](const perception::TrackRow& r) { tracks.push_back(r); });
    const auto mot = perception::evaluate_clear_mot(tracks, truth);
    INFO("mota " << mot.mota << " motp " << mot.motp.value_or(-1) << " misses " << mot.misses << " fp "
                 << mot.false_positives << " idsw " << mot.id_switches);
    CHECK(mot.mota > 0.6);
    CHECK(mot.id_switches <= 1);
    REQUIRE(mot.motp);
    CHECK(*mot.motp < 0.2);
}
