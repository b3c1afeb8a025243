// Thread safety as documented: planners and layered costmaps keep all state in the instance (no globals),
// so two instances driven from two threads at the same time give exactly what they give one after the
// other. Run under the sanitizer build (and TSan, optionally) this also catches data races.
#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "emonav/costmap.hpp"
#include "emonav/planning.hpp"

namespace en = emonav;
using en::core::Pose2;
using en::core::Vec2;

namespace {

/// A 12 x 12 m map at 5 cm with seeded random boxes, free borders for start and goal.
en::costmap::Costmap2D random_map(std::uint32_t seed) {
    en::costmap::Costmap2D map(240, 240, 0.05, Vec2(0.0, 0.0));
    std::mt19937 rng(seed);
    std::uniform_int_distribution<unsigned> pos(30, 200), size(3, 25);
    for (int k = 0; k < 25; ++k) {
        const unsigned x0 = pos(rng), y0 = pos(rng), sx = size(rng), sy = size(rng);
        for (unsigned y = y0; y < y0 + sy; ++y)
            for (unsigned x = x0; x < x0 + sx; ++x) map.set_cost(x, y, en::costmap::cost::lethal);
    }
    return map;
}

en::core::LaserScan ring_scan(std::uint32_t seed) {
    en::core::LaserScan scan;
    scan.angle_min = -3.14159;
    scan.angle_increment = 2.0 * 3.14159 / 360.0;
    scan.range_min = 0.05;
    scan.range_max = 8.0;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> r(0.8f, 6.0f);
    for (int i = 0; i < 360; ++i) scan.ranges.push_back(i % 7 == 0 ? std::numeric_limits<float>::quiet_NaN() : r(rng));
    return scan;
}

/// Everything one worker computes: the costmaps' cells, the plans and the DWA commands.
struct Outcome {
    std::vector<std::uint8_t> global_cells, local_cells;
    std::vector<en::planning::PlanStatus> statuses;
    std::vector<std::vector<Pose2>> paths;
    std::vector<double> costs;
    std::vector<en::core::Twist2> commands;
};

Outcome work(std::uint32_t seed) {
    Outcome out;
    const en::costmap::Costmap2D map = random_map(seed);
    auto global = en::costmap::make_global_costmap(map);
    en::costmap::LocalCostmapParams lp;
    lp.size_m = 5.0;
    auto local = en::costmap::make_local_costmap(map, lp);
    en::planning::DijkstraPlanner planner;
    en::planning::DwaPlanner dwa;
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> coord(0.3, 11.7);
    Pose2 robot(0.6, 0.6, 0.0);
    for (int step = 0; step < 6; ++step) {
        const auto scan = ring_scan(seed * 31 + static_cast<std::uint32_t>(step));
        global.add_scan(scan, robot);
        global.update(robot, 0.1 * step);
        local.add_scan(scan, robot);
        local.update(robot, 0.1 * step);
        const Pose2 goal(coord(rng), coord(rng), 0.0);
        const en::planning::PlanResult plan = planner.plan(global.costmap(), robot, goal);
        out.statuses.push_back(plan.status);
        out.paths.push_back(plan.path.poses);
        out.costs.push_back(plan.cost);
        if (plan.status == en::planning::PlanStatus::ok) {
            en::planning::DwaState state;
            state.pose = robot;
            const auto& r = dwa.compute(state, plan.path, local.costmap());
            out.commands.push_back(r.cmd);
            robot = Pose2(robot.position + Vec2(0.2, 0.15), robot.yaw + 0.1);
        }
    }
    const auto& g = global.costmap();
    out.global_cells.assign(g.data(), g.data() + g.size_x() * g.size_y());
    const auto& l = local.costmap();
    out.local_cells.assign(l.data(), l.data() + l.size_x() * l.size_y());
    return out;
}

void check_equal(const Outcome& a, const Outcome& b) {
    CHECK(a.global_cells == b.global_cells);
    CHECK(a.local_cells == b.local_cells);
    CHECK(a.statuses == b.statuses);
    CHECK(a.costs == b.costs);
    REQUIRE(a.paths.size() == b.paths.size());
    for (std::size_t i = 0; i < a.paths.size(); ++i) {
        REQUIRE(a.paths[i].size() == b.paths[i].size());
        for (std::size_t k = 0; k < a.paths[i].size(); ++k) {
            CHECK(a.paths[i][k].position == b.paths[i][k].position);
            CHECK(a.paths[i][k].yaw == b.paths[i][k].yaw);
        }
    }
    REQUIRE(a.commands.size() == b.commands.size());
    for (std::size_t i = 0; i < a.commands.size(); ++i) {
        CHECK(a.commands[i].vx == b.commands[i].vx);
        CHECK(a.commands[i].vy == b.commands[i].vy);
        CHECK(a.commands[i].wz == b.commands[i].wz);
    }
}

}  // namespace

TEST_CASE("two planners and two layered costmaps on two threads equal the sequential run") {
    const Outcome seq_a = work(1), seq_b = work(2);
    REQUIRE(seq_a.statuses.size() == 6);
    int ok = 0;
    for (const auto s : seq_a.statuses) ok += s == en::planning::PlanStatus::ok;
    CHECK(ok >= 1);  // the comparison covers real plans and DWA commands
    for (int round = 0; round < 3; ++round) {
        Outcome par_a, par_b;
        std::thread ta([&] { par_a = work(1); });
        std::thread tb([&] { par_b = work(2); });
        ta.join();
        tb.join();
        check_equal(seq_a, par_a);
        check_equal(seq_b, par_b);
    }
}

TEST_CASE("the same inputs on two threads give identical outcomes") {
    Outcome a, b;
    std::thread ta([&] { a = work(7); });
    std::thread tb([&] { b = work(7); });
    ta.join();
    tb.join();
    check_equal(a, b);
}
