#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dwa_test_world.hpp"

using namespace dwa_test;
using emonav::planning::DwaParams;
using emonav::planning::DwaPlanner;
using emonav::planning::DwaResult;
using emonav::planning::DwaStatus;

namespace {

struct Lethal {
    std::vector<std::pair<int, int>> cells;
    explicit Lethal(const Costmap2D& map) {
        for (unsigned y = 0; y < map.size_y(); ++y)
            for (unsigned x = 0; x < map.size_x(); ++x)
                if (map.cost(x, y) == emonav::costmap::cost::lethal) cells.push_back({int(x), int(y)});
    }
    // Squared distance in cells from the cell of `p` to the nearest lethal cell.
    double clearance2(const Costmap2D& map, const Vec2& p) const {
        emonav::costmap::Cell c;
        if (!map.world_to_map(p, c)) return -1.0;
        double best = 1e18;
        for (auto [x, y] : cells) best = std::min(best, std::pow(x - double(c.x), 2) + std::pow(y - double(c.y), 2));
        return best;
    }
};

// A random room: walls around, a few lethal discs and boxes, inflated like costmap_2d.
Costmap2D random_room(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Costmap2D map(160, 160, 0.05, Vec2(0.0, 0.0));
    for (unsigned i = 0; i < 160; ++i) {
        map.set_cost(i, 0, 254);
        map.set_cost(i, 159, 254);
        map.set_cost(0, i, 254);
        map.set_cost(159, i, 254);
    }
    for (int k = 0; k < 5; ++k)
        paint_disc(map, Vec2(1.5 + 5.0 * u(rng), 1.5 + 5.0 * u(rng)), 0.15 + 0.35 * u(rng), 254);
    for (int k = 0; k < 2; ++k) {
        const Vec2 c(1.5 + 5.0 * u(rng), 1.5 + 5.0 * u(rng));
        const Vec2 half(0.1 + 0.6 * u(rng), 0.1 + 0.6 * u(rng));
        map.fill(map.window_of(c - half, c + half), 254);
    }
    inflate(map, 0.3, 0.8);
    return map;
}

bool free_pose(const Costmap2D& map, const Vec2& p) {
    emonav::costmap::Cell c;
    return map.world_to_map(p, c) && map.cost(c.x, c.y) < 100;
}

}  // namespace

TEST_CASE("DWA drives a robot model to goals in seeded random maps without touching lethal cells") {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int runs = 0, reached = 0;
    for (int attempt = 0; attempt < 60 && runs < 10; ++attempt) {
        const Costmap2D map = random_room(rng);
        const Pose2 start(0.6 + 6.8 * u(rng), 0.6 + 6.8 * u(rng), 6.283 * u(rng) - 3.1416);
        const Vec2 goal(0.6 + 6.8 * u(rng), 0.6 + 6.8 * u(rng));
        if (!free_pose(map, start.position) || !free_pose(map, goal) || (goal - start.position).norm() < 3.0) continue;
        const double goal_yaw = 6.283 * u(rng) - 3.1416;
        const auto path = grid_path(map, start.position, goal, goal_yaw);
        if (path.empty()) continue;
        ++runs;
        DwaParams p;
        if (runs % 3 == 0) p = DwaParams::naoqi();
        DwaPlanner planner(p);
        const RunLog log = drive(planner, path, map, start, 1500);
        INFO("run " << runs << " start " << start.position.transpose() << " goal " << goal.transpose() << " cycles "
                    << log.cycles << " status " << emonav::planning::to_string(log.final_status));
        CHECK(log.reached);
        if (log.reached) {
            ++reached;
            const Pose2& end = log.poses.back();
            CHECK((end.position - goal).norm() <= p.xy_goal_tolerance + 0.05);
            CHECK(std::abs(emonav::core::angle_diff(goal_yaw, end.yaw)) <= p.yaw_goal_tolerance);
        }
        // Limits: every command within the velocity caps and one period of acceleration of the last one.
        const double T = p.control_period, eps = 1e-9;
        CHECK(log.max_speed <= p.max_vel_trans + eps);
        CHECK(log.max_vx <= p.max_vel_x + eps);
        CHECK(log.min_vx >= p.min_vel_x - eps);
        CHECK(log.max_abs_vy <= p.max_vel_y + eps);
        CHECK(log.max_abs_wz <= p.max_vel_theta + eps);
        CHECK(log.max_dvx <= p.acc_lim_x * T + eps);
        CHECK(log.max_dvy <= p.acc_lim_y * T + eps);
        CHECK(log.max_dwz <= p.acc_lim_theta * T + eps);
        // Footprint (0.30 m = 6 cells): the robot's cell stays more than 6 cells from every lethal cell.
        const Lethal lethal(map);
        double worst = 1e18;
        for (const Pose2& q : log.poses) worst = std::min(worst, lethal.clearance2(map, q.position));
        CHECK(worst > 36.0);
    }
    CHECK(runs == 10);
    CHECK(reached == runs);
}

