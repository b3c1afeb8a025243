#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "emonav/metrics/episode.hpp"

namespace m = emonav::metrics;
using emonav::core::Pose2;
using emonav::core::Vec2;
using emonav::proxemics::Emotion;

namespace {
m::HumanState person(int id, double x, double y, double dc, Emotion e = Emotion::neutral) {
    m::HumanState h;
    h.id = id;
    h.position = Vec2(x, y);
    h.personal_distance = dc;
    h.emotion = e;
    return h;
}
}  // namespace

TEST_CASE("Path length of a known polyline and goal timing") {
    m::EpisodeParams p;
    p.has_goal = true;
    p.goal = Vec2(3.0, 4.0);
    m::EpisodeRecorder rec(p);
    const std::vector<Vec2> pts{{0, 0}, {1.5, 0}, {3, 0}, {3, 2}, {3, 4}};
    double t = 0.0;
    for (const Vec2& q : pts) {
        rec.record(t, Pose2(q, 0.0), std::vector<m::HumanState>{});
        t += 0.5;
    }
    const m::EpisodeMetrics e = rec.metrics();
    CHECK(e.path_length_m == Approx(7.0));
    CHECK(e.steps == 5);
    CHECK(e.duration_s == Approx(2.0));
    CHECK(e.reached_goal);
    CHECK(e.time_to_goal_s == Approx(2.0));
    CHECK(e.final_goal_distance_m == Approx(0.0).margin(1e-12));
    CHECK(e.mean_speed == Approx(3.5));
    CHECK(e.max_speed == Approx(4.0));
    CHECK(std::isinf(e.min_center_distance_m));
    CHECK_FALSE(e.psych_violation);
    CHECK_FALSE(e.phys_violation);
}

TEST_CASE("Jerk and acceleration of a cubic trajectory are exact") {
    m::EpisodeRecorder rec;
    const double c = 0.1, h = 0.05;
    const int n = 41;
    for (int i = 0; i < n; ++i) {
        const double t = i * h;
        rec.record(t, Pose2(c * t * t * t, 0.0, 0.0), std::vector<m::HumanState>{});
    }
    const m::EpisodeMetrics e = rec.metrics();
    CHECK(e.max_jerk == Approx(6.0 * c).epsilon(1e-6));
    CHECK(e.mean_jerk == Approx(6.0 * c).epsilon(1e-6));
    // The acceleration estimate at the last triple is centred on t_{n-2}.
    CHECK(e.max_acceleration == Approx(6.0 * c * (n - 2) * h).epsilon(1e-6));
    CHECK(e.path_length_m == Approx(c * 8.0));
}

TEST_CASE("Acceleration of a quadratic with uneven steps is exact") {
    m::EpisodeRecorder rec;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.02, 0.2);
    double t = 0.0;
    for (int i = 0; i < 60; ++i) {
        rec.record(t, Pose2(0.0, t * t, 0.0), std::vector<m::HumanState>{});
        t += u(rng);
    }
    const m::EpisodeMetrics e = rec.metrics();
    CHECK(e.max_acceleration == Approx(2.0).epsilon(1e-6));
    CHECK(e.mean_acceleration == Approx(2.0).epsilon(1e-6));
    CHECK(e.max_jerk == Approx(0.0).margin(1e-6));
}

