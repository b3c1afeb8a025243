// Global planner on the navfn reference grid (mt19937 seed 42, 5x5 lethal blocks on ~9.5% of the cells;
// start cell (10, 10), goal cell (N-10, N-10)): repeated plans with one planner (buffers reused) and the
// cold plan of `emonav plan` (one per process, on the grid saved as a map), against Boost.Graph's
// dijkstra_shortest_paths_no_color_map on the same 8-connected graph (compressed_sparse_row_graph, edge
// weights 1 and sqrt 2 = emonav's free-space costs / 50, no corner cutting, stopping at the goal), in the
// same run. navfn's measured figures on this grid (-O2: 30.8 / 146.5 / 845.6 ms total; interpolated path
// 1398.1 / 2820.3 / 5668.5 cells) are printed as the anchor.
#include <emonav/costmap/map_io.hpp>
#include <emonav/planning.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "harness.hpp"

#include <sys/resource.h>

#ifdef EMONAV_HAVE_BOOST_GRAPH
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths_no_color_map.hpp>
#endif

namespace {

namespace en = emonav;

/// Median wall time [ns] (as bench::median_ns) and median thread CPU time [ms] of `repeats` calls after one
/// warm-up. CPU time is what the figures in docs/performance.md quote when the shared machine is loaded:
/// it excludes the time the thread waits for a core.
struct Timing {
    double wall_ns;
    double cpu_ms;
};
template <typename F>
Timing time_calls(F&& f, int repeats) {
    f();
    std::vector<double> wall, cpu;
    for (int i = 0; i < repeats; ++i) {
        timespec c0{}, c1{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
        const auto t0 = std::chrono::steady_clock::now();
        f();
        const auto t1 = std::chrono::steady_clock::now();
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
        wall.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
        cpu.push_back(static_cast<double>(c1.tv_sec - c0.tv_sec) * 1e3 +
                      static_cast<double>(c1.tv_nsec - c0.tv_nsec) * 1e-6);
    }
    auto median = [](std::vector<double>& v) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    return {median(wall), median(cpu)};
}

/// The reference grid of costmap-planning.md section 7.2 (0 free, 254 lethal, row-major y * N + x).
std::vector<std::uint8_t> reference_grid(unsigned n) {
    std::vector<std::uint8_t> grid(static_cast<std::size_t>(n) * n, 0);
    std::mt19937 rng(42);
    const std::size_t blocks = (static_cast<std::size_t>(n) * n / 10) / 25;
    for (std::size_t b = 0; b < blocks; ++b) {
        const unsigned x = rng() % (n - 4);
        const unsigned y = rng() % (n - 4);
        for (unsigned dy = 0; dy < 5; ++dy)
            for (unsigned dx = 0; dx < 5; ++dx) grid[static_cast<std::size_t>(y + dy) * n + x + dx] = 254;
    }
    for (unsigned c : {10u, n - 10}) {
        for (unsigned y = c - 5; y <= c + 5; ++y)
            for (unsigned x = c - 5; x <= c + 5; ++x) grid[static_cast<std::size_t>(y) * n + x] = 0;
    }
    return grid;
}

/// `emonav plan --json` on `yaml` from (10, 10) to (n-10, n-10), once per process, `runs` times: the
/// median of the plan's own time_ms (the planner constructed and run once: every buffer is new memory)
/// and of the whole command's wall time (process start, map loading, inflation, plan, output) [ms].
/// Zero when the tool is not built.
struct ColdPlan {
    double plan_ms = 0.0;
    double command_ms = 0.0;
    double command_cpu_ms = 0.0;  ///< user + system CPU time of the whole command
};
ColdPlan cold_cli_plans(const std::string& yaml, unsigned n, int runs) {
    ColdPlan out;
#ifdef EMONAV_CLI_PATH
    std::vector<double> plan, command, command_cpu;
    auto children_cpu_ms = [] {
        rusage u{};
        getrusage(RUSAGE_CHILDREN, &u);
        return (static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
                static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3);
    };
    char cmd[1024];
    std::snprintf(cmd, sizeof cmd, "'%s' plan --map '%s' --start 10.5,10.5 --goal %u.5,%u.5 --json", EMONAV_CLI_PATH,
                  yaml.c_str(), n - 10, n - 10);
    for (int i = 0; i < runs; ++i) {
        const double cpu0 = children_cpu_ms();
        const auto t0 = std::chrono::steady_clock::now();
        FILE* p = popen(cmd, "r");
        if (p == nullptr) return out;
        std::string text;
        char buf[4096];
        for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, got);
        const int status = pclose(p);
        const auto t1 = std::chrono::steady_clock::now();
        const auto at = text.find("\"time_ms\":");
        if (status != 0 || at == std::string::npos) return out;
        plan.push_back(std::atof(text.c_str() + at + 10));
        command.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        command_cpu.push_back(children_cpu_ms() - cpu0);
    }
    std::sort(command_cpu.begin(), command_cpu.end());
    out.command_cpu_ms = command_cpu[command_cpu.size() / 2];
    std::sort(plan.begin(), plan.end());
    std::sort(command.begin(), command.end());
    out.plan_ms = plan[plan.size() / 2];
    out.command_ms = command[command.size() / 2];
#else
    (void)yaml;
    (void)n;
    (void)runs;
#endif
    return out;
}

struct Navfn {
    double total_ms;
    double path_cells;
};

#ifdef EMONAV_HAVE_BOOST_GRAPH
struct EdgeWeight {
    double w;
};
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, EdgeWeight, boost::no_property,
                                                 std::uint32_t, std::uint32_t>;
struct GoalReached {};
struct StopAtGoal : boost::default_dijkstra_visitor {
    std::uint32_t goal;
    explicit StopAtGoal(std::uint32_t g) : goal(g) {}
    template <typename V, typename G>
    void examine_vertex(V v, const G&) const {
        if (v == goal) throw GoalReached{};
    }
};

/// The 8-connected graph of the free cells (diagonals need both orthogonal neighbours free), CSR.
Graph build_graph(const std::vector<std::uint8_t>& grid, unsigned n) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    std::vector<EdgeWeight> weights;
    edges.reserve(static_cast<std::size_t>(n) * n * 8);
    weights.reserve(static_cast<std::size_t>(n) * n * 8);
    auto free_at = [&](long x, long y) {
        return x >= 0 && y >= 0 && x < static_cast<long>(n) && y < static_cast<long>(n) &&
               grid[static_cast<std::size_t>(y) * n + x] == 0;
    };
    for (long y = 0; y < static_cast<long>(n); ++y) {
        for (long x = 0; x < static_cast<long>(n); ++x) {
            if (!free_at(x, y)) continue;
            for (long dy = -1; dy <= 1; ++dy) {
                for (long dx = -1; dx <= 1; ++dx) {
                    if ((dx == 0 && dy == 0) || !free_at(x + dx, y + dy)) continue;
                    if (dx != 0 && dy != 0 && (!free_at(x + dx, y) || !free_at(x, y + dy))) continue;
                    edges.emplace_back(static_cast<std::uint32_t>(y * n + x),
                                       static_cast<std::uint32_t>((y + dy) * n + x + dx));
                    weights.push_back({dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0});
                }
            }
        }
    }
    return Graph(boost::edges_are_sorted, edges.begin(), edges.end(), weights.begin(),
                 static_cast<std::uint32_t>(static_cast<std::size_t>(n) * n));
}
#endif

