#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "emonav/metrics/social_indices.hpp"

namespace m = emonav::metrics;
using emonav::core::Vec2;

namespace {
m::HumanState human(double x, double y, double dc, double vx = 0.0, double vy = 0.0) {
    m::HumanState h;
    h.position = Vec2(x, y);
    h.velocity = Vec2(vx, vy);
    h.personal_distance = dc;
    return h;
}
}  // namespace

TEST_CASE("SII equals the comfort threshold at 0.9915 d_c and the safety threshold at 0.5551 d_c") {
    for (double dc : {0.5, 1.0, 1.2, 1.5}) {
        CHECK(m::sii_gaussian(0.9915 * dc, dc) == Approx(0.14).margin(1e-3));
        CHECK(m::sii_gaussian(0.5551 * dc, dc) == Approx(0.54).margin(1e-3));
        CHECK(m::sii_threshold_distance(0.14, dc) == Approx(0.9915 * dc).epsilon(1e-4));
        CHECK(m::sii_threshold_distance(0.54, dc) == Approx(0.5551 * dc).epsilon(1e-4));
    }
}

TEST_CASE("SII matches the reference table for d_c 1.2") {
    const double d[] = {0.45, 0.6, 1.0, 1.2, 1.5, 2.0};
    const double expected[] = {0.755, 0.607, 0.249, 0.135, 0.044, 0.004};
    for (int i = 0; i < 6; ++i) CHECK(m::sii_gaussian(d[i], 1.2) == Approx(expected[i]).margin(6e-4));
}

TEST_CASE("SII of a person exactly at the robot is one") {
    const std::vector<m::HumanState> people{human(1.0, 2.0, 0.5)};
    CHECK(m::sii_true(Vec2(1.0, 2.0), people) == 1.0);
    CHECK(m::sii_fixed(Vec2(1.0, 2.0), people, 1.2) == 1.0);
    CHECK(m::sii_gaussian(0.0, 1e-9) == 1.0);
}

TEST_CASE("SII true and fixed variants take the max over people with their own d_c") {
    const std::vector<m::HumanState> people{human(1.0, 0.0, 0.5), human(0.0, 1.5, 1.5)};
    const double happy = std::exp(-2.0 * 1.0 / 0.25);
    const double angry = std::exp(-2.0 * 2.25 / 2.25);
    CHECK(m::sii_true(Vec2::Zero(), people) == Approx(std::max(happy, angry)));
    CHECK(m::sii_fixed(Vec2::Zero(), people, 1.2) == Approx(std::exp(-2.0 / 1.44)));
    CHECK(m::sii_true(Vec2::Zero(), std::vector<m::HumanState>{}) == 0.0);
    const double via = m::sii_with(Vec2::Zero(), people, [](const m::HumanState& h) { return h.personal_distance; });
    CHECK(via == m::sii_true(Vec2::Zero(), people));
}

TEST_CASE("SII rejects NaN and bad distances") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(m::sii_gaussian(nan, 1.0), emonav::Error);
    CHECK_THROWS_AS(m::sii_gaussian(1.0, 0.0), emonav::Error);
    CHECK_THROWS_AS(m::sii_gaussian(-1.0, 1.0), emonav::Error);
    std::vector<m::HumanState> people{human(nan, 0.0, 1.0)};
    CHECK_THROWS_AS(m::sii_true(Vec2::Zero(), people), emonav::Error);
    people[0] = human(0.0, 0.0, nan);
    CHECK_THROWS_AS(m::sii_true(Vec2::Zero(), people), emonav::Error);
    CHECK_THROWS_AS(m::sii_true(Vec2(nan, 0.0), std::vector<m::HumanState>{}), emonav::Error);
    CHECK_THROWS_AS(m::sii_fixed(Vec2::Zero(), std::vector<m::HumanState>{}, -1.0), emonav::Error);
    m::SiiParams p;
    p.comfort_threshold = 0.6;
    CHECK_THROWS_AS(p.validate(), emonav::Error);
    CHECK_NOTHROW(m::SiiParams{}.validate());
}

TEST_CASE("Taubin fit recovers circles from noisy points") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        const Vec2 c(3.0 * u(rng), 3.0 * u(rng));
        const double r = 0.3 + std::abs(u(rng));
        std::vector<Vec2> pts;
        const int n = 3 + trial % 6;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * i / n + 0.1 * u(rng);
            pts.emplace_back(c + r * Vec2(std::cos(a), std::sin(a)));
        }
        const m::CircleFit fit = m::fit_circle_taubin(pts);
        CHECK((fit.centre - c).norm() < 1e-9);
        CHECK(fit.radius == Approx(r).epsilon(1e-9));
    }
}

TEST_CASE("Taubin fit special cases for one two and collinear members") {
    const m::CircleFit two = m::fit_circle_taubin(std::vector<Vec2>{Vec2(0, 0), Vec2(2, 0)});
    CHECK(two.centre.isApprox(Vec2(1, 0)));
    CHECK(two.radius == Approx(1.0));
    const m::CircleFit line = m::fit_circle_taubin(std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)});
    CHECK(line.centre.isApprox(Vec2(1, 0)));
    CHECK(line.radius == Approx(1.0));
    CHECK(m::fit_circle_taubin(std::vector<Vec2>{Vec2(4, 5)}).radius == 0.0);
    CHECK_THROWS_AS(m::fit_circle_taubin(std::vector<Vec2>{}), emonav::Error);
}

TEST_CASE("SGI of a pair uses the midpoint and half distance") {
    const std::vector<std::vector<Vec2>> groups{{Vec2(0, 0), Vec2(2, 0)}};
    // centre (1, 0), radius 1, sigma 0.5; robot at (1, 1): h = 1.
    CHECK(m::sgi(Vec2(1, 1), groups) == Approx(std::exp(-1.0 / (2.0 * 0.25))));
    CHECK(m::sgi(Vec2(1, 0), groups) == Approx(1.0));
    CHECK(m::sgi(Vec2(1, 0), {}) == 0.0);
    const std::vector<std::vector<Vec2>> single{{Vec2(0, 0)}};
    CHECK_THROWS_AS(m::sgi(Vec2(1, 0), single), emonav::Error);
}

TEST_CASE("RMI follows the approach speeds") {
    // Person 2 m ahead, robot approaching at 0.5 m/s, person approaching at 1 m/s.
    std::vector<m::HumanState> people{human(2.0, 0.0, 1.0, -1.0, 0.0)};
    CHECK(m::rmi(Vec2::Zero(), Vec2(0.5, 0.0), people) == Approx((2.0 + 0.5 + 1.0) / 2.0));
    // Moving apart sideways: no approach component.
    people[0].velocity = Vec2(0.0, 1.0);
    CHECK(m::rmi(Vec2::Zero(), Vec2(0.0, 0.3), people) == Approx(1.0));
    // A person at the robot: finite, floored distance.
    people[0].position = Vec2::Zero();
    CHECK(m::rmi(Vec2::Zero(), Vec2(0.5, 0.0), people) == Approx(2.0 / 0.1));
    CHECK(m::rmi(Vec2::Zero(), Vec2::Zero(), std::vector<m::HumanState>{}) == 0.0);
    CHECK_THROWS_AS(m::rmi(Vec2::Zero(), Vec2(NAN, 0.0), people), emonav::Error);
}
