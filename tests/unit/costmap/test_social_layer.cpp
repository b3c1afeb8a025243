#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "emonav/costmap/social_layer.hpp"
#include "emonav/proxemics.hpp"

using namespace emonav::costmap;
using emonav::core::Vec2;
using emonav::proxemics::AgeGroup;
using emonav::proxemics::Emotion;
using emonav::proxemics::Person;
using emonav::proxemics::ProxemicsPolicy;

namespace {

Person person(int id, Vec2 position, Emotion emotion = Emotion::neutral, Vec2 velocity = Vec2::Zero()) {
    Person p;
    p.id = id;
    p.position = position;
    p.velocity = velocity;
    p.emotion = emotion;
    return p;
}

/// One cycle as a layered costmap would run it: bounds, reset the window to free, write the layer.
CellWindow cycle(SocialLayer& layer, Costmap2D& map, double time = 0.0) {
    WorldBounds bounds;
    UpdateContext ctx;
    ctx.time = time;
    layer.update_bounds(ctx, bounds);
    const CellWindow w = bounds.empty()
                             ? CellWindow{}
                             : map.window_of(Vec2(bounds.min_x, bounds.min_y), Vec2(bounds.max_x, bounds.max_y));
    map.fill(w, cost::free_space);
    layer.update_costs(map, w);
    return w;
}

/// Independent reference: social_navigation_layers' gaussian() on the excess distance, floor, cutoff.
int reference_cost(const SocialLayerParams& p, double radius, const Person& person, const Vec2& cell) {
    const Vec2 d = cell - person.position;
    const double h = d.norm();
    if (p.use_personal_zone && h <= radius) return p.zone_cost;
    const double r = p.use_personal_zone ? radius : 0.0;
    const double speed = person.velocity.norm();
    const double heading = speed > 0.0 ? std::atan2(person.velocity.y(), person.velocity.x()) : 0.0;
    const double angle = std::atan2(d.y(), d.x());
    const double diff = std::abs(emonav::core::angle_diff(angle, heading));
    const bool moving = speed > p.still_speed;
    const double varx =
        (diff < emonav::core::kPi / 2 && moving) ? p.covariance * (1.0 + speed * p.factor) : p.covariance;
    const double e = h - r;
    const double mx = std::cos(angle - heading) * e, my = std::sin(angle - heading) * e;
    const double a = p.amplitude * std::exp(-(mx * mx / (2 * varx) + my * my / (2 * p.covariance)));
    if (a < p.cutoff) return 0;
    return static_cast<int>(a);
}

}  // namespace

TEST_CASE("SocialLayer ROS defaults give the 1.010 m standing radius") {
    SocialLayerParams ros;
    ros.use_personal_zone = false;  // the ROS ProxemicLayer itself
    CHECK(ros.standing_reach() == Approx(1.0100).margin(5e-4));
    CHECK(ros.front_reach(0.5) == Approx(1.89).margin(0.01));
    CHECK(ros.front_reach(1.0) == Approx(2.47).margin(0.01));
    CHECK(ros.front_reach(1.34) == Approx(2.80).margin(0.01));
    SocialLayer layer(ros);
    Costmap2D map(400, 400, 0.01, Vec2(-2.0, -2.0));
    layer.set_people({person(1, Vec2(0.003, -0.002))}, ProxemicsPolicy(), 0.0);
    cycle(layer, map);
    const double reach = ros.standing_reach();
    double max_written = 0.0, min_unwritten = 1e9;
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) {
            const double d = (map.map_to_world(x, y) - Vec2(0.003, -0.002)).norm();
            if (map.cost(x, y) > 0) max_written = std::max(max_written, d);
            else min_unwritten = std::min(min_unwritten, d);
            CHECK(map.cost(x, y) <= 77);
        }
    CHECK(max_written <= reach + 1e-9);
    CHECK(min_unwritten > reach - 1e-9);
    CHECK(max_written == Approx(1.010).margin(0.01));
}