TEST_CASE("Zone intrusions on a scripted pass between an angry and a happy person") {
    m::EpisodeParams p;
    m::EpisodeRecorder rec(p);
    const std::vector<m::HumanState> people{person(1, 0.0, 0.8, 1.5, Emotion::angry),
                                            person(2, 0.0, -0.8, 0.5, Emotion::happy)};
    // There (x from -5 to 5) and back, 0.1 m per 0.1 s.
    std::vector<double> xs;
    for (int i = 0; i <= 100; ++i) xs.push_back(-5.0 + 0.1 * i);
    for (int i = 99; i >= 0; --i) xs.push_back(-5.0 + 0.1 * i);
    // Brute-force reference: sample-and-hold time within radius R of the angry person.
    auto reference_time = [&](double r) {
        double total = 0.0;
        for (std::size_t k = 0; k + 1 < xs.size(); ++k)
            if (std::hypot(xs[k], 0.8) < r) total += 0.1;
        return total;
    };
    for (std::size_t k = 0; k < xs.size(); ++k) rec.record(0.1 * k, Pose2(xs[k], 0.0, 0.0), people);
    const m::EpisodeMetrics e = rec.metrics();
    REQUIRE(e.people.size() == 2);
    const m::PersonMetrics& angry = e.people[0];
    const m::PersonMetrics& happy = e.people[1];
    CHECK(angry.intimate.entries == 0);
    CHECK(angry.personal.entries == 2);
    CHECK(angry.social.entries == 2);
    CHECK(angry.true_zone.entries == 2);
    CHECK(happy.true_zone.entries == 0);  // d_c 0.5 < 0.8
    CHECK(angry.personal.time_s == Approx(reference_time(1.2)));
    CHECK(angry.true_zone.time_s == Approx(reference_time(1.5)));
    CHECK(angry.social.time_s == Approx(reference_time(3.6)));
    // Analytic: two crossings of a chord of half-length sqrt(R^2 - 0.64), within a step each side.
    CHECK(angry.personal.time_s == Approx(4.0 * std::sqrt(1.44 - 0.64)).margin(0.4));
    CHECK(e.personal.entries == 4);  // two passes through both people's personal zones (d = 0.8 < 1.2)
    CHECK(e.true_zone.entries == 2);
    CHECK(e.min_center_distance_m == Approx(0.8));
    CHECK(e.min_surface_distance_m == Approx(0.8 - 0.30 - 0.25).margin(1e-4));  // robot 0.30, adult body 0.25
    CHECK(e.collisions == 0);
    CHECK(e.max_sii_true == Approx(std::exp(-2.0 * 0.64 / 2.25)));
    CHECK(e.max_sii_fixed == Approx(std::exp(-2.0 * 0.64 / 1.44)));
    CHECK(e.time_above_comfort_true_s == Approx(reference_time(0.5 * 1.5 * std::sqrt(-2.0 * std::log(0.14)))));
    CHECK(e.psych_violation);
    CHECK(e.phys_violation);  // SII_true 0.566 > 0.54 although the bodies never touch
    CHECK(rec.sii_series().size() == xs.size());
}

TEST_CASE("Happy pass stays comfortable and collisions count rising edges") {
    m::EpisodeRecorder rec;
    const std::vector<m::HumanState> happy{person(7, 0.0, 1.0, 0.5, Emotion::happy)};
    for (int i = 0; i <= 40; ++i) rec.record(0.1 * i, Pose2(-2.0 + 0.1 * i, 0.0, 0.0), happy);
    m::EpisodeMetrics e = rec.metrics();
    CHECK_FALSE(e.psych_violation);
    CHECK_FALSE(e.phys_violation);
    CHECK(e.personal.entries == 1);
    CHECK(e.max_sii_true == Approx(std::exp(-2.0 / 0.25)));

    m::EpisodeRecorder crash;
    const std::vector<m::HumanState> obstacle{person(1, 0.0, 0.0, 1.0)};
    for (int i = 0; i <= 40; ++i) crash.record(0.1 * i, Pose2(-2.0 + 0.1 * i, 0.0, 0.0), obstacle);
    e = crash.metrics();
    CHECK(e.collisions == 1);
    CHECK(e.min_surface_distance_m < 0.0);
    CHECK(e.time_in_collision_s == Approx(1.1).margin(0.11));  // |x| < 0.6, 11 or 12 samples
    CHECK(e.phys_violation);
    CHECK(e.max_sii_true == Approx(1.0));
}

