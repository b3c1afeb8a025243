// Inline definitions of emonav/planning/dijkstra_planner.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/planning/dijkstra_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/planning/detail/grid_segment.hpp"

namespace emonav::planning {
namespace detail {

inline constexpr double kSqrt2 = 1.41421356237309504880;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// A 32-bit fold of a potential's bits: the queue's staleness key.
EMONAV_INLINE std::uint32_t fingerprint(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return static_cast<std::uint32_t>(bits ^ (bits >> 32));
}

EMONAV_INLINE std::size_t next_pow2(std::size_t v) {
    std::size_t p = 1;
    while (p < v) p <<= 1;
    return p;
}

}  // namespace detail

EMONAV_INLINE std::string_view to_string(PlanStatus status) {
    switch (status) {
        case PlanStatus::ok: return "ok";
        case PlanStatus::start_off_map: return "start_off_map";
        case PlanStatus::goal_off_map: return "goal_off_map";
        case PlanStatus::start_in_obstacle: return "start_in_obstacle";
        case PlanStatus::goal_in_obstacle: return "goal_in_obstacle";
        case PlanStatus::no_path: return "no_path";
        case PlanStatus::invalid_input: return "invalid_input";
    }
    return "unknown";
}

EMONAV_INLINE void DijkstraParams::validate() const {
    constexpr std::string_view where = "DijkstraParams";
    require(std::isfinite(neutral_cost) && neutral_cost > 0.0, where, "neutral_cost", neutral_cost,
            "must be finite and > 0");
    require(std::isfinite(cost_factor) && cost_factor >= 0.0, where, "cost_factor", cost_factor,
            "must be finite and >= 0");
    require(std::isfinite(unknown_cost) && unknown_cost > 0.0, where, "unknown_cost", unknown_cost,
            "must be finite and > 0");
    require(std::isfinite(tolerance_m) && tolerance_m >= 0.0, where, "tolerance_m", tolerance_m,
            "must be finite and >= 0");
    require(std::isfinite(smoothing_cost_tolerance) && smoothing_cost_tolerance >= 0.0, where,
            "smoothing_cost_tolerance", smoothing_cost_tolerance, "must be finite and >= 0");
    require(std::isfinite(pose_spacing_cells) && pose_spacing_cells >= 0.0, where, "pose_spacing_cells",
            pose_spacing_cells, "must be finite and >= 0");
}

EMONAV_INLINE DijkstraPlanner::DijkstraPlanner(const DijkstraParams& params) {
    params.validate();
    params_ = params;
    rebuild_lut();
}

EMONAV_INLINE void DijkstraPlanner::set_params(const DijkstraParams& params) {
    params.validate();
    params_ = params;
    rebuild_lut();
}

EMONAV_INLINE void DijkstraPlanner::rebuild_lut() {
    min_cell_cost_ = detail::kInf;
    max_cell_cost_ = 0.0;
    for (int v = 0; v < 256; ++v) {
        double c = -1.0;
        if (v < costmap::cost::inscribed) {
            c = params_.neutral_cost + params_.cost_factor * v;
        } else if (v == costmap::cost::unknown && params_.allow_unknown) {
            c = params_.unknown_cost;
        }
        cost_lut_[v] = c;
        half_cost_lut_[v] = c >= 0.0 ? 0.5 * c : -1.0;
        half_f_[v] = half_cost_lut_[v];
        if (c >= 0.0) {
            min_cell_cost_ = std::min(min_cell_cost_, c);
            max_cell_cost_ = std::max(max_cell_cost_, c);
        }
    }
    // Bucket width = min edge cost = min_cell_cost_. A Dijkstra edge spans at most sqrt(2) max / min buckets;
    // an A* edge changes f = g + h by at most sqrt(2) (max + min).
    const auto span =
        static_cast<std::size_t>(std::ceil(detail::kSqrt2 * (max_cell_cost_ + min_cell_cost_) / min_cell_cost_)) + 2;
    const std::size_t count = detail::next_pow2(span);
    if (buckets_.size() != count) buckets_.assign(count, {});
    if (dial_buckets_.size() != count) dial_buckets_.assign(count, {});
}

EMONAV_INLINE void DijkstraPlanner::prepare_grid(const costmap::Costmap2D& costmap) {
    nx_ = costmap.size_x();
    ny_ = costmap.size_y();
    stride_ = static_cast<std::size_t>(nx_) + 2;
    const std::size_t total = stride_ * (static_cast<std::size_t>(ny_) + 2);
    cells_ = total;
    // The potentials start at +infinity. assign() writes a new block once; resize() would zero it first.
    const std::size_t words = total + (total + sizeof(Potential) - 1) / sizeof(Potential);
    if (scratch_.size() != words) {
        scratch_.assign(words, detail::kInf);
    } else {
        std::fill_n(potential_data(), total, detail::kInf);
    }
    // A bucket holds one band of the search front (plus stale entries): reserve a few map perimeters, so
    // that replanning on a map whose costs change (people moving) rarely has to grow a bucket.
    const std::size_t band = 4 * (static_cast<std::size_t>(nx_) + ny_) + 64;
    if (params_.use_astar) {
        for (auto& b : buckets_) b.reserve(band);
    } else {
        for (auto& b : dial_buckets_) b.reserve(band);
    }
    std::uint8_t* grid = grid_data();
    std::memset(grid, costmap::cost::lethal, stride_);
    std::memset(grid + total - stride_, costmap::cost::lethal, stride_);
    const std::uint8_t* src = costmap.data();
    for (std::size_t y = 0; y < ny_; ++y) {
        std::uint8_t* row = grid + (y + 1) * stride_;
        row[0] = costmap::cost::lethal;
        std::memcpy(row + 1, src + y * nx_, nx_);
        row[nx_ + 1] = costmap::cost::lethal;
    }
    have_potentials_ = true;
}

EMONAV_INLINE double DijkstraPlanner::potential(unsigned mx, unsigned my) const {
    if (!have_potentials_ || mx >= nx_ || my >= ny_) return detail::kInf;
    return static_cast<double>(potential_data()[(static_cast<std::size_t>(my) + 1) * stride_ + mx + 1]);
}

// Dijkstra with Dinitz's bucket rule: buckets of width w = the smallest edge cost. A cell taken from bucket
// k has a potential in [k w, (k+1) w); relaxing any edge from it lands in bucket k+1 or later, so no cell of
// bucket k can improve another one: all of them are final and the order inside a bucket does not matter.
//
// A bucket holds bare cell indices, at most one per cell: a relaxation pushes the cell only when its
// potential moves to another bucket (from infinity, or from a later bucket). A lower potential inside the
// same bucket needs no entry, since the one there reads the potential when it is taken. An entry whose
// cell has since moved to an earlier bucket was expanded there and is skipped. So every reachable cell is
// expanded exactly once and an entry is 4 bytes.
EMONAV_INLINE bool DijkstraPlanner::search_dijkstra(std::size_t start, std::size_t target, bool stop_at_target) {
    for (auto& b : dial_buckets_) b.clear();
    const std::size_t mask = dial_buckets_.size() - 1;
    const double inv_width = 1.0 / min_cell_cost_;
    const bool cut = params_.allow_corner_cutting;
    const std::ptrdiff_t s = static_cast<std::ptrdiff_t>(stride_);
    double* pot = potential_data();
    const std::uint8_t* grid = grid_data();
    const double* half = half_f_;
    std::vector<std::uint32_t>* ring = dial_buckets_.data();

    if (!stop_at_target) target = cells_;  // never a cell index
    pot[start] = 0.0;
    ring[0].push_back(static_cast<std::uint32_t>(start));
    std::size_t pending = 1;
    std::size_t expanded = 0;
    bool found = false;

    auto relax = [&](std::size_t v, double nd) {
        const double old = pot[v];
        if (nd < old) {
            pot[v] = nd;
            const auto b = static_cast<std::size_t>(nd * inv_width);
            // old * inv_width >= b + 1 <=> the old potential lay in a later bucket (or was +infinity).
            if (old * inv_width >= static_cast<double>(b + 1)) {
                ring[b & mask].push_back(static_cast<std::uint32_t>(v));
                ++pending;
            }
        }
    };

    for (std::size_t k = 0; pending > 0 && !found; ++k) {
        std::vector<std::uint32_t>& bucket = ring[k & mask];
        // Index loop: a push rounded into this very bucket (possible only at rounding level) is still seen.
        for (std::size_t i = 0; i < bucket.size(); ++i) {
            const std::size_t u = bucket[i];
            const double du = pot[u];
            if (static_cast<std::size_t>(du * inv_width) != k) continue;  // expanded in an earlier bucket
            ++expanded;
            if (u == target) {
                found = true;
                break;
            }
            const double hu = half[grid[u]];
            const double he = half[grid[u + 1]];
            const double hw = half[grid[u - 1]];
            const double hn = half[grid[u + s]];
            const double hs = half[grid[u - s]];
            if (he > 0.0) relax(u + 1, du + (hu + he));
            if (hw > 0.0) relax(u - 1, du + (hu + hw));
            if (hn > 0.0) relax(u + s, du + (hu + hn));
            if (hs > 0.0) relax(u - s, du + (hu + hs));
            // A diagonal move needs both orthogonal neighbours traversable (unless corners may be cut).
            const double hne = half[grid[u + s + 1]];
            const double hnw = half[grid[u + s - 1]];
            const double hse = half[grid[u - s + 1]];
            const double hsw = half[grid[u - s - 1]];
            if (hne > 0.0 && (cut || (hn > 0.0 && he > 0.0))) relax(u + s + 1, du + detail::kSqrt2 * (hu + hne));
            if (hnw > 0.0 && (cut || (hn > 0.0 && hw > 0.0))) relax(u + s - 1, du + detail::kSqrt2 * (hu + hnw));
            if (hse > 0.0 && (cut || (hs > 0.0 && he > 0.0))) relax(u - s + 1, du + detail::kSqrt2 * (hu + hse));
            if (hsw > 0.0 && (cut || (hs > 0.0 && hw > 0.0))) relax(u - s - 1, du + detail::kSqrt2 * (hu + hsw));
        }
        if (!found) {
            pending -= bucket.size();
            bucket.clear();
        }
    }
    expanded_ = expanded;
    return found;
}

// A* with the octile heuristic scaled by the cheapest cell cost (admissible and consistent: an orthogonal
// edge costs at least min_c, a diagonal one at least sqrt(2) min_c), on a bucket queue keyed by
// f = g + h (bucket width min_c), each bucket worked as a stack. Inside a bucket a cell may be expanded
// before its potential is final; it is then improved, pushed and expanded again (label correcting). The
// search stops once the target's potential is at most the lower f bound of the current bucket: every
// remaining path through an unexpanded cell costs at least that, so the target's potential is optimal.
EMONAV_INLINE bool DijkstraPlanner::search_astar(std::size_t start, std::size_t target) {
    for (auto& b : buckets_) b.clear();
    const std::size_t mask = buckets_.size() - 1;
    const bool cut = params_.allow_corner_cutting;
    const std::ptrdiff_t s = static_cast<std::ptrdiff_t>(stride_);
    double* pot = potential_data();
    const std::uint8_t* grid = grid_data();
    const double* half = half_f_;
    const double width = static_cast<double>(min_cell_cost_);
    const double inv_width = 1.0 / width;
    // Scaled down by 1e-9 so that rounding never lets it exceed the true remaining cost.
    const double hscale = width * (1.0 - 1e-9);
    const auto stride32 = static_cast<std::uint32_t>(stride_);
    const long tx = static_cast<long>(target % stride_);
    const long ty = static_cast<long>(target / stride_);
    auto heuristic = [&](long x, long y) {
        const double ddx = static_cast<double>(std::labs(x - tx));
        const double ddy = static_cast<double>(std::labs(y - ty));
        return hscale * (std::max(ddx, ddy) + (detail::kSqrt2 - 1.0) * std::min(ddx, ddy));
    };

    pot[start] = 0.0;
    const double h0 = heuristic(static_cast<long>(start % stride_), static_cast<long>(start / stride_));
    std::size_t k = static_cast<std::size_t>(h0 * inv_width);
    buckets_[k & mask].push_back({detail::fingerprint(0.0), static_cast<std::uint32_t>(start)});
    std::size_t pending = 1;
    std::size_t expanded = 0;
    for (; pending > 0; ++k) {
        if (pot[target] <= static_cast<double>(k) * width) break;  // nothing left can improve the target
        auto& bucket = buckets_[k & mask];
        while (!bucket.empty()) {
            const BucketEntry e = bucket.back();
            bucket.pop_back();
            --pending;
            const std::size_t u = e.cell;
            const double du = pot[u];
            if (detail::fingerprint(du) != e.key) continue;  // stale
            ++expanded;
            const auto u32 = static_cast<std::uint32_t>(u);
            const long ux = static_cast<long>(u32 % stride32);
            const long uy = static_cast<long>(u32 / stride32);
            const double hu = half[grid[u]];
            auto relax = [&](std::ptrdiff_t off, long ox, long oy, double w) {
                const std::size_t v = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(u) + off);
                const double nd = du + w;
                if (nd < pot[v]) {
                    pot[v] = nd;
                    const double f = nd + heuristic(ux + ox, uy + oy);
                    // Rounding may place f a hair below the current bucket: keep it in the current one.
                    const std::size_t kb = std::max(k, static_cast<std::size_t>(f * inv_width));
                    buckets_[kb & mask].push_back({detail::fingerprint(nd), static_cast<std::uint32_t>(v)});
                    ++pending;
                }
            };
            const double he = half[grid[u + 1]];
            const double hw = half[grid[u - 1]];
            const double hn = half[grid[u + s]];
            const double hs = half[grid[u - s]];
            if (he > 0.0) relax(1, 1, 0, hu + he);
            if (hw > 0.0) relax(-1, -1, 0, hu + hw);
            if (hn > 0.0) relax(s, 0, 1, hu + hn);
            if (hs > 0.0) relax(-s, 0, -1, hu + hs);
            const double hne = half[grid[u + s + 1]];
            const double hnw = half[grid[u + s - 1]];
            const double hse = half[grid[u - s + 1]];
            const double hsw = half[grid[u - s - 1]];
            if (hne > 0.0 && (cut || (hn > 0.0 && he > 0.0))) relax(s + 1, 1, 1, detail::kSqrt2 * (hu + hne));
            if (hnw > 0.0 && (cut || (hn > 0.0 && hw > 0.0))) relax(s - 1, -1, 1, detail::kSqrt2 * (hu + hnw));
            if (hse > 0.0 && (cut || (hs > 0.0 && he > 0.0))) relax(-s + 1, 1, -1, detail::kSqrt2 * (hu + hse));
            if (hsw > 0.0 && (cut || (hs > 0.0 && hw > 0.0))) relax(-s - 1, -1, -1, detail::kSqrt2 * (hu + hsw));
        }
    }
    expanded_ = expanded;
    return pot[target] < detail::kInf;
}