TEST_CASE("SocialLayer matches the reference formula on random people") {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-1.4, 1.4), res_pick(0.0, 1.0);
    const ProxemicsPolicy policy;
    for (int trial = 0; trial < 12; ++trial) {
        SocialLayerParams p;
        p.use_personal_zone = trial % 3 != 0;
        p.amplitude = trial % 4 == 1 ? 120.5 : 77.0;
        p.cutoff = trial % 4 == 1 ? 3.3 : 10.0;
        p.covariance = trial % 2 ? 0.25 : 0.4;
        p.still_speed = trial % 5 == 2 ? 0.3 : 0.0;
        SocialLayer layer(p);
        const double res = res_pick(rng) < 0.5 ? 0.05 : 0.1;
        Costmap2D map(160, 140, res, Vec2(-4.0, -3.5));
        std::vector<Person> people;
        for (int i = 0; i < 4; ++i) {
            const Vec2 v = (i % 2) ? Vec2(vel(rng), vel(rng)) : Vec2::Zero();
            people.push_back(person(i, Vec2(pos(rng), pos(rng)), static_cast<Emotion>(i % 4), v));
        }
        // Cycle 1 draws every radius directly; cycle 2 reads the lookup tables built for repeated radii.
        for (int pass = 0; pass < 2; ++pass) {
            layer.set_people(people, policy, 0.1 * pass);
            cycle(layer, map, 0.1 * pass);
            long mismatches = 0, total = 0;
            int worst = 0;
            for (unsigned y = 0; y < map.size_y(); ++y)
                for (unsigned x = 0; x < map.size_x(); ++x) {
                    int expected = 0;
                    for (const Person& q : people)
                        expected = std::max(expected, reference_cost(p, policy.radius(q), q, map.map_to_world(x, y)));
                    const int got = map.cost(x, y);
                    CHECK(got == static_cast<int>(layer.cost_at(map.map_to_world(x, y))));
                    if (got != expected) {
                        ++mismatches;
                        worst = std::max(worst, std::abs(got - expected));
                    }
                    ++total;
                }
            INFO("trial " << trial << " pass " << pass << " mismatches " << mismatches << " of " << total);
            CHECK(worst <= 1);                   // floating-point ties at level boundaries only
            CHECK(mismatches * 10000 <= total);  // at most 0.01 % of cells
        }
    }
}

TEST_CASE("SocialLayer matches the reference with more distinct radii than tables") {
    // Confidences blend every radius to a different value: 8 cached tables, the rest drawn directly.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-1.0, 1.0);
    const ProxemicsPolicy policy;
    SocialLayerParams p;
    SocialLayer layer(p);
    Costmap2D map(140, 140, 0.05, Vec2(-3.5, -3.5));
    for (int tick = 0; tick < 3; ++tick) {
        std::vector<Person> people;
        for (int i = 0; i < 14; ++i) {
            Person q = person(i, Vec2(pos(rng), pos(rng)), i % 2 ? Emotion::angry : Emotion::happy,
                              i % 3 == 0 ? Vec2(vel(rng), vel(rng)) : Vec2::Zero());
            q.emotion_confidence = (i + 1 + tick) / 20.0;
            people.push_back(q);
        }
        layer.set_people(people, policy, tick * 0.1);
        cycle(layer, map, tick * 0.1);
        long mismatches = 0;
        int worst = 0;
        for (unsigned y = 0; y < map.size_y(); ++y)
            for (unsigned x = 0; x < map.size_x(); ++x) {
                int expected = 0;
                for (const Person& q : people)
                    expected = std::max(expected, reference_cost(p, policy.radius(q), q, map.map_to_world(x, y)));
                const int got = map.cost(x, y);
                if (got != expected) {
                    ++mismatches;
                    worst = std::max(worst, std::abs(got - expected));
                }
            }
        CHECK(worst <= 1);
        CHECK(mismatches <= 2);
    }
}