TEST_CASE("Time not moving and heading change") {
    m::EpisodeRecorder rec;
    rec.record(0.0, Pose2(0, 0, 0), std::vector<m::HumanState>{});
    rec.record(1.0, Pose2(0, 0, 0), std::vector<m::HumanState>{});
    rec.record(2.0, Pose2(0.001, 0, 0), std::vector<m::HumanState>{});  // 1 mm/s: still
    rec.record(3.0, Pose2(1.0, 0, 0), std::vector<m::HumanState>{});
    rec.record(4.0, Pose2(1.0, 0, 0.5), std::vector<m::HumanState>{});  // turning on the spot: moving
    const m::EpisodeMetrics e = rec.metrics();
    CHECK(e.time_not_moving_s == Approx(2.0));
    CHECK(e.heading_change_rad == Approx(0.5));
}

TEST_CASE("Path irregularity is the mean heading error to the goal") {
    m::EpisodeParams p;
    p.has_goal = true;
    p.goal = Vec2(10.0, 0.0);
    m::EpisodeRecorder rec(p);
    rec.record(0.0, Pose2(0, 0, 0.0), std::vector<m::HumanState>{});
    rec.record(1.0, Pose2(1, 0, 0.4), std::vector<m::HumanState>{});
    CHECK(rec.metrics().path_irregularity_rad == Approx(0.2));
    CHECK(std::isnan(m::EpisodeRecorder().metrics().path_irregularity_rad));
}

TEST_CASE("Bad steps throw and leave the recorder unchanged") {
    m::EpisodeRecorder rec;
    const std::vector<m::HumanState> one{person(1, 2.0, 0.0, 1.0)};
    rec.record(0.0, Pose2(0, 0, 0), one);
    rec.record(0.1, Pose2(0.1, 0, 0), one);
    const m::EpisodeMetrics before = rec.metrics();
    CHECK_THROWS_AS(rec.record(0.1, Pose2(0.2, 0, 0), one), emonav::Error);
    CHECK_THROWS_AS(rec.record(NAN, Pose2(0.2, 0, 0), one), emonav::Error);
    CHECK_THROWS_AS(rec.record(0.2, Pose2(NAN, 0, 0), one), emonav::Error);
    CHECK_THROWS_AS(rec.record(0.2, Pose2(0.2, 0, 0), std::vector<m::HumanState>{one[0], one[0]}), emonav::Error);
    m::HumanState bad = one[0];
    bad.position.x() = NAN;
    CHECK_THROWS_AS(rec.record(0.2, Pose2(0.2, 0, 0), std::vector<m::HumanState>{bad}), emonav::Error);
    bad = one[0];
    bad.personal_distance = 0.0;
    CHECK_THROWS_AS(rec.record(0.2, Pose2(0.2, 0, 0), std::vector<m::HumanState>{bad}), emonav::Error);
    const m::EpisodeMetrics after = rec.metrics();
    CHECK(rec.steps() == 2);
    CHECK(after.path_length_m == before.path_length_m);
    CHECK(after.min_center_distance_m == before.min_center_distance_m);
    m::EpisodeParams p;
    p.personal_radius = 0.3;
    CHECK_THROWS_AS(m::EpisodeRecorder(p), emonav::Error);
}

TEST_CASE("Person overload uses the emotion table") {
    m::EpisodeRecorder rec;
    emonav::proxemics::Person angry;
    angry.id = 3;
    angry.position = Vec2(1.0, 0.0);
    angry.emotion = Emotion::angry;
    const m::StepMetrics s = rec.record(0.0, Pose2(0, 0, 0), std::vector<emonav::proxemics::Person>{angry});
    CHECK(s.sii_true == Approx(std::exp(-2.0 / 2.25)));
    CHECK(s.sii_fixed == Approx(std::exp(-2.0 / 1.44)));
    CHECK(s.min_surface_distance == Approx(1.0 - 0.30 - 0.25).margin(1e-4));  // an adult's body, BodyRadiusTable
    CHECK(rec.metrics().people.at(0).personal_distance == 1.5);
}