// Walks from `end` down the potential to the start: each step goes to the neighbour u (over an edge of the
// graph) minimising pot[u] + w(u, v), which for an expanded cell is its optimal predecessor.
EMONAV_INLINE void DijkstraPlanner::extract_cell_path(std::size_t end) {
    cell_path_.clear();
    const bool cut = params_.allow_corner_cutting;
    const std::ptrdiff_t s = static_cast<std::ptrdiff_t>(stride_);
    const double* pot = potential_data();
    const std::uint8_t* grid = grid_data();
    const double* half = half_f_;
    std::size_t v = end;
    cell_path_.push_back(static_cast<std::uint32_t>(v));
    const std::size_t max_steps = cells_;
    for (std::size_t step = 0; pot[v] > 0.0 && step < max_steps; ++step) {
        const double hv = half[grid[v]];
        const double he = half[grid[v + 1]];
        const double hw = half[grid[v - 1]];
        const double hn = half[grid[v + s]];
        const double hs = half[grid[v - s]];
        std::size_t best = v;
        double best_value = pot[v];
        auto consider = [&](std::ptrdiff_t off, double hu, double len) {
            if (hu < 0.0) return;
            const std::size_t u = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + off);
            const double value = pot[u] + len * (hu + hv);
            if (value < best_value || (best == v && value <= best_value)) {
                best_value = value;
                best = u;
            }
        };
        consider(1, he, 1.0);
        consider(-1, hw, 1.0);
        consider(s, hn, 1.0);
        consider(-s, hs, 1.0);
        if (cut || (hn > 0.0 && he > 0.0)) consider(s + 1, half[grid[v + s + 1]], detail::kSqrt2);
        if (cut || (hn > 0.0 && hw > 0.0)) consider(s - 1, half[grid[v + s - 1]], detail::kSqrt2);
        if (cut || (hs > 0.0 && he > 0.0)) consider(-s + 1, half[grid[v - s + 1]], detail::kSqrt2);
        if (cut || (hs > 0.0 && hw > 0.0)) consider(-s - 1, half[grid[v - s - 1]], detail::kSqrt2);
        if (best == v || !(pot[best] < pot[v])) break;  // cannot happen for an expanded cell; guards a loop
        v = best;
        cell_path_.push_back(static_cast<std::uint32_t>(v));
    }
    std::reverse(cell_path_.begin(), cell_path_.end());
}

