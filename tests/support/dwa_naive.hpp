#pragma once
// A deliberately naive re-implementation of one DwaPlanner cycle, for the tests (an independent
// brute-force reference) and the benchmark (the peer): per-sample std::vector trajectories integrated with
// core::integrate step by step, every critic on every sample (no early rejection, no ordering), the
// distance fields by Dijkstra with std::priority_queue, and the footprint clearance by scanning the
// obstacle cells around each pose. It follows docs/dwa.md, not the planner's code. Oscillation locks are
// not modelled (compare against a fresh planner). The path walk is the simple one (no window growth for a
// path that leaves the window blocked); callers check `window` against the planner's.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "emonav/costmap.hpp"
#include "emonav/planning.hpp"

namespace emonav::test {

using Vec2Alias = core::Vec2;

struct NaiveDwaResult {
    bool found = false;
    bool goal_mode = false;
    core::Twist2 twist;
    planning::DwaCriticScores scores;
    costmap::CellWindow window;
    core::Vec2 local_goal = core::Vec2::Zero();
    std::size_t samples = 0;
};

namespace naive {

inline std::vector<double> samples(double lo, double hi, int n) {
    std::vector<double> v;
    if (lo >= hi) return {lo};
    const int count = std::max(2, n);
    for (int i = 0; i < count; ++i) v.push_back(i == count - 1 ? hi : lo + (hi - lo) * i / (count - 1));
    if (lo < 0.0 && hi > 0.0 && std::none_of(v.begin(), v.end(), [](double x) { return std::abs(x) < 1e-12; }))
        v.push_back(0.0);
    std::sort(v.begin(), v.end());
    return v;
}

inline void window_of(double cur, double acc, double T, double vmin, double vmax, double& lo, double& hi) {
    lo = std::max(vmin, cur - acc * T);
    hi = std::min(vmax, cur + acc * T);
    if (lo > hi) lo = hi = std::clamp(cur, vmin, vmax);
}

// Chamfer 5-7 geodesic distance by Dijkstra over `w`, blocked at cost >= 253, no corner cutting.
inline std::vector<std::int64_t> field(const costmap::Costmap2D& map, const costmap::CellWindow& w,
                                       const std::vector<std::pair<int, int>>& seeds, int block_from = 253) {
    const std::int64_t inf = std::numeric_limits<std::int64_t>::max();
    std::vector<std::int64_t> d(w.cell_count(), inf);
    auto idx = [&](int x, int y) { return static_cast<std::size_t>((y - w.min_y) * w.width() + (x - w.min_x)); };
    auto free_cell = [&](int x, int y) {
        return w.contains(x, y) && map.cost(static_cast<unsigned>(x), static_cast<unsigned>(y)) < block_from;
    };
    using Item = std::pair<std::int64_t, std::pair<int, int>>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    for (auto [x, y] : seeds)
        if (free_cell(x, y) && d[idx(x, y)] != 0) {
            d[idx(x, y)] = 0;
            q.push({0, {x, y}});
        }
    while (!q.empty()) {
        auto [dist, c] = q.top();
        q.pop();
        auto [x, y] = c;
        if (dist != d[idx(x, y)]) continue;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const int nx = x + dx, ny = y + dy;
                if (!free_cell(nx, ny)) continue;
                if (dx != 0 && dy != 0 && (!free_cell(x + dx, y) || !free_cell(x, y + dy))) continue;
                const std::int64_t nd = dist + ((dx != 0 && dy != 0) ? 7 : 5);
                if (nd < d[idx(nx, ny)]) {
                    d[idx(nx, ny)] = nd;
                    q.push({nd, {nx, ny}});
                }
            }
    }
    return d;
}

}  // namespace naive