TEST_CASE("SocialLayer zone boundary lies within one cell of the radius") {
    const ProxemicsPolicy policy;
    for (Emotion e : {Emotion::happy, Emotion::neutral, Emotion::angry}) {
        for (double res : {0.05, 0.025}) {
            SocialLayer layer;
            Costmap2D map(static_cast<unsigned>(6.0 / res), static_cast<unsigned>(6.0 / res), res, Vec2(-3.0, -3.0));
            const Vec2 c(0.013, -0.021);
            layer.set_people({person(7, c, e)}, policy, 0.0);
            cycle(layer, map);
            cycle(layer, map);  // the second cycle draws from the radial table
            const double r = policy.radius(e, 1.0);
            INFO(to_string(e) << " res " << res);
            CHECK(layer.radius_of(7) == Approx(r));
            double inner = 0.0, outer_min = 1e9;
            for (unsigned y = 0; y < map.size_y(); ++y)
                for (unsigned x = 0; x < map.size_x(); ++x) {
                    const double d = (map.map_to_world(x, y) - c).norm();
                    const bool zone = map.cost(x, y) >= cost::inscribed;
                    if (zone) inner = std::max(inner, d);
                    else outer_min = std::min(outer_min, d);
                    if (d <= r) REQUIRE(zone);
                    if (d > r) REQUIRE_FALSE(zone);
                }
            CHECK(std::abs(inner - r) <= res);
            CHECK(std::abs(outer_min - r) <= res);
        }
    }
    // The paper's three zones side by side: radius of the zone in cells along +x.
    SocialLayer layer;
    Costmap2D map(200, 100, 0.05, Vec2(-1.0, -2.5));
    layer.set_people({person(1, Vec2(1.0, 0.0), Emotion::happy), person(2, Vec2(4.0, 0.0), Emotion::neutral),
                      person(3, Vec2(8.0, 0.0), Emotion::angry)},
                     policy, 0.0);
    cycle(layer, map);
    Cell c;
    REQUIRE(map.world_to_map(Vec2(1.0 + 0.49, 0.01), c));
    CHECK(map.cost(c.x, c.y) == cost::inscribed);
    REQUIRE(map.world_to_map(Vec2(1.0 + 0.56, 0.01), c));
    CHECK(map.cost(c.x, c.y) < cost::inscribed);
    REQUIRE(map.world_to_map(Vec2(8.0 - 1.49, 0.01), c));
    CHECK(map.cost(c.x, c.y) == cost::inscribed);
}

TEST_CASE("SocialLayer costs are monotone in distance") {
    const ProxemicsPolicy policy;
    for (Vec2 v : {Vec2(0.0, 0.0), Vec2(0.8, 0.6), Vec2(-1.3, 0.2)}) {
        SocialLayer layer;
        layer.set_people({person(1, Vec2(0.2, 0.1), Emotion::angry, v)}, policy, 0.0);
        WorldBounds b;
        layer.update_bounds(UpdateContext{}, b);
        for (int k = 0; k < 64; ++k) {
            const double th = 2.0 * emonav::core::kPi * k / 64.0;
            const Vec2 dir(std::cos(th), std::sin(th));
            int previous = 255;
            for (int i = 0; i <= 500; ++i) {
                const int c = layer.cost_at(Vec2(0.2, 0.1) + dir * (0.01 * i));
                REQUIRE(c <= previous);
                previous = c;
            }
            CHECK(previous == 0);  // 5 m out: below the cutoff in every direction
        }
        CHECK(layer.cost_at(Vec2(0.2, 0.1)) == cost::inscribed);
        CHECK(layer.cost_at(Vec2(0.2 + 1.51, 0.1)) > 0);
        CHECK(layer.cost_at(Vec2(0.2 + 1.51, 0.1)) < cost::inscribed);
    }
}

