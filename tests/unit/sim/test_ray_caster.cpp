// The shape-major ray caster against a brute-force beam x shape reference, and analytic hits.
#include <catch2/catch.hpp>

#include <random>

#include "emonav/sim/detail/ray_caster.hpp"

using emonav::core::Vec2;
using namespace emonav::sim::detail;

TEST_CASE("ray hits a segment and a circle at the analytic distance") {
    CHECK(ray_segment(Vec2(0, 0), Vec2(1, 0), Vec2(2, -1), Vec2(2, 1)) == Approx(2.0));
    CHECK(std::isinf(ray_segment(Vec2(0, 0), Vec2(-1, 0), Vec2(2, -1), Vec2(2, 1))));
    CHECK(ray_circle(Vec2(0, 0), Vec2(1, 0), Vec2(3, 0), 0.5) == Approx(2.5));
    CHECK(std::isinf(ray_circle(Vec2(0, 0), Vec2(0, 1), Vec2(3, 0), 0.5)));
    CHECK(std::isinf(ray_circle(Vec2(3, 0), Vec2(1, 0), Vec2(3, 0), 0.5)));  // inside
}

TEST_CASE("shape-major casting equals brute force on random scenes") {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-6.0, 6.0), ur(0.02, 0.4), ua(-3.2, 3.2);
    for (int trial = 0; trial < 60; ++trial) {
        std::vector<Segment> segs;
        std::vector<Circle> circles;
        for (int i = 0; i < 12; ++i) segs.push_back({Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng)), HitKind::wall});
        for (int i = 0; i < 12; ++i)
            circles.push_back({Vec2(u(rng), u(rng)), ur(rng), i % 2 ? HitKind::leg : HitKind::furniture});
        const Vec2 origin(0.3 * u(rng), 0.3 * u(rng));
        const int n = trial % 3 == 0 ? 61 : 720;
        const double fov = trial % 4 == 0 ? 2.0 * emonav::core::kPi * (n - 1) / n : emonav::core::deg_to_rad(270);
        const double inc = fov / (n - 1);
        const double a0 = ua(rng);
        const double max_range = 5.0;
        RayCaster rc;
        rc.begin(origin, a0, inc, static_cast<std::size_t>(n), max_range);
        for (const auto& s : segs) rc.add(s);
        for (const auto& c : circles) rc.add(c);
        rc.finish();
        for (int i = 0; i < n; ++i) {
            const Vec2 d = rc.direction(static_cast<std::size_t>(i));
            double best = INFINITY;
            HitKind kind = HitKind::none;
            for (const auto& s : segs) {
                const double t = ray_segment(origin, d, s.a, s.b);
                if (t < best) best = t, kind = s.kind;
            }
            for (const auto& c : circles) {
                const double t = ray_circle(origin, d, c.center, c.radius);
                if (t < best) best = t, kind = c.kind;
            }
            if (best > max_range) best = INFINITY, kind = HitKind::none;
            const double got = rc.distances()[static_cast<std::size_t>(i)];
            INFO("trial " << trial << " beam " << i);
            if (std::isinf(best)) {
                CHECK(std::isinf(got));
            } else {
                CHECK(got == best);
                CHECK(rc.kinds()[static_cast<std::size_t>(i)] == kind);
            }
        }
    }
}
