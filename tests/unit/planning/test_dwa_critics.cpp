#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dwa_naive.hpp"
#include "dwa_test_world.hpp"

using namespace dwa_test;
using emonav::planning::DwaParams;
using emonav::planning::DwaPlanner;
using emonav::planning::DwaResult;
using emonav::planning::DwaStatus;

namespace {

// Closed-form pose of a constant body twist after t seconds (written independently of core::integrate).
Pose2 arc(const Pose2& s, const Twist2& v, double t) {
    const double th0 = s.yaw, th = s.yaw + v.wz * t;
    if (std::abs(v.wz) < 1e-12)
        return {s.x() + (v.vx * std::cos(th0) - v.vy * std::sin(th0)) * t,
                s.y() + (v.vx * std::sin(th0) + v.vy * std::cos(th0)) * t, th0};
    const double x = s.x() + (v.vx * (std::sin(th) - std::sin(th0)) + v.vy * (std::cos(th) - std::cos(th0))) / v.wz;
    const double y = s.y() + (v.vx * (std::cos(th0) - std::cos(th)) + v.vy * (std::sin(th) - std::sin(th0))) / v.wz;
    return {x, y, th};
}

int cell_of(double w, double origin, double res) { return static_cast<int>(std::floor((w - origin) / res)); }

// Chamfer 5-7 distance between two cells in free space, in metres at resolution `res`.
double chamfer_m(int dx, int dy, double res) {
    dx = std::abs(dx);
    dy = std::abs(dy);
    const int lo = std::min(dx, dy), hi = std::max(dx, dy);
    return (7.0 * lo + 5.0 * (hi - lo)) * res / 5.0;
}

emonav::planning::Path line_path(double x0, double x1, double y, double step) {
    emonav::planning::Path p;
    const int n = static_cast<int>(std::round((x1 - x0) / step));
    for (int i = 0; i <= n; ++i) p.poses.emplace_back(x0 + step * i, y, 0.0);
    return p;
}

}  // namespace