TEST_CASE("SocialLayer front lobe grows with speed") {
    SocialLayerParams p;
    const ProxemicsPolicy policy;
    const double res = 0.02;
    double previous_front = 0.0;
    for (double speed : {0.0, 0.25, 0.5, 1.0, 1.34}) {
        SocialLayer layer(p);
        Costmap2D map(500, 400, res, Vec2(-4.0, -4.0));
        const double heading = 0.6;
        const Vec2 v = speed * Vec2(std::cos(heading), std::sin(heading));
        layer.set_people({person(1, Vec2::Zero(), Emotion::neutral, v)}, policy, 0.0);
        cycle(layer, map);
        // Farthest written cell ahead of and behind the person, along the heading line.
        double front = 0.0, back = 0.0, side = 0.0;
        for (unsigned y = 0; y < map.size_y(); ++y)
            for (unsigned x = 0; x < map.size_x(); ++x) {
                if (map.cost(x, y) == 0) continue;
                const Vec2 w = map.map_to_world(x, y);
                const double along = w.x() * std::cos(heading) + w.y() * std::sin(heading);
                const double across = -w.x() * std::sin(heading) + w.y() * std::cos(heading);
                front = std::max(front, along);
                back = std::max(back, -along);
                side = std::max(side, std::abs(across));
            }
        INFO("speed " << speed);
        CHECK(front == Approx(1.0 + p.front_reach(speed)).margin(1.5 * res));
        CHECK(back == Approx(1.0 + p.standing_reach()).margin(1.5 * res));
        CHECK(side == Approx(1.0 + p.standing_reach()).margin(1.5 * res));
        if (speed > 0.0) CHECK(front > previous_front + 0.1);
        previous_front = front;
    }
}

TEST_CASE("SocialLayer bounds cover exactly the touched cells and clear the previous area") {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> pos(-2.0, 2.0), vel(-1.2, 1.2);
    const ProxemicsPolicy policy;
    for (int trial = 0; trial < 20; ++trial) {
        SocialLayer layer;
        Costmap2D map(240, 240, 0.05, Vec2(-6.0, -6.0));
        const bool moving = trial % 2 == 1;
        const Vec2 v = moving ? Vec2(vel(rng), vel(rng)) : Vec2::Zero();
        layer.set_people({person(1, Vec2(pos(rng), pos(rng)), static_cast<Emotion>(trial % 3), v)}, policy, 0.0);
        // Paint a sentinel so writes outside the window would show.
        map.fill(7);
        const CellWindow w = cycle(layer, map);
        CellWindow touched{1 << 30, 1 << 30, -1, -1};
        for (unsigned y = 0; y < map.size_y(); ++y)
            for (unsigned x = 0; x < map.size_x(); ++x) {
                const bool inside = w.contains(static_cast<int>(x), static_cast<int>(y));
                if (!inside) REQUIRE(map.cost(x, y) == 7);
                if (layer.cost_at(map.map_to_world(x, y)) > 0) REQUIRE(inside);  // nothing is missed
                if (inside && map.cost(x, y) > 0) {
                    touched.min_x = std::min<int>(touched.min_x, x);
                    touched.min_y = std::min<int>(touched.min_y, y);
                    touched.max_x = std::max<int>(touched.max_x, x + 1);
                    touched.max_y = std::max<int>(touched.max_y, y + 1);
                }
            }
        INFO("trial " << trial);
        // Tight: exact up to one cell for a standing person, a few cells for the Minkowski bound of a lobe.
        const int slack = moving ? 2 : 1;
        CHECK(touched.min_x - w.min_x <= slack);
        CHECK(touched.min_y - w.min_y <= slack);
        CHECK(w.max_x - touched.max_x <= slack);
        CHECK(w.max_y - touched.max_y <= slack);
    }
    // The person walks away: the next cycle's bounds include last cycle's area, which is cleared.
    SocialLayer layer;
    Costmap2D map(240, 240, 0.05, Vec2(-6.0, -6.0));
    layer.set_people({person(1, Vec2(-3.0, 0.0))}, policy, 0.0);
    cycle(layer, map);
    Cell old;
    REQUIRE(map.world_to_map(Vec2(-3.0, 0.0), old));
    REQUIRE(map.cost(old.x, old.y) == cost::inscribed);
    layer.set_people({person(1, Vec2(3.0, 0.0))}, policy, 0.1);
    const CellWindow w = cycle(layer, map, 0.1);
    CHECK(w.contains(static_cast<int>(old.x), static_cast<int>(old.y)));
    CHECK(map.cost(old.x, old.y) == 0);
    CHECK(layer.size() == 1);
}