/// One cycle of the DWA, naively. `goal` is the path's last pose.
inline NaiveDwaResult naive_dwa(const planning::DwaParams& p, const planning::DwaState& st, const planning::Path& path,
                                const costmap::Costmap2D& map) {
    NaiveDwaResult out;
    const double res = map.resolution();
    const core::Pose2& goal = path.poses.back();
    const double goal_dist = (goal.position - st.pose.position).norm();
    if (goal_dist <= p.xy_goal_tolerance) {
        out.goal_mode = true;
        return out;
    }
    const double T = p.control_period;
    double lx, hx, ly, hy, lw, hw;
    naive::window_of(st.velocity.vx, p.acc_lim_x, T, p.min_vel_x, p.max_vel_x, lx, hx);
    naive::window_of(st.velocity.vy, p.acc_lim_y, T, p.min_vel_y, p.max_vel_y, ly, hy);
    naive::window_of(st.velocity.wz, p.acc_lim_theta, T, -p.max_vel_theta, p.max_vel_theta, lw, hw);
    auto nearest0 = [](double lo, double hi) {
        return (lo <= 0 && hi >= 0) ? 0.0 : std::min(std::abs(lo), std::abs(hi));
    };
    double cap = p.max_vel_trans;
    if (p.slow_down_near_goal) cap = std::min(cap, std::sqrt(2.0 * std::min(p.acc_lim_x, p.acc_lim_y) * goal_dist));
    cap = std::max(cap, std::hypot(nearest0(lx, hx), nearest0(ly, hy))) + 1e-9;
    std::vector<core::Twist2> twists;
    double fastest = 0.0;
    for (double vx : naive::samples(lx, hx, p.vx_samples))
        for (double vy : naive::samples(ly, hy, p.vy_samples)) {
            const double speed = std::hypot(vx, vy);
            if (speed > cap) continue;
            for (double wz : naive::samples(lw, hw, p.vth_samples)) {
                if (speed + 1e-9 < p.min_vel_trans && std::abs(wz) + 1e-9 < p.min_vel_theta) continue;
                twists.push_back({vx, vy, wz});
                fastest = std::max(fastest, speed);
            }
        }
    out.samples = twists.size();
    if (twists.empty()) return out;

    costmap::Cell rc;
    map.world_to_map(st.pose.position, rc);
    const double reach = fastest * p.sim_time;
    const int half = std::max(static_cast<int>(std::ceil(p.field_radius / res)),
                              static_cast<int>(std::ceil((reach + p.forward_point_distance) / res)) + 2);
    const int cx = static_cast<int>(rc.x), cy = static_cast<int>(rc.y);
    const costmap::CellWindow w = map.clip({cx - half, cy - half, cx + half + 1, cy + half + 1});
    out.window = w;

    // Escape mode: the start's centre cell costs >= 253 or its footprint touches an obstacle.
    bool escape = false;
    {
        costmap::Cell c0;
        map.world_to_map(st.pose.position, c0);
        escape = map.cost(c0.x, c0.y) >= 253;
        const int r = static_cast<int>(std::ceil(p.footprint.circumscribed_radius() / res)) + 1;
        const double ri = p.footprint.inscribed_radius() / res + 1e-9;
        for (int y = int(c0.y) - r; y <= int(c0.y) + r; ++y)
            for (int x = int(c0.x) - r; x <= int(c0.x) + r; ++x) {
                if (!map.in_bounds(x, y)) continue;
                const auto v = map.cost(unsigned(x), unsigned(y));
                if (!(v == 254 || (p.unknown_is_obstacle && v == 255))) continue;
                if (std::pow(x - double(c0.x), 2) + std::pow(y - double(c0.y), 2) <= ri * ri) escape = true;
                if (p.footprint.shape() == core::Footprint::Shape::polygon &&
                    p.footprint.contains(st.pose.to_local(map.map_to_world(x, y))))
                    escape = true;
            }
    }
    const int block = escape ? 254 : 253;
    // Path walk: from the closest pose, half-cell steps, until the path first leaves the window.
    std::size_t closest = 0;
    for (std::size_t i = 0; i < path.size(); ++i)
        if ((path.poses[i].position - st.pose.position).squaredNorm() <
            (path.poses[closest].position - st.pose.position).squaredNorm())
            closest = i;
    std::vector<std::pair<int, int>> seeds;
    bool have_goal = false;
    core::Vec2 local_goal = st.pose.position;
    bool left = false;
    auto visit = [&](const core::Vec2& q) {
        long mx, my;
        map.world_to_map_unbounded(q, mx, my);
        if (!w.contains(static_cast<int>(mx), static_cast<int>(my))) {
            left = true;
            return;
        }
        if (map.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my)) < block) {
            seeds.push_back({static_cast<int>(mx), static_cast<int>(my)});
            have_goal = true;
            local_goal = q;
        }
    };
    visit(path.poses[closest].position);
    for (std::size_t i = closest; i + 1 < path.size() && !left; ++i) {
        const core::Vec2 a = path.poses[i].position, b = path.poses[i + 1].position;
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * res))));
        for (int k = 1; k <= pieces && !left; ++k) visit(a + (b - a) * (static_cast<double>(k) / pieces));
    }
    if (!have_goal) return out;
    out.local_goal = local_goal;
    core::Vec2 carrot = path.poses[closest].position;
    {
        double remaining = p.carrot_distance;
        for (std::size_t i = closest; i + 1 < path.size(); ++i) {
            const core::Vec2 a = path.poses[i].position, b = path.poses[i + 1].position;
            const double len = (b - a).norm();
            if (len >= remaining) {
                carrot = a + (b - a) * (len > 0 ? remaining / len : 0.0);
                break;
            }
            remaining -= len;
            carrot = b;
        }
    }
    long gx, gy;
    map.world_to_map_unbounded(local_goal, gx, gy);
    const auto path_field = naive::field(map, w, seeds, block);
    const auto goal_field = naive::field(map, w, {{static_cast<int>(gx), static_cast<int>(gy)}}, block);
    std::vector<std::pair<int, int>> exits;
    if (escape)
        for (int y = w.min_y; y < w.max_y; ++y)
            for (int x = w.min_x; x < w.max_x; ++x)
                if (map.cost(unsigned(x), unsigned(y)) < 253) exits.push_back({x, y});
    const auto exit_field = naive::field(map, w, exits, 254);
    // goal_front's target: the local goal pushed forward_point_distance along robot -> goal.
    const Vec2Alias to_goal = local_goal - st.pose.position;
    const Vec2Alias front = to_goal.norm() > 1e-9
                                ? Vec2Alias(local_goal + to_goal * (p.forward_point_distance / to_goal.norm()))
                                : local_goal;
    long fx0, fy0;
    map.world_to_map_unbounded(front, fx0, fy0);
    const bool front_free = w.contains(static_cast<int>(fx0), static_cast<int>(fy0)) &&
                            map.cost(static_cast<unsigned>(fx0), static_cast<unsigned>(fy0)) < block;
    const auto front_field =
        front_free ? naive::field(map, w, {{static_cast<int>(fx0), static_cast<int>(fy0)}}, block) : goal_field;
    auto lookup = [&](const std::vector<std::int64_t>& f, const core::Vec2& q) -> std::int64_t {
        long mx, my;
        map.world_to_map_unbounded(q, mx, my);
        if (!w.contains(static_cast<int>(mx), static_cast<int>(my))) return -1;
        const std::int64_t v = f[static_cast<std::size_t>((my - w.min_y) * w.width() + (mx - w.min_x))];
        return v == std::numeric_limits<std::int64_t>::max() ? -1 : v;
    };

    // Footprint: obstacle cell centres within the footprint; the circle uses the pose's cell centre.
    const core::Footprint& fp = p.footprint;
    auto obstacle = [&](int x, int y) {
        const auto v = map.cost(static_cast<unsigned>(x), static_cast<unsigned>(y));
        return v == 254 || (p.unknown_is_obstacle && v == 255);
    };
    auto collides = [&](const core::Pose2& pose) {
        costmap::Cell c;
        map.world_to_map(pose.position, c);
        const int r = static_cast<int>(std::ceil(fp.circumscribed_radius() / res)) + 1;
        const double ri = fp.inscribed_radius() / res + 1e-9;
        for (int y = static_cast<int>(c.y) - r; y <= static_cast<int>(c.y) + r; ++y)
            for (int x = static_cast<int>(c.x) - r; x <= static_cast<int>(c.x) + r; ++x) {
                if (!map.in_bounds(x, y) || !obstacle(x, y)) continue;
                const double dx = x - static_cast<double>(c.x), dy = y - static_cast<double>(c.y);
                if (dx * dx + dy * dy <= ri * ri) return true;
                if (fp.shape() == core::Footprint::Shape::polygon && fp.contains(pose.to_local(map.map_to_world(x, y))))
                    return true;
            }
        return false;
    };
    auto clearance2 = [&](const core::Pose2& pose) {
        costmap::Cell c;
        map.world_to_map(pose.position, c);
        double best = 1e18;
        for (int y = w.min_y; y < w.max_y; ++y)
            for (int x = w.min_x; x < w.max_x; ++x)
                if (obstacle(x, y)) best = std::min(best, std::pow(x - double(c.x), 2) + std::pow(y - double(c.y), 2));
        return best;
    };
    auto bad = [&](const core::Pose2& pose, bool& off) {
        costmap::Cell c;
        off = !map.world_to_map(pose.position, c);
        if (off) return true;
        return map.cost(c.x, c.y) >= 253 || collides(pose);
    };

    const int steps = std::max(1, static_cast<int>(std::ceil(p.sim_time / p.sim_granularity - 1e-9)));
    const double dt = p.sim_time / steps;
    const double align = goal_dist <= p.forward_point_distance ? 0.0 : 1.0;
    const auto& wt = p.weights;
    double best_total = std::numeric_limits<double>::infinity();
    for (const core::Twist2& tw : twists) {
        std::vector<core::Pose2> traj;  // a fresh vector per sample, on purpose
        core::Pose2 pose = st.pose;
        for (int k = 0; k <= steps; ++k) {
            traj.push_back(pose);
            pose = core::integrate(pose, tw, dt);
        }
        // Admissibility and the obstacle / escape terms.
        bool ok = true, exited = !escape;
        double max_cost = 0.0, escape_time = 0.0, prev_d2 = 0.0;
        std::int64_t start_depth = 0, prev_depth = 0, least_depth = 0;
        for (int k = 0; k <= steps && ok; ++k) {
            bool off = false;
            const bool b = bad(traj[static_cast<std::size_t>(k)], off);
            if (off) {
                ok = false;
                break;
            }
            costmap::Cell c;
            map.world_to_map(traj[static_cast<std::size_t>(k)].position, c);
            const double cost = map.cost(c.x, c.y);
            if (exited) {
                if (b) ok = false;
                else max_cost = std::max(max_cost, cost);
            } else if (!b) {
                exited = true;
                escape_time = k * dt;
                max_cost = cost;
            } else {
                const bool col = collides(traj[static_cast<std::size_t>(k)]);
                const double d2 = clearance2(traj[static_cast<std::size_t>(k)]);
                if (col && k > 0 && d2 < prev_d2) ok = false;
                const std::int64_t depth = lookup(exit_field, traj[static_cast<std::size_t>(k)].position);
                if (k == 0) start_depth = least_depth = depth;
                if (depth < 0 || depth > least_depth + 5) ok = false;
                least_depth = std::min(least_depth, depth);
                prev_depth = depth;
            }
            if (!exited) prev_d2 = clearance2(traj[static_cast<std::size_t>(k)]);
        }
        if (ok && !exited) {
            if (prev_depth >= start_depth) ok = false;
            else escape_time = p.sim_time + prev_depth * res / 5.0 / p.max_vel_trans;
        }
        const core::Pose2 end = core::integrate(st.pose, tw, p.sim_time);
        const std::int64_t pd = lookup(path_field, end.position), gd = lookup(goal_field, end.position);
        if (pd < 0 || gd < 0) ok = false;
        if (!ok) continue;
        const core::Vec2 fwd =
            end.position + p.forward_point_distance * core::Vec2(std::cos(end.yaw), std::sin(end.yaw));
        const std::int64_t pf = lookup(path_field, fwd), gf = lookup(front_field, fwd);
        planning::DwaCriticScores s;
        s.path_distance = pd * res / 5.0;
        s.goal_distance = gd * res / 5.0;
        s.path_alignment = pf < 0 ? s.path_distance + p.forward_point_distance : pf * res / 5.0;
        s.goal_heading = gf < 0 ? s.goal_distance + p.forward_point_distance : gf * res / 5.0;
        s.progress = (end.position - carrot).norm();
        s.twirling = std::abs(tw.wz);
        s.obstacle = max_cost;
        s.escape = escape_time;
        s.total = wt.path_distance * s.path_distance + align * wt.path_alignment * s.path_alignment +
                  wt.goal_distance * s.goal_distance + wt.goal_heading * s.goal_heading + wt.progress * s.progress +
                  wt.twirling * s.twirling + wt.obstacle * s.obstacle + wt.escape * s.escape;
        if (s.total < best_total) {
            best_total = s.total;
            out.found = true;
            out.twist = tw;
            out.scores = s;
        }
    }
    return out;
}

}  // namespace emonav::test