TEST_CASE("DWA reports goal_reached with a zero command and rotates to the goal heading") {
    Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    emonav::planning::Path path;
    path.poses = {Pose2(0.0, 0.0, 0.0), Pose2(0.05, 0.0, 1.5)};
    DwaPlanner planner;
    // At the goal position with the wrong heading: turn (within the acceleration window), not translate.
    const DwaResult& r = planner.compute({Pose2(0.04, 0.0, 0.0), Twist2{}}, path, map);
    CHECK(r.status == DwaStatus::rotating_to_goal);
    CHECK(r.cmd.vx == 0.0);
    CHECK(r.cmd.vy == 0.0);
    CHECK(r.cmd.wz == Approx(0.3));  // acc_lim_theta * control_period
    // Within both tolerances and at rest: reached, zero command.
    const DwaResult& r2 = planner.compute({Pose2(0.04, 0.0, 1.45), Twist2{}}, path, map);
    CHECK(r2.status == DwaStatus::goal_reached);
    CHECK(r2.cmd.speed() == 0.0);
    CHECK(r2.cmd.wz == 0.0);
    // Still moving: brake within the limits first.
    const DwaResult& r3 = planner.compute({Pose2(0.04, 0.0, 1.45), Twist2{0.2, 0.0, 0.0}}, path, map);
    CHECK(r3.status == DwaStatus::rotating_to_goal);
    CHECK(r3.cmd.vx == Approx(0.2 - 0.055));
}

TEST_CASE("DWA slows down near the goal") {
    Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    emonav::planning::Path path;
    for (int i = 0; i <= 20; ++i) path.poses.emplace_back(0.05 * i, 0.0, 0.0);
    DwaPlanner planner;
    // 0.2 m from the goal at 0.5 m/s: the cap sqrt(2 * 0.55 * 0.2) = 0.469 m/s forces braking.
    const DwaResult& r = planner.compute({Pose2(0.8, 0.0, 0.0), Twist2{0.5, 0.0, 0.0}}, path, map);
    REQUIRE(r.status == DwaStatus::ok);
    CHECK(r.cmd.speed() <= std::sqrt(2.0 * 0.55 * 0.2) + 1e-9);
    CHECK(r.cmd.vx >= 0.5 - 0.055 - 1e-9);
}

TEST_CASE("DWA refuses a turn at the goal that would swing a box footprint into an obstacle") {
    Costmap2D map(100, 100, 0.05, Vec2(-2.5, -2.5));
    // An obstacle cell 0.275 m ahead: clear of the 0.425 x 0.48 box now, inside it between 39 and 61 deg.
    map.set_cost(55, 50, 254);  // centre (0.275, 0.025)
    emonav::planning::Path path;
    path.poses = {Pose2(-0.5, 0.025, 0.0), Pose2(0.0, 0.025, 1.0)};
    emonav::planning::DwaParams p;
    p.footprint = emonav::core::Footprint::pepper_box();
    DwaPlanner planner(p);
    const DwaResult& r = planner.compute({Pose2(0.0, 0.025, 0.0), Twist2{}}, path, map);
    CHECK(r.status == DwaStatus::no_valid_trajectory);
    CHECK(r.cmd.wz == 0.0);
    // A circle of the inscribed size turns freely.
    p.footprint = emonav::core::Footprint::circle(0.2);
    DwaPlanner round(p);
    CHECK(round.compute({Pose2(0.0, 0.025, 0.0), Twist2{}}, path, map).status == DwaStatus::rotating_to_goal);
}