TEST_CASE("SocialLayer people expire after keep_time") {
    const ProxemicsPolicy policy;
    SocialLayer layer;  // keep_time 0.75 s
    Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    layer.set_people({person(1, Vec2(-1.0, 0.0)), person(2, Vec2(1.5, 0.0))}, policy, 10.0);
    cycle(layer, map, 10.0);
    CHECK(layer.size() == 2);
    // Only person 2 is seen again: person 1 is kept while fresh enough, then dropped and cleared.
    layer.set_people({person(2, Vec2(1.5, 0.0))}, policy, 10.5);
    cycle(layer, map, 10.5);
    CHECK(layer.size() == 2);
    CHECK(layer.cost_at(Vec2(-1.0, 0.0)) == cost::inscribed);
    layer.set_people({person(2, Vec2(1.5, 0.0))}, policy, 10.8);
    cycle(layer, map, 10.8);
    CHECK(layer.size() == 1);
    CHECK(layer.radius_of(1) < 0.0);
    Cell c;
    REQUIRE(map.world_to_map(Vec2(-1.0, 0.0), c));
    CHECK(map.cost(c.x, c.y) == 0);
    // Anonymous people are replaced by each call.
    Person anon = person(-1, Vec2(0.0, 1.5));
    layer.set_people({anon, anon}, policy, 10.9);
    CHECK(layer.size() == 3);
    layer.set_people({anon}, policy, 11.0);
    CHECK(layer.size() == 2);
    layer.reset();
    CHECK(layer.size() == 0);
}

TEST_CASE("SocialLayer combines with max and keeps unknown cells") {
    const ProxemicsPolicy policy;
    Costmap2D map(60, 60, 0.05, Vec2(-1.5, -1.5));
    map.set_cost(30, 30, cost::lethal);
    map.set_cost(31, 30, cost::unknown);
    map.set_cost(56, 30, 200);
    SocialLayer layer;
    layer.set_people({person(1, Vec2(0.0, 0.0))}, policy, 0.0);
    WorldBounds b;
    layer.update_bounds(UpdateContext{}, b);
    layer.update_costs(map, map.full_window());
    CHECK(map.cost(30, 30) == cost::lethal);
    CHECK(map.cost(31, 30) == cost::unknown);
    CHECK(map.cost(32, 30) == cost::inscribed);
    CHECK(map.cost(56, 30) == 200);
    SocialLayerParams over;
    over.overwrite_unknown = true;
    SocialLayer layer2(over);
    layer2.set_people({person(1, Vec2(0.0, 0.0))}, policy, 0.0);
    layer2.update_bounds(UpdateContext{}, b);
    layer2.update_costs(map, map.full_window());
    CHECK(map.cost(31, 30) == cost::inscribed);
    CHECK(layer.combination() == CombinationMethod::max);
    CHECK(layer.name() == "social");
    // A window restricts the writes.
    Costmap2D small(60, 60, 0.05, Vec2(-1.5, -1.5));
    layer.update_costs(small, CellWindow{0, 0, 30, 60});
    CHECK(small.cost(29, 30) == cost::inscribed);
    CHECK(small.cost(30, 30) == 0);
}