void run(unsigned n, const std::vector<std::uint8_t>& grid, const en::bench::Options& options, int repeats,
         bool with_peer, const Navfn* navfn) {
    en::costmap::Costmap2D map(n, n, 1.0, en::core::Vec2(0.0, 0.0));
    std::copy(grid.begin(), grid.end(), map.data());
    const en::core::Pose2 start(map.map_to_world(10, 10), 0.0);
    const en::core::Pose2 goal(map.map_to_world(n - 10, n - 10), 0.0);
    std::size_t blocked = 0;
    for (auto v : grid) blocked += v != 0;

    en::planning::DijkstraPlanner planner;
    en::planning::PlanResult result;
    const Timing ours_t = time_calls([&] { planner.plan(map, start, goal, result); }, repeats);
    const double ours = ours_t.wall_ns;
    en::planning::DijkstraParams astar_params;
    astar_params.use_astar = true;
    en::planning::DijkstraPlanner astar(astar_params);
    en::planning::PlanResult astar_result;
    const Timing astar_t = time_calls([&] { astar.plan(map, start, goal, astar_result); }, repeats);
    const double ours_astar = astar_t.wall_ns;

    const std::string size = std::to_string(n);
    char extra[512];
    std::snprintf(extra, sizeof extra,
                  "status=%s cpu_ms=%.2f blocked=%zu path_cells=%.1f cost=%.2f cost_per_50=%.2f expanded=%zu",
                  std::string(en::planning::to_string(result.status)).c_str(), ours_t.cpu_ms, blocked, result.length_m,
                  result.cost, result.cost / 50.0, result.expanded);
    double peer = 0.0;
    std::string peer_extra;
#ifdef EMONAV_HAVE_BOOST_GRAPH
    if (with_peer) {
        const Graph g = build_graph(grid, n);
        const std::size_t nv = static_cast<std::size_t>(n) * n;
        std::vector<double> dist(nv);
        std::vector<std::uint32_t> pred(nv);
        const auto s = static_cast<std::uint32_t>(10 * n + 10);
        const auto t = static_cast<std::uint32_t>((n - 10) * n + (n - 10));
        auto solve = [&] {
            try {
                boost::dijkstra_shortest_paths_no_color_map(
                    g, s,
                    boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), get(boost::vertex_index, g)))
                        .distance_map(boost::make_iterator_property_map(dist.begin(), get(boost::vertex_index, g)))
                        .weight_map(get(&EdgeWeight::w, g))
                        .visitor(StopAtGoal(t)));
            } catch (const GoalReached&) {
            }
        };
        const Timing peer_t = time_calls(solve, std::max(1, repeats / 3));
        peer = peer_t.wall_ns;
        std::size_t cells = 1;
        for (std::uint32_t v = t; v != s && cells <= nv; v = pred[v]) ++cells;
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      " peer_cpu_ms=%.2f cpu_ratio=%.3f peer_cost=%.2f peer_path_cell_count=%zu cost_match=%d",
                      peer_t.cpu_ms, ours_t.cpu_ms / peer_t.cpu_ms, dist[t], cells,
                      std::fabs(dist[t] * 50.0 - result.cost) <= 1e-9 * result.cost ? 1 : 0);
        peer_extra = buf;
    }
