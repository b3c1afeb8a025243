// DWA local planner: one control cycle of DwaPlanner::compute with 20 x 10 x 20 velocity samples held for
// 1.7 s and simulated every 0.05 s, on a 200 x 200 local costmap (0.05 m, 10 m a side) holding walls with
// an inflation gradient and a person's zone. Peer: the same evaluation written naively in the same run
// (tests/support/dwa_naive.hpp: per-sample std::vector trajectories, every critic on every sample, no
// early rejection, Dijkstra with std::priority_queue, brute-force footprint checks). There is no external
// peer: ROS dwa_local_planner needs a ROS installation. Two scenes: "open" (the best samples are
// admissible) and "blocked" (a wall across the path ahead rejects the best-scored samples).
#include <emonav/costmap.hpp>
#include <emonav/planning.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "../tests/support/dwa_naive.hpp"
#include "harness.hpp"

namespace {
namespace en = emonav;
using en::core::Pose2;
using en::core::Twist2;
using en::core::Vec2;

void stamp(en::costmap::Costmap2D& map, const Vec2& c, double inner, double outer, bool lethal_core) {
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) {
            const double d = (map.map_to_world(x, y) - c).norm();
            std::uint8_t v = 0;
            if (d <= inner) v = lethal_core ? 254 : 253;
            else if (d < outer) v = static_cast<std::uint8_t>(252.0 * (1.0 - (d - inner) / (outer - inner)));
            if (v > map.cost(x, y)) map.set_cost(x, y, v);
        }
}

en::costmap::Costmap2D scene(bool blocked) {
    en::costmap::Costmap2D map(200, 200, 0.05, Vec2(-5.0, -5.0));
    for (int k = 0; k < 12; ++k) {  // posts along two walls, inflated
        stamp(map, Vec2(-4.5 + 0.8 * k, 2.2), 0.15, 0.9, true);
        stamp(map, Vec2(-4.5 + 0.8 * k, -2.2), 0.15, 0.9, true);
    }
    stamp(map, Vec2(2.5, 0.9), 1.0, 1.5, false);  // a neutral person's zone beside the path
    if (blocked)
        for (double y = -1.2; y <= 1.2; y += 0.1) stamp(map, Vec2(0.75, y), 0.05, 0.4, true);
    return map;
}

en::planning::Path path_across() {
    en::planning::Path p;
    for (int i = 0; i <= 180; ++i) p.poses.emplace_back(-4.5 + 0.05 * i, 0.3 * std::sin(0.05 * i * 0.5), 0.0);
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    const auto options = en::bench::parse_options(argc, argv);
    en::planning::DwaParams params;  // 20 x 10 x 20, sim_time 1.7 s, sim_granularity 0.05 s
    if (options.smoke) {
        params.vx_samples = 5;
        params.vy_samples = 3;
        params.vth_samples = 5;
    }
    const auto path = path_across();
    const en::planning::DwaState state{Pose2(0.0, 0.0, 0.1), Twist2{0.3, 0.05, 0.2}};
    for (const bool blocked : {false, true}) {
        const auto map = scene(blocked);
        en::planning::DwaPlanner planner(params);
        en::planning::DwaResult result;
        const double ours =
            en::bench::median_ns([&] { planner.compute(state, path, map, result); }, options.repeats, 3);
        en::test::NaiveDwaResult naive;
        const int peer_repeats = options.smoke ? 1 : std::max(3, options.repeats / 4);
        const double peer =
            en::bench::median_ns([&] { naive = en::test::naive_dwa(params, state, path, map); }, peer_repeats, 0);
        const bool agree = naive.found == result.chosen.present &&
                           (!naive.found || std::abs(naive.scores.total - result.chosen.scores.total) < 1e-6);
        char extra[256];
        std::snprintf(extra, sizeof extra, "samples=%zu rolled_out=%zu rejected=%zu status=%s agree=%d", result.samples,
                      result.rolled_out, result.rejected, std::string(en::planning::to_string(result.status)).c_str(),
                      agree ? 1 : 0);
        en::bench::report(std::string("dwa_cycle_") + (blocked ? "blocked" : "open") + (options.smoke ? "_smoke" : ""),
                          ours, "naive_dwa", peer, extra);
        if (!agree) {
            std::fprintf(stderr, "bench_dwa: planner and naive evaluation disagree\n");
            return 1;
        }
    }
    return 0;
}