TEST_CASE("SocialLayer rejects bad input without changing state") {
    const ProxemicsPolicy policy;
    SocialLayer layer;
    layer.set_people({person(1, Vec2(0.0, 0.0))}, policy, 0.0);
    Person nan_person = person(2, Vec2(std::nan(""), 0.0));
    CHECK_THROWS_WITH(layer.set_people({person(3, Vec2(1.0, 1.0)), nan_person}, policy, 0.1),
                      Catch::Contains("position"));
    CHECK(layer.size() == 1);
    CHECK(layer.radius_of(3) < 0.0);
    Person bad_velocity = person(2, Vec2(0.0, 0.0), Emotion::happy, Vec2(0.0, std::numeric_limits<double>::infinity()));
    CHECK_THROWS_WITH(layer.set_people({bad_velocity}, policy, 0.1), Catch::Contains("velocity"));
    Person bad_conf = person(2, Vec2(0.0, 0.0));
    bad_conf.emotion_confidence = 1.2;
    CHECK_THROWS_AS(layer.set_people({bad_conf}, policy, 0.1), emonav::Error);
    CHECK_THROWS_WITH(layer.set_people({}, policy, std::nan("")), Catch::Contains("time"));
    CHECK(layer.size() == 1);

    const auto bad = [](auto mutate, const char* field) {
        SocialLayerParams p;
        mutate(p);
        INFO(field);
        CHECK_THROWS_WITH(SocialLayer(p), Catch::Contains(field) && Catch::Contains("SocialLayerParams"));
    };
    bad([](SocialLayerParams& p) { p.amplitude = 253.0; }, "amplitude");
    bad([](SocialLayerParams& p) { p.amplitude = -1.0; }, "amplitude");
    bad([](SocialLayerParams& p) { p.cutoff = 80.0; }, "cutoff");
    bad([](SocialLayerParams& p) { p.cutoff = 0.0; }, "cutoff");
    bad([](SocialLayerParams& p) { p.covariance = -0.25; }, "covariance");
    bad([](SocialLayerParams& p) { p.covariance = std::nan(""); }, "covariance");
    bad([](SocialLayerParams& p) { p.factor = -5.0; }, "factor");
    bad([](SocialLayerParams& p) { p.keep_time = -1.0; }, "keep_time");
    bad([](SocialLayerParams& p) { p.still_speed = -0.1; }, "still_speed");
    bad([](SocialLayerParams& p) { p.zone_cost = 100; }, "zone_cost");
}

TEST_CASE("SocialLayer radii follow the policy for age and confidence") {
    const ProxemicsPolicy policy;
    SocialLayer layer;
    Person child = person(1, Vec2(0.0, 0.0), Emotion::happy);
    child.age = AgeGroup::child;
    Person unsure = person(2, Vec2(3.0, 0.0), Emotion::angry);
    unsure.emotion_confidence = 0.25;
    layer.set_people({child, unsure}, policy, 0.0);
    CHECK(layer.radius_of(1) == Approx(1.0));
    CHECK(layer.radius_of(2) == Approx(1.25));
    SocialLayerParams ros;
    ros.use_personal_zone = false;
    SocialLayer plain(ros);
    plain.set_people({child}, policy, 0.0);
    CHECK(plain.radius_of(1) == 0.0);
    CHECK(plain.cost_at(Vec2(0.0, 0.0)) == 77);
}

TEST_CASE("SocialLayer params from YAML") {
    const SocialLayerParams p = social_layer_params_from_yaml(
        "amplitude: 100\ncutoff: 5\ncovariance: 0.3\nuse_personal_zone: false\nzone_cost: 254\n");
    CHECK(p.amplitude == Approx(100.0));
    CHECK(p.cutoff == Approx(5.0));
    CHECK(p.covariance == Approx(0.3));
    CHECK_FALSE(p.use_personal_zone);
    CHECK(p.zone_cost == 254);
    CHECK(p.factor == Approx(5.0));
    CHECK(social_layer_params_from_yaml("").amplitude == Approx(77.0));
    CHECK_THROWS_WITH(social_layer_params_from_yaml("amplitud: 70", "local.yaml"),
                      Catch::Contains("local.yaml") && Catch::Contains("amplitud"));
    CHECK_THROWS_WITH(social_layer_params_from_yaml("covariance: -0.25"), Catch::Contains("covariance"));
    CHECK_THROWS_WITH(social_layer_params_from_yaml("use_personal_zone: maybe"), Catch::Contains("use_personal_zone"));
    CHECK_THROWS_WITH(social_layer_params_from_yaml("zone_cost: 253.5"), Catch::Contains("zone_cost"));
    CHECK_THROWS_WITH(social_layer_params_from_yaml("cutoff: [1]"), Catch::Contains("cutoff"));
}