TEST_CASE("DWA critic scores match analytic values for a pinned velocity") {
    const double res = 0.05;
    Costmap2D map(200, 200, res, Vec2(-5.0, -5.0));
    // An obstacle-cost gradient rising along x: cost = column index (0..199), no lethal cell.
    for (unsigned y = 0; y < 200; ++y)
        for (unsigned x = 0; x < 200; ++x) map.set_cost(x, y, static_cast<std::uint8_t>(x));
    const double path_y = -5.0 + (90 + 0.5) * res;  // centre of row 90
    const auto path = line_path(-4.0, 4.0, path_y, 0.05);

    DwaParams p;
    // Pin the window to the current velocity: the samples differ from it by 1e-10 only.
    p.acc_lim_x = p.acc_lim_y = p.acc_lim_theta = 1e-9;
    p.min_vel_trans = p.min_vel_theta = 0.0;
    p.weights.progress = 3.0;
    p.weights.twirling = 2.0;
    DwaPlanner planner(p);
    const Pose2 start(0.0, 0.0, 0.3);
    const Twist2 v{0.4, 0.1, 0.2};
    const DwaResult& r = planner.compute({start, v}, path, map);
    REQUIRE(r.status == DwaStatus::ok);
    REQUIRE(r.chosen.present);
    CHECK(r.chosen.twist.vx == Approx(0.4).margin(1e-9));
    CHECK(r.chosen.twist.vy == Approx(0.1).margin(1e-9));
    CHECK(r.chosen.twist.wz == Approx(0.2).margin(1e-9));

    const Pose2 end = arc(start, v, p.sim_time);
    const Vec2 fwd = end.position + p.forward_point_distance * Vec2(std::cos(end.yaw), std::sin(end.yaw));
    const int ex = cell_of(end.x(), -5.0, res), ey = cell_of(end.y(), -5.0, res);
    const int fx = cell_of(fwd.x(), -5.0, res), fy = cell_of(fwd.y(), -5.0, res);
    // Local goal: the last half-cell path sample inside the window (robot cell 100 +- 40 -> column 140).
    CHECK(cell_of(r.local_goal.x(), -5.0, res) == 140);
    CHECK(cell_of(r.local_goal.x() + 0.025, -5.0, res) == 141);  // the walk steps at most half a cell
    CHECK(r.local_goal.y() == Approx(path_y));
    const int gx = 140, gy = 90;
    const Vec2 carrot(1.0, path_y);  // 1 m ahead of the closest pose (0, path_y)
    CHECK((r.carrot - carrot).norm() == Approx(0.0).margin(1e-9));

    const auto& s = r.chosen.scores;
    CHECK(s.path_distance == Approx(std::abs(ey - 90) * res));
    CHECK(s.path_alignment == Approx(std::abs(fy - 90) * res));
    CHECK(s.goal_distance == Approx(chamfer_m(gx - ex, gy - ey, res)));
    // goal_front: the forward point against the local goal pushed 0.325 m further along robot -> goal;
    // here that point (x = 2.35) lies past the window's last column (140), so the goal cell is used.
    const Vec2 to_goal = r.local_goal - start.position;
    const Vec2 front = r.local_goal + to_goal * (p.forward_point_distance / to_goal.norm());
    REQUIRE(cell_of(front.x(), -5.0, res) > 140);
    CHECK(s.goal_heading == Approx(chamfer_m(gx - fx, gy - fy, res)));
    CHECK(s.progress == Approx((end.position - carrot).norm()).epsilon(1e-6));
    CHECK(s.twirling == Approx(0.2));
    CHECK(s.oscillation == 0.0);
    CHECK(s.escape == 0.0);
    CHECK(s.obstacle == Approx(static_cast<double>(ex)));  // x grows along this arc: the end is the max
    const auto& w = p.weights;
    const double total = w.path_distance * s.path_distance + w.path_alignment * s.path_alignment +
                         w.goal_distance * s.goal_distance + w.goal_heading * s.goal_heading + w.progress * s.progress +
                         w.twirling * s.twirling + w.obstacle * s.obstacle;
    CHECK(s.total == Approx(total).epsilon(1e-6));
    // The chosen trajectory: sim_time / sim_granularity steps from the start to the analytic end.
    REQUIRE(r.trajectory.poses.size() == 35);
    CHECK((r.trajectory.poses.front().position - start.position).norm() == Approx(0.0).margin(1e-12));
    CHECK((r.trajectory.poses.back().position - end.position).norm() == Approx(0.0).margin(1e-6));
    CHECK(r.trajectory.dt == Approx(0.05));
}

TEST_CASE("DWA path alignment is off within forward_point_distance of the goal") {
    const double res = 0.05;
    Costmap2D map(100, 100, res, Vec2(-2.5, -2.5));
    const auto path = line_path(-2.0, 0.3, 0.025, 0.05);
    DwaParams p;
    p.acc_lim_x = p.acc_lim_y = p.acc_lim_theta = 1e-9;
    p.min_vel_trans = p.min_vel_theta = 0.0;
    p.slow_down_near_goal = false;
    DwaPlanner planner(p);
    // 0.3 m from the goal (< 0.325): the total carries no alignment term.
    const DwaResult& r = planner.compute({Pose2(0.0, 0.025, 0.0), Twist2{0.1, 0.0, 0.0}}, path, map);
    REQUIRE(r.chosen.present);
    const auto& s = r.chosen.scores;
    const auto& w = p.weights;
    CHECK(s.total == Approx(w.path_distance * s.path_distance + w.goal_distance * s.goal_distance +
                            w.goal_heading * s.goal_heading));
}

