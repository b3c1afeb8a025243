#include <catch2/catch.hpp>

#include <cmath>

#include "emonav/core.hpp"

using namespace emonav::core;

namespace {
LaserScan three_beams() {
    LaserScan s;
    s.angle_min = -kPi / 2;
    s.angle_increment = kPi / 2;
    s.range_min = 0.1;
    s.range_max = 5.0;
    s.ranges = {1.0f, 2.0f, 3.0f};
    return s;
}
}  // namespace

TEST_CASE("LaserScan beam geometry") {
    const LaserScan s = three_beams();
    CHECK_NOTHROW(s.validate());
    CHECK(s.angle_max() == Approx(kPi / 2));
    CHECK(s.point(0).y() == Approx(-1.0));
    CHECK(s.point(1).x() == Approx(2.0));
    CHECK(s.point(2).y() == Approx(3.0));
}

TEST_CASE("LaserScan treats NaN inf negative and out-of-limit ranges as beams without a return") {
    LaserScan s = three_beams();
    s.ranges = {NAN, INFINITY, -1.0f};
    CHECK_NOTHROW(s.validate());
    CHECK_FALSE(s.is_valid(0));
    CHECK_FALSE(s.is_valid(1));
    CHECK_FALSE(s.is_valid(2));
    s.ranges = {0.05f, 5.0f, 5.01f};
    CHECK_FALSE(s.is_valid(0));
    CHECK(s.is_valid(1));
    CHECK_FALSE(s.is_valid(2));
}

TEST_CASE("LaserScan validation rejects malformed headers") {
    LaserScan s = three_beams();
    s.ranges.clear();
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("ranges.size()"));
    s = three_beams();
    s.angle_increment = 0.0;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("angle_increment"));
    s = three_beams();
    s.angle_min = NAN;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("angle_min"));
    s = three_beams();
    s.range_min = -0.1;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("range_min"));
    s = three_beams();
    s.range_max = 0.05;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("range_max"));
    s = three_beams();
    s.intensities = {1.0f};
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("intensities"));
}

TEST_CASE("Footprint of Pepper and convex polygons") {
    const Footprint pepper = Footprint::pepper();
    CHECK(pepper.shape() == Footprint::Shape::circle);
    CHECK(pepper.inscribed_radius() == Approx(0.30));
    CHECK(pepper.contains(Vec2(0.2, 0.2)));
    CHECK_FALSE(pepper.contains(Vec2(0.25, 0.2)));

    const Footprint box = Footprint::pepper_box();
    CHECK(box.inscribed_radius() == Approx(0.2125));
    CHECK(box.circumscribed_radius() == Approx(std::hypot(0.2125, 0.24)));
    CHECK(box.contains(Vec2(0.2, 0.23)));
    CHECK_FALSE(box.contains(Vec2(0.22, 0.0)));

    // Clockwise input is accepted and reordered.
    const Footprint cw = Footprint::polygon({Vec2(1, 1), Vec2(1, -1), Vec2(-1, -1), Vec2(-1, 1)});
    CHECK(cw.inscribed_radius() == Approx(1.0));
    CHECK(cw.contains(Vec2(0.5, -0.5)));
}

TEST_CASE("Footprint rejects bad shapes") {
    CHECK_THROWS_AS(Footprint::circle(0.0), emonav::Error);
    CHECK_THROWS_AS(Footprint::circle(NAN), emonav::Error);
    CHECK_THROWS_WITH(Footprint::box(-1.0, 1.0), Catch::Contains("length"));
    CHECK_THROWS_AS(Footprint::polygon({Vec2(0, 0), Vec2(1, 0)}), emonav::Error);
    // Non-convex (a dart).
    CHECK_THROWS_WITH(Footprint::polygon({Vec2(1, 0), Vec2(-1, 1), Vec2(-0.2, 0), Vec2(-1, -1)}),
                      Catch::Contains("convex") || Catch::Contains("inside"));
    // Origin outside.
    CHECK_THROWS_WITH(Footprint::polygon({Vec2(1, 1), Vec2(2, 1), Vec2(2, 2), Vec2(1, 2)}), Catch::Contains("inside"));
    CHECK_THROWS_AS(Footprint::polygon({Vec2(NAN, 0), Vec2(1, 0), Vec2(0, 1)}), emonav::Error);
}

TEST_CASE("field_error names where and field and value") {
    const emonav::Error e = emonav::field_error("office.yaml", "resolution", -0.05, "must be > 0");
    CHECK(std::string(e.what()) == "office.yaml: resolution = -0.050000000000000003: must be > 0");
}
