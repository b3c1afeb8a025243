// navfn's overflow case: on 6000 x 6000 its fixed 10,000-entry buffers drop cells (910 reachable cells left
// without a potential). Here every reachable cell must get its value. Mostly free space keeps it fast
// enough for the sanitizer build (two sweeps of 36 M cells).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "emonav/planning.hpp"

using namespace emonav;
using namespace emonav::planning;

TEST_CASE("Dijkstra on a 6000 x 6000 map reaches every reachable cell") {
    const unsigned n = 6000;
    costmap::Costmap2D map(n, n, 0.05, core::Vec2(0.0, 0.0));
    // A closed lethal ring (cells 5900..5910) around the goal cell (5905, 5905).
    for (unsigned i = 5900; i <= 5910; ++i) {
        map.set_cost(i, 5900, costmap::cost::lethal);
        map.set_cost(i, 5910, costmap::cost::lethal);
        map.set_cost(5900, i, costmap::cost::lethal);
        map.set_cost(5910, i, costmap::cost::lethal);
    }
    const core::Pose2 start(map.map_to_world(0, 0), 0.0);

    // Corner to corner (A*: same exact cost, fewer expansions): the diagonal.
    DijkstraParams astar_params;
    astar_params.use_astar = true;
    DijkstraPlanner astar(astar_params);
    const PlanResult diag = astar.plan(map, start, core::Pose2(map.map_to_world(n - 1, 0), 0.0));
    REQUIRE(diag.status == PlanStatus::ok);
    CHECK(diag.cost == Approx(50.0 * (n - 1)).epsilon(1e-9));
    CHECK(diag.length_m == Approx((n - 1) * 0.05).epsilon(1e-9));

    // The goal is enclosed: the search sweeps the whole outside and reports no_path.
    DijkstraPlanner planner;
    const PlanResult r = planner.plan(map, start, core::Pose2(map.map_to_world(5905, 5905), 0.0));
    CHECK(r.status == PlanStatus::no_path);
    const std::size_t ring = 4 * 10, inside = 9 * 9;
    const std::size_t reachable = static_cast<std::size_t>(n) * n - ring - inside;
    CHECK(r.expanded == reachable);
    std::size_t finite = 0, wrong = 0;
    for (unsigned y = 0; y < n; ++y) {
        for (unsigned x = 0; x < n; ++x) {
            const double p = planner.potential(x, y);
            if (p == std::numeric_limits<double>::infinity()) continue;
            ++finite;
            // Away from the ring the optimum is the octile distance (to rounding, 1e-9 relative).
            if (x < 5890 || y < 5890) {
                const double dx = x, dy = y;
                const double octile = 50.0 * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
                if (std::fabs(p - octile) > 1e-9 * octile + 1e-9) ++wrong;
            }
        }
    }
    CHECK(finite == reachable);
    CHECK(wrong == 0);
    CHECK(planner.potential(n - 1, n - 1) < std::numeric_limits<double>::infinity());
    CHECK(planner.potential(5905, 5905) == std::numeric_limits<double>::infinity());
}