TEST_CASE("DWA oscillation critic penalises a flipped sign until the robot has moved") {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    emonav::planning::Path path;
    for (int i = 0; i <= 80; ++i) path.poses.emplace_back(0.0, -2.0 + 0.05 * i, 1.5707963);
    DwaParams p;
    p.acc_lim_x = p.acc_lim_y = p.acc_lim_theta = 1e-9;
    p.min_vel_trans = p.min_vel_theta = 0.0;
    DwaPlanner planner(p);
    const Pose2 at(0.0, 0.0, 0.0);
    // vx = 0 so that vy flips count; drive +vy, then -vy: vy is now locked to negative.
    CHECK(planner.compute({at, Twist2{0.0, 0.2, 0.0}}, path, map).chosen.scores.oscillation == 0.0);
    CHECK(planner.compute({at, Twist2{0.0, -0.2, 0.0}}, path, map).chosen.scores.oscillation == 0.0);
    const auto& r = planner.compute({at, Twist2{0.0, 0.2, 0.0}}, path, map);
    REQUIRE(r.chosen.present);
    CHECK(r.chosen.scores.oscillation == 1.0);
    CHECK(r.chosen.scores.total >= p.weights.oscillation);
    // After moving more than oscillation_reset_dist the lock is lifted (on the next chosen command).
    const Pose2 moved(0.0, 0.1, 0.0);
    planner.compute({moved, Twist2{0.0, 0.2, 0.0}}, path, map);
    CHECK(planner.compute({moved, Twist2{0.0, 0.2, 0.0}}, path, map).chosen.scores.oscillation == 0.0);
    // reset() forgets locks too.
    planner.compute({moved, Twist2{0.0, -0.2, 0.0}}, path, map);
    planner.reset();
    CHECK(planner.compute({moved, Twist2{0.0, 0.2, 0.0}}, path, map).chosen.scores.oscillation == 0.0);
}

TEST_CASE("DWA chooses the optimum of a brute-force evaluation on seeded random maps") {
    std::mt19937 rng(20261214);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int compared = 0, rejected_seen = 0;
    for (int trial = 0; trial < 24; ++trial) {
        Costmap2D map(120, 120, 0.05, Vec2(0.0, 0.0));
        for (int k = 0; k < 5; ++k)
            paint_disc(map, Vec2(0.5 + 5.0 * u(rng), 0.5 + 5.0 * u(rng)), 0.1 + 0.3 * u(rng), 254);
        inflate(map, 0.3, 0.7);
        if (trial % 3 == 0) paint_zone(map, Vec2(1.0 + 4.0 * u(rng), 1.0 + 4.0 * u(rng)), 0.5 + u(rng));
        Pose2 start(1.0 + 4.0 * u(rng), 1.0 + 4.0 * u(rng), 6.28 * u(rng));
        const Vec2 goal(1.0 + 4.0 * u(rng), 1.0 + 4.0 * u(rng));
        const auto path = grid_path(map, start.position, goal, 0.0);
        if (path.size() < 10) continue;
        DwaParams p;
        p.vx_samples = 6;
        p.vy_samples = 5;
        p.vth_samples = 7;
        if (trial % 4 == 1) p.footprint = emonav::core::Footprint::pepper_box();
        const Twist2 v{0.55 * u(rng), 0.3 * (u(rng) - 0.5), 1.0 * (u(rng) - 0.5)};
        DwaPlanner planner(p);
        const DwaResult& r = planner.compute({start, v}, path, map);
        const auto ref = emonav::test::naive_dwa(p, {start, v}, path, map);
        INFO("trial " << trial << " status " << emonav::planning::to_string(r.status));
        if (ref.goal_mode || r.window != ref.window) continue;  // goal mode, or the planner grew its window
        CHECK(r.samples == ref.samples);
        CHECK(r.chosen.present == ref.found);
        if (r.best_rejected.present) ++rejected_seen;
        if (ref.found && r.chosen.present) {
            ++compared;
            CHECK(r.chosen.scores.total == Approx(ref.scores.total).epsilon(1e-9));
            CHECK(r.chosen.scores.obstacle == Approx(ref.scores.obstacle));
            CHECK(r.chosen.scores.escape == Approx(ref.scores.escape));
            CHECK(r.chosen.scores.goal_distance == Approx(ref.scores.goal_distance));
            CHECK(r.chosen.scores.path_distance == Approx(ref.scores.path_distance));
        }
    }
    CHECK(compared >= 12);
    CHECK(rejected_seen >= 1);
}