EMONAV_INLINE PlanResult DijkstraPlanner::plan(const costmap::Costmap2D& costmap, const core::Pose2& start,
                                               const core::Pose2& goal) {
    PlanResult result;
    plan(costmap, start, goal, result);
    return result;
}

EMONAV_INLINE void DijkstraPlanner::plan(const costmap::Costmap2D& costmap, const core::Pose2& start,
                                         const core::Pose2& goal, PlanResult& result) {
    start.validate("DijkstraPlanner::plan start");
    goal.validate("DijkstraPlanner::plan goal");
    const auto t0 = std::chrono::steady_clock::now();
    auto finish = [&](PlanStatus status) {
        result.status = status;
        if (status != PlanStatus::ok) {
            result.path.poses.clear();
            result.length_m = 0.0;
            result.cost = 0.0;
            result.path_cost = 0.0;
        }
        result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    result.expanded = 0;
    result.end_cell = {};
    if (costmap.cell_count() == 0) return finish(PlanStatus::invalid_input);
    costmap::Cell sc, gc;
    if (!costmap.world_to_map(start.position, sc)) return finish(PlanStatus::start_off_map);
    if (!costmap.world_to_map(goal.position, gc)) return finish(PlanStatus::goal_off_map);
    if (cost_lut_[costmap.cost(sc.x, sc.y)] < 0.0) return finish(PlanStatus::start_in_obstacle);
    const bool goal_free = cost_lut_[costmap.cost(gc.x, gc.y)] >= 0.0;
    if (!goal_free && params_.tolerance_m <= 0.0) return finish(PlanStatus::goal_in_obstacle);

    prepare_grid(costmap);
    auto padded = [&](unsigned x, unsigned y) { return (static_cast<std::size_t>(y) + 1) * stride_ + x + 1; };
    const std::size_t start_idx = padded(sc.x, sc.y);
    const std::size_t goal_idx = padded(gc.x, gc.y);

    // Cells within tolerance, nearest centre first (the goal cell itself first when traversable).
    candidates_.clear();
    if (goal_free) candidates_.push_back(static_cast<std::uint32_t>(goal_idx));
    if (params_.tolerance_m > 0.0) {
        const double res = costmap.resolution();
        const long r = static_cast<long>(std::ceil(params_.tolerance_m / res)) + 1;
        const double tol2 = params_.tolerance_m * params_.tolerance_m;
        const std::size_t first_extra = candidates_.size();
        for (long y = static_cast<long>(gc.y) - r; y <= static_cast<long>(gc.y) + r; ++y) {
            for (long x = static_cast<long>(gc.x) - r; x <= static_cast<long>(gc.x) + r; ++x) {
                if (!costmap.in_bounds(x, y)) continue;
                if (cost_lut_[costmap.cost(x, y)] < 0.0) continue;
                const std::size_t idx = padded(static_cast<unsigned>(x), static_cast<unsigned>(y));
                if (idx == goal_idx) continue;
                if ((costmap.map_to_world(x, y) - goal.position).squaredNorm() <= tol2)
                    candidates_.push_back(static_cast<std::uint32_t>(idx));
            }
        }
        auto dist2 = [&](std::uint32_t idx) {
            const long x = static_cast<long>(idx % stride_) - 1;
            const long y = static_cast<long>(idx / stride_) - 1;
            return (costmap.map_to_world(x, y) - goal.position).squaredNorm();
        };
        std::sort(candidates_.begin() + static_cast<std::ptrdiff_t>(first_extra), candidates_.end(),
                  [&](std::uint32_t a, std::uint32_t b) {
                      const double da = dist2(a), db = dist2(b);
                      return da < db || (da == db && a < b);
                  });
    }
    if (candidates_.empty()) return finish(PlanStatus::goal_in_obstacle);

    const std::size_t target = candidates_.front();
    const bool reached = params_.use_astar ? search_astar(start_idx, target) : search_dijkstra(start_idx, target, true);
    result.expanded = expanded_;
    std::size_t end = target;
    if (!reached) {
        // The search exhausted the start's component: every finite potential is final.
        end = cells_;
        for (std::uint32_t c : candidates_) {
            if (potential_data()[c] < detail::kInf) {
                end = c;
                break;
            }
        }
        if (end == cells_) return finish(goal_free ? PlanStatus::no_path : PlanStatus::goal_in_obstacle);
    }
    const unsigned ex = static_cast<unsigned>(end % stride_ - 1);
    const unsigned ey = static_cast<unsigned>(end / stride_ - 1);
    result.end_cell = {ex, ey};
    extract_cell_path(end);
    const core::Vec2 end_point = end == goal_idx ? goal.position : costmap.map_to_world(ex, ey);
    build_path(costmap, start, goal, end_point, result);
    finish(PlanStatus::ok);
}

EMONAV_INLINE double DijkstraPlanner::path_cost(const costmap::Costmap2D& costmap, const core::Vec2& from,
                                                const Path& path, std::size_t first) const {
    constexpr double kBlocked = std::numeric_limits<double>::infinity();
    if (first >= path.poses.size() || !from.allFinite()) return kBlocked;
    const bool corners = !params_.allow_corner_cutting;
    double total = 0.0;
    core::Vec2 previous = from;
    for (std::size_t i = first; i < path.poses.size(); ++i) {
        const core::Vec2& next = path.poses[i].position;
        double c = 0.0;
        if (!next.allFinite() || !detail::segment_cost(costmap, cost_lut_, previous, next, corners, c)) return kBlocked;
        total += c;
        previous = next;
    }
    return total;
}

}  // namespace emonav::planning
