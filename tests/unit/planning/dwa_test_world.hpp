#pragma once
// Test doubles for the DWA tests: painting costs into a Costmap2D (obstacles, an inflation-like
// gradient, a person's zone), a tiny 8-connected grid search for a global path, and a robot model that
// executes the commands.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "emonav/costmap.hpp"
#include "emonav/planning.hpp"

namespace dwa_test {

namespace en = emonav;
using en::core::Pose2;
using en::core::Twist2;
using en::core::Vec2;
using en::costmap::Costmap2D;

/// Paints `value` (max-combined) into every cell whose centre lies within `radius` of `c`.
inline void paint_disc(Costmap2D& map, const Vec2& c, double radius, std::uint8_t value) {
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x)
            if ((map.map_to_world(x, y) - c).norm() <= radius) map.set_cost(x, y, std::max(map.cost(x, y), value));
}

/// A person's zone as the social layer paints it: >= 253 within the personal radius, then a ring whose
/// cost decays linearly from 252 to 0 over `ring` metres.
inline void paint_zone(Costmap2D& map, const Vec2& person, double radius, double ring = 0.5) {
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) {
            const double d = (map.map_to_world(x, y) - person).norm();
            std::uint8_t v = 0;
            if (d <= radius) v = 253;
            else if (d < radius + ring) v = static_cast<std::uint8_t>(252.0 * (1.0 - (d - radius) / ring));
            map.set_cost(x, y, std::max(map.cost(x, y), v));
        }
}

/// Inflation-like gradient around every lethal cell: 253 within `inscribed`, then decaying
/// 252 * exp(-k (d - inscribed)) out to `radius` (costmap_2d's InflationLayer shape).
inline void inflate(Costmap2D& map, double inscribed, double radius, double k = 5.0) {
    const Costmap2D copy = map;
    const int r = static_cast<int>(std::ceil(radius / map.resolution()));
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) {
            if (copy.cost(x, y) != en::costmap::cost::lethal) continue;
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx) {
                    const long nx = static_cast<long>(x) + dx, ny = static_cast<long>(y) + dy;
                    if (!map.in_bounds(nx, ny)) continue;
                    const double d = std::hypot(dx, dy) * map.resolution();
                    if (d > radius) continue;
                    std::uint8_t v =
                        d <= inscribed ? 253 : static_cast<std::uint8_t>(252.0 * std::exp(-k * (d - inscribed)));
                    if (d == 0.0) v = 254;
                    const auto ux = static_cast<unsigned>(nx), uy = static_cast<unsigned>(ny);
                    map.set_cost(ux, uy, std::max(map.cost(ux, uy), v));
                }
        }
}

/// Shortest 8-connected path over cells of cost < 253 (Dijkstra, octile weights), as poses at cell
/// centres with yaw along the travel direction; the last pose gets `goal_yaw`. Empty when unreachable.
inline en::planning::Path grid_path(const Costmap2D& map, const Vec2& start, const Vec2& goal, double goal_yaw) {
    en::costmap::Cell s, g;
    en::planning::Path path;
    if (!map.world_to_map(start, s) || !map.world_to_map(goal, g)) return path;
    const int w = static_cast<int>(map.size_x()), h = static_cast<int>(map.size_y());
    std::vector<double> d(static_cast<std::size_t>(w * h), std::numeric_limits<double>::infinity());
    std::vector<int> parent(static_cast<std::size_t>(w * h), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    const int si = static_cast<int>(s.y) * w + static_cast<int>(s.x),
              gi = static_cast<int>(g.y) * w + static_cast<int>(g.x);
    d[static_cast<std::size_t>(si)] = 0;
    q.push({0.0, si});
    while (!q.empty()) {
        auto [dist, i] = q.top();
        q.pop();
        if (dist > d[static_cast<std::size_t>(i)]) continue;
        if (i == gi) break;
        const int x = i % w, y = i / w;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy) continue;
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                if (map.cost(static_cast<unsigned>(nx), static_cast<unsigned>(ny)) >= 253) continue;
                const double nd = dist + ((dx && dy) ? std::sqrt(2.0) : 1.0);
                const int j = ny * w + nx;
                if (nd < d[static_cast<std::size_t>(j)]) {
                    d[static_cast<std::size_t>(j)] = nd;
                    parent[static_cast<std::size_t>(j)] = i;
                    q.push({nd, j});
                }
            }
    }
    if (parent[static_cast<std::size_t>(gi)] < 0 && gi != si) return path;
    std::deque<int> cells;
    for (int i = gi; i >= 0; i = parent[static_cast<std::size_t>(i)]) cells.push_front(i);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const Vec2 p = map.map_to_world(cells[k] % w, cells[k] / w);
        double yaw = goal_yaw;
        if (k + 1 < cells.size()) {
            const Vec2 q2 = map.map_to_world(cells[k + 1] % w, cells[k + 1] / w);
            yaw = std::atan2(q2.y() - p.y(), q2.x() - p.x());
        }
        path.poses.emplace_back(p, yaw);
    }
    return path;
}

