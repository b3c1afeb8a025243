#pragma once
// A textbook Dijkstra (std::priority_queue, lazy deletion, bounds-checked 8-neighbourhood) over the same
// graph as DijkstraPlanner, written independently for the tests: edge (a, b) costs len * (c(a) + c(b)) / 2,
// a diagonal move needs both orthogonal neighbours traversable unless corner cutting is allowed.
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "emonav/costmap/costmap2d.hpp"

namespace emonav::test {

/// Potentials from (sx, sy) to every cell (+inf when unreachable); `cell_cost(v)` < 0 marks non-traversable.
inline std::vector<double> reference_potentials(const costmap::Costmap2D& map,
                                                const std::function<double(std::uint8_t)>& cell_cost, unsigned sx,
                                                unsigned sy, bool corner_cutting) {
    const long nx = map.size_x(), ny = map.size_y();
    std::vector<double> dist(map.cell_count(), std::numeric_limits<double>::infinity());
    auto c = [&](long x, long y) { return map.in_bounds(x, y) ? cell_cost(map.cost(x, y)) : -1.0; };
    using Item = std::pair<double, long>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[sy * nx + sx] = 0.0;
    queue.push({0.0, sy * nx + sx});
    while (!queue.empty()) {
        const auto [d, i] = queue.top();
        queue.pop();
        if (d > dist[i]) continue;
        const long x = i % nx, y = i / nx;
        const double cu = c(x, y);
        for (long dy = -1; dy <= 1; ++dy) {
            for (long dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const double cv = c(x + dx, y + dy);
                if (cv < 0.0) continue;
                if (dx != 0 && dy != 0 && !corner_cutting && (c(x + dx, y) < 0.0 || c(x, y + dy) < 0.0)) continue;
                const double len = (dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0;
                const double nd = d + len * 0.5 * (cu + cv);
                const long j = (y + dy) * nx + (x + dx);
                if (nd < dist[j]) {
                    dist[j] = nd;
                    queue.push({nd, j});
                }
            }
        }
    }
    (void)ny;
    return dist;
}

}  // namespace emonav::test