#else
    (void)with_peer;
#endif
    en::bench::report("global_dijkstra_" + size, ours, peer > 0.0 ? "boost_graph_dijkstra_csr" : "", peer,
                      std::string(extra) + peer_extra);
    // `emonav plan` on the same grid saved as a map_server map (1 m cells, so the CLI's inflation by the
    // 0.30 m robot radius adds nothing and it plans exactly this grid).
    ColdPlan cold;
    {
        const std::string dir = "bench_global_planner_maps";
        std::filesystem::create_directories(dir);
        const std::string yaml = dir + "/reference_" + size + ".yaml";
        en::costmap::save_map(map, yaml);
        cold = cold_cli_plans(yaml, n, std::max(3, std::min(repeats, 7)));
    }
    if (cold.plan_ms > 0.0) {
        char first[256];
        std::snprintf(first, sizeof first,
                      "plan_ms=%.2f command_ms=%.1f command_cpu_ms=%.1f warm_ms=%.2f warm_cpu_ms=%.2f "
                      "first_over_warm=%.3f goal=1.2",
                      cold.plan_ms, cold.command_ms, cold.command_cpu_ms, ours * 1e-6, ours_t.cpu_ms,
                      cold.plan_ms / (ours * 1e-6));
        en::bench::report("global_dijkstra_" + size + "_cli_cold", cold.plan_ms * 1e6, "emonav_dijkstra_warm", ours,
                          first);
    }
    if (navfn != nullptr) {
        char anchor[256];
        std::snprintf(anchor, sizeof anchor,
                      "navfn_total_ms=%.1f navfn_path_cells=%.1f speedup_vs_navfn=%.2f cpu_speedup_vs_navfn=%.2f "
                      "cli_cold_speedup_vs_navfn=%.2f astar_cpu_speedup_vs_navfn=%.2f path_vs_navfn=%.4f",
                      navfn->total_ms, navfn->path_cells, navfn->total_ms / (ours * 1e-6),
                      navfn->total_ms / ours_t.cpu_ms, cold.plan_ms > 0.0 ? navfn->total_ms / cold.plan_ms : 0.0,
                      navfn->total_ms / astar_t.cpu_ms, result.length_m / navfn->path_cells);
        en::bench::report("global_dijkstra_" + size + "_vs_navfn", ours, "navfn_o2_reference", navfn->total_ms * 1e6,
                          anchor);
    }
    std::snprintf(extra, sizeof extra, "status=%s cpu_ms=%.2f path_cells=%.1f cost=%.2f expanded=%zu",
                  std::string(en::planning::to_string(astar_result.status)).c_str(), astar_t.cpu_ms,
                  astar_result.length_m, astar_result.cost, astar_result.expanded);
    en::bench::report("global_astar_" + size, ours_astar, "emonav_dijkstra", ours, extra);
    (void)options;
}

}  // namespace

int main(int argc, char** argv) {
    const auto options = en::bench::parse_options(argc, argv);
    if (options.smoke) {
        // The top-left 200 x 200 crop of the 1000 grid, goal (190, 190) cleared as in the spec.
        const auto big = reference_grid(1000);
        std::vector<std::uint8_t> crop(200 * 200);
        for (unsigned y = 0; y < 200; ++y)
            for (unsigned x = 0; x < 200; ++x) crop[y * 200 + x] = big[y * 1000 + x];
        for (unsigned y = 185; y <= 195; ++y)
            for (unsigned x = 185; x <= 195; ++x) crop[y * 200 + x] = 0;
        run(200, crop, options, options.repeats, true, nullptr);
        return 0;
    }
    const Navfn navfn1000{30.8, 1398.1}, navfn2000{146.5, 2820.3}, navfn4000{845.6, 5668.5};
    run(1000, reference_grid(1000), options, std::min(options.repeats, 11), true, &navfn1000);
    run(2000, reference_grid(2000), options, std::min(options.repeats, 9), true, &navfn2000);
    run(4000, reference_grid(4000), options, std::min(options.repeats, 5), false, &navfn4000);
    return 0;
}