/// Squared distance in cells from the cell containing `p` to the nearest lethal cell (brute force).
inline double lethal_clearance_cells2(const Costmap2D& map, const Vec2& p) {
    en::costmap::Cell c;
    if (!map.world_to_map(p, c)) return -1.0;
    double best = std::numeric_limits<double>::infinity();
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x)
            if (map.cost(x, y) == en::costmap::cost::lethal)
                best = std::min(best, std::pow(double(x) - c.x, 2) + std::pow(double(y) - c.y, 2));
    return best;
}

/// What a closed-loop run observed.
struct RunLog {
    en::planning::DwaStatus final_status = en::planning::DwaStatus::no_valid_trajectory;
    int cycles = 0;
    bool reached = false;
    double max_speed = 0.0, max_vx = -1e9, min_vx = 1e9, max_abs_vy = 0.0, max_abs_wz = 0.0;
    double max_dvx = 0.0, max_dvy = 0.0, max_dwz = 0.0;  // per control period
    std::vector<Pose2> poses;                            // robot pose at every cycle
    int non_ok_cycles = 0;
};

/// Runs the planner in closed loop with a robot that tracks each command exactly for one control period.
inline RunLog drive(en::planning::DwaPlanner& planner, const en::planning::Path& path, const Costmap2D& map, Pose2 pose,
                    int max_cycles) {
    RunLog log;
    Twist2 v;
    en::planning::DwaResult r;
    const double T = planner.params().control_period;
    for (int i = 0; i < max_cycles; ++i) {
        planner.compute({pose, v}, path, map, r);
        log.poses.push_back(pose);
        log.cycles = i + 1;
        log.final_status = r.status;
        const Twist2& c = r.cmd;
        log.max_speed = std::max(log.max_speed, c.speed());
        log.max_vx = std::max(log.max_vx, c.vx);
        log.min_vx = std::min(log.min_vx, c.vx);
        log.max_abs_vy = std::max(log.max_abs_vy, std::abs(c.vy));
        log.max_abs_wz = std::max(log.max_abs_wz, std::abs(c.wz));
        log.max_dvx = std::max(log.max_dvx, std::abs(c.vx - v.vx));
        log.max_dvy = std::max(log.max_dvy, std::abs(c.vy - v.vy));
        log.max_dwz = std::max(log.max_dwz, std::abs(c.wz - v.wz));
        if (r.status == en::planning::DwaStatus::goal_reached) {
            log.reached = true;
            break;
        }
        if (r.status != en::planning::DwaStatus::ok && r.status != en::planning::DwaStatus::rotating_to_goal)
            ++log.non_ok_cycles;
        // Sub-step the motion so that the logged path is checked between cycles too.
        for (int k = 0; k < 2; ++k) {
            pose = en::core::integrate(pose, c, T / 2);
            log.poses.push_back(pose);
        }
        v = c;
    }
    return log;
}

}  // namespace dwa_test
