#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "emonav/planning.hpp"

using emonav::planning::dwa_velocity_samples;
using emonav::planning::DwaParams;
using emonav::planning::DwaPlanner;

namespace {
// The message of the emonav::Error thrown by validate() for `p`, or "" when it passes.
std::string error_of(const DwaParams& p) {
    try {
        p.validate();
    } catch (const emonav::Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("DwaParams defaults are Pepper's simulation caps and validate") {
    const DwaParams p;
    CHECK_NOTHROW(p.validate());
    CHECK(p.max_vel_trans == 0.55);
    CHECK(p.max_vel_theta == 2.0);
    CHECK(p.acc_lim_x == 0.55);
    CHECK(p.acc_lim_y == 0.55);
    CHECK(p.acc_lim_theta == 3.0);
    CHECK(p.vx_samples == 20);
    CHECK(p.vy_samples == 10);
    CHECK(p.vth_samples == 20);
    CHECK(p.sim_time == 1.7);
    CHECK(p.control_period == 0.1);
    CHECK(p.forward_point_distance == 0.325);
    CHECK(p.weights.path_distance == 32.0);
    CHECK(p.weights.goal_distance == 24.0);
    CHECK(p.footprint.circumscribed_radius() == Approx(0.30));
}

TEST_CASE("DwaParams naoqi profile has the ALMotion limits and validates") {
    const DwaParams p = DwaParams::naoqi();
    CHECK_NOTHROW(p.validate());
    CHECK(p.max_vel_trans == 0.35);
    CHECK(p.max_vel_x == 0.35);
    CHECK(p.max_vel_theta == 1.0);
    CHECK(p.acc_lim_x == 0.3);
    CHECK(p.acc_lim_theta == 0.75);
    // It must be able to start from rest: the minimum speeds lie within one period of acceleration.
    CHECK(p.min_vel_trans <= p.acc_lim_x * p.control_period);
    CHECK(p.min_vel_theta <= p.acc_lim_theta * p.control_period);
}

TEST_CASE("DwaParams validate names the struct field and value") {
    struct Case {
        const char* field;
        void (*mutate)(DwaParams&);
    };
    const Case cases[] = {
        {"max_vel_trans", [](DwaParams& p) { p.max_vel_trans = -1.0; }},
        {"max_vel_theta", [](DwaParams& p) { p.max_vel_theta = 0.0; }},
        {"max_vel_x", [](DwaParams& p) { p.max_vel_x = NAN; }},
        {"min_vel_x", [](DwaParams& p) { p.min_vel_x = 0.1; }},
        {"min_vel_y", [](DwaParams& p) { p.min_vel_y = 0.2; }},
        {"acc_lim_x", [](DwaParams& p) { p.acc_lim_x = 0.0; }},
        {"acc_lim_theta", [](DwaParams& p) { p.acc_lim_theta = INFINITY; }},
        {"vx_samples", [](DwaParams& p) { p.vx_samples = 0; }},
        {"vth_samples", [](DwaParams& p) { p.vth_samples = 1000; }},
        {"sim_time", [](DwaParams& p) { p.sim_time = -1.7; }},
        {"sim_granularity", [](DwaParams& p) { p.sim_granularity = 2.0; }},
        {"control_period", [](DwaParams& p) { p.control_period = 0.0; }},
        {"min_vel_trans", [](DwaParams& p) { p.min_vel_trans = 1.0; }},
        {"min_vel_trans",
         [](DwaParams& p) {
             p.min_vel_trans = 0.3;
             p.min_vel_theta = 1.0;
         }},
        {"xy_goal_tolerance", [](DwaParams& p) { p.xy_goal_tolerance = -0.1; }},
        {"field_radius", [](DwaParams& p) { p.field_radius = 0.0; }},
        {"forward_point_distance", [](DwaParams& p) { p.forward_point_distance = NAN; }},
        {"DwaCriticWeights: path_distance", [](DwaParams& p) { p.weights.path_distance = -32.0; }},
        {"DwaCriticWeights: obstacle", [](DwaParams& p) { p.weights.obstacle = NAN; }},
    };
    for (const Case& c : cases) {
        DwaParams p;
        c.mutate(p);
        const std::string message = error_of(p);
        INFO(c.field << ": " << message);
        CHECK(message.find(c.field) != std::string::npos);
        CHECK(
            (message.find("DwaParams") != std::string::npos || message.find("DwaCriticWeights") != std::string::npos));
        // A planner refuses it too, and set_params leaves the old parameters in place.
        CHECK_THROWS_AS(DwaPlanner(p), emonav::Error);
        DwaPlanner planner;
        CHECK_THROWS_AS(planner.set_params(p), emonav::Error);
        CHECK(planner.params().max_vel_trans == 0.55);
    }
}

TEST_CASE("Velocity samples include both ends and insert zero where the range crosses it") {
    double out[32];
    // Evenly spaced, ends included.
    std::size_t n = dwa_velocity_samples(0.1, 0.5, 5, out);
    REQUIRE(n == 5);
    for (std::size_t i = 0; i < n; ++i) CHECK(out[i] == Approx(0.1 + 0.1 * static_cast<double>(i)));
    // Crossing zero: one extra sample, exactly 0, in order.
    n = dwa_velocity_samples(-0.3, 0.6, 4, out);  // -0.3, 0, 0.3, 0.6 would already hold 0
    REQUIRE(n == 4);
    CHECK(out[1] == 0.0);
    n = dwa_velocity_samples(-0.25, 0.5, 4, out);  // -0.25, 0.0, 0.25, 0.5: 0 is a sample already
    CHECK(n == 4);
    n = dwa_velocity_samples(-0.2, 0.5, 4, out);  // -0.2, 0.0333, 0.2667, 0.5 + inserted 0
    REQUIRE(n == 5);
    CHECK(out[0] == Approx(-0.2));
    CHECK(out[1] == 0.0);
    CHECK(out[4] == Approx(0.5));
    for (std::size_t i = 1; i < n; ++i) CHECK(out[i] > out[i - 1]);
    // n < 2 still gives both ends; an empty range one sample.
    CHECK(dwa_velocity_samples(0.1, 0.2, 1, out) == 2);
    CHECK(dwa_velocity_samples(0.3, 0.3, 10, out) == 1);
    CHECK(out[0] == 0.3);
}
