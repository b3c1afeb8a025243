// Costmap benchmarks.
//  1. Full inflation (exact distance transform + costmap_2d cost) of the navfn reference grid
//     (costmap-planning reference §7.2: mt19937 seed 42, 5x5 lethal blocks on ~9.5% of the cells) at
//     4000x4000 and of its 200x200 top-left crop, 0.05 m/cell. Peer: OpenCV's exact Euclidean distance
//     transform alone, cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE), on the same grid in the same run.
//  2. One update of a 200x200 rolling local costmap (static + obstacle + inflation) with a 720-beam scan,
//     the robot moving one cell per tick (the grid rolls every tick) or standing still. The peer line is
//     OpenCV's transform of a 200x200 grid, for scale only.
// --smoke uses a 400x400 grid instead of 4000x4000.
#include <emonav/costmap.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "harness.hpp"

#ifdef EMONAV_HAVE_OPENCV
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

namespace en = emonav;
namespace cm = emonav::costmap;

/// The navfn reference grid (0 free, 254 lethal), row-major, y = row.
std::vector<std::uint8_t> reference_grid(int n) {
    std::vector<std::uint8_t> grid(static_cast<std::size_t>(n) * n, 0);
    std::mt19937 rng(42);
    const long blocks = (static_cast<long>(n) * n / 10) / 25;
    for (long b = 0; b < blocks; ++b) {
        const int x = static_cast<int>(rng() % static_cast<unsigned>(n - 4));
        const int y = static_cast<int>(rng() % static_cast<unsigned>(n - 4));
        for (int dy = 0; dy < 5; ++dy)
            for (int dx = 0; dx < 5; ++dx) grid[static_cast<std::size_t>(y + dy) * n + x + dx] = 254;
    }
    for (const int s : {10, n - 10})
        for (int y = s - 5; y <= s + 5; ++y)
            for (int x = s - 5; x <= s + 5; ++x) grid[static_cast<std::size_t>(y) * n + x] = 0;
    return grid;
}

cm::Costmap2D crop(const std::vector<std::uint8_t>& grid, int n, int size) {
    cm::Costmap2D map(static_cast<unsigned>(size), static_cast<unsigned>(size), 0.05, en::core::Vec2(0, 0));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            map.set_cost(static_cast<unsigned>(x), static_cast<unsigned>(y), grid[static_cast<std::size_t>(y) * n + x]);
    return map;
}

void bench_inflation(const std::string& id, const cm::Costmap2D& base, const en::bench::Options& options) {
    cm::Inflator inflator(cm::InflationParams{}, 0.30);
    cm::Costmap2D map = base;
    // Inflation is idempotent on an inflated map and does the same work each time (every cell is visited).
    const double ours = en::bench::median_ns([&] { inflator.inflate(map); }, options.repeats);
    std::size_t lethal = 0, inflated = 0;
    for (std::size_t i = 0; i < map.cell_count(); ++i) {
        lethal += map.data()[i] == cm::cost::lethal;
        inflated += map.data()[i] > 0 && map.data()[i] < cm::cost::lethal;
    }
    std::string extra = "cells=" + std::to_string(map.cell_count()) + " lethal=" + std::to_string(lethal) +
                        " inflated=" + std::to_string(inflated);
    double peer = 0.0;
#ifdef EMONAV_HAVE_OPENCV
    cv::Mat src(static_cast<int>(base.size_y()), static_cast<int>(base.size_x()), CV_8UC1);
    for (std::size_t i = 0; i < base.cell_count(); ++i) src.data[i] = base.data()[i] == cm::cost::lethal ? 0 : 255;
    cv::Mat dist;
    peer = en::bench::median_ns([&] { cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F); },
                                options.repeats);
    // Agreement of the two exact transforms over the inflated band (cells within the radius).
    std::vector<float> ours_m;
    cm::distance_transform(base, ours_m);
    double max_diff = 0.0;
    for (std::size_t i = 0; i < base.cell_count(); ++i) {
        const double d_cv = dist.ptr<float>()[i] * base.resolution();
        if (d_cv <= 0.55) max_diff = std::max(max_diff, std::abs(d_cv - ours_m[i]));
    }
    extra += " max_abs_diff_vs_opencv_m=" + std::to_string(max_diff);
#endif
    en::bench::report(id, ours, "opencv_distanceTransform_L2_precise", peer, extra);
}

/// A 720-beam scan (0.5 deg over 360 deg, range_max 5.6 m) ray-marched in `map` from `pose`.
en::core::LaserScan simulate_scan(const cm::Costmap2D& map, const en::core::Pose2& pose) {
    en::core::LaserScan scan;
    scan.angle_min = -en::core::kPi;
    scan.angle_increment = 2.0 * en::core::kPi / 720.0;
    scan.range_min = 0.05;
    scan.range_max = 5.6;
    scan.ranges.assign(720, std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double a = pose.yaw + scan.angle(i);
        for (double r = 0.1; r < scan.range_max; r += 0.025) {
            cm::Cell c;
            if (!map.world_to_map(pose.position + r * en::core::Vec2(std::cos(a), std::sin(a)), c)) break;
            if (map.cost(c.x, c.y) == cm::cost::lethal) {
                scan.ranges[i] = static_cast<float>(r);
                break;
            }
        }
    }
    return scan;
}

/// A 200x200 rolling local costmap (10 m at 0.05 m) over the reference grid, one update per call with a
/// fresh 720-beam scan; the robot moves `step` metres per tick (0.05: a one-cell roll every tick).
void bench_local_update(const std::string& id, const cm::Costmap2D& world, double step,
                        const en::bench::Options& options) {
    cm::LocalCostmapParams params;
    params.size_m = 10.0;
    cm::NavigationCostmap local = cm::make_local_costmap(world, params);
    constexpr int kPoses = 64;
    std::vector<en::core::Pose2> poses;
    std::vector<en::core::LaserScan> scans;
    for (int k = 0; k < kPoses; ++k) {
        // Out and back along a diagonal through the grid's free start corner region.
        const int j = k < kPoses / 2 ? k : kPoses - 1 - k;
        poses.emplace_back(6.0 + step * j, 6.0 + 0.5 * step * j, 0.1 * k);
        scans.push_back(simulate_scan(world, poses.back()));
    }
    int tick = 0;
    const auto once = [&] {
        const int k = tick++ % kPoses;
        local.add_scan(scans[static_cast<std::size_t>(k)], poses[static_cast<std::size_t>(k)]);
        local.update(poses[static_cast<std::size_t>(k)], 0.1 * tick);
    };
    const double ours = en::bench::median_ns(once, options.smoke ? 3 : 201, 5);
    double peer = 0.0;
#ifdef EMONAV_HAVE_OPENCV
    cv::Mat src(200, 200, CV_8UC1);
    for (int i = 0; i < 200 * 200; ++i) src.data[i] = local.costmap().data()[i] == cm::cost::lethal ? 0 : 255;
    cv::Mat dist;
    peer = en::bench::median_ns([&] { cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F); },
                                options.smoke ? 3 : 201);
#endif
    const cm::CellWindow w = local.layered().last_window();
    en::bench::report(
        id, ours, "opencv_distanceTransform_L2_precise_200", peer,
        "beams=720 step_m=" + std::to_string(step) + " last_window_cells=" + std::to_string(w.cell_count()));
}

}  // namespace

int main(int argc, char** argv) {
    const auto options = en::bench::parse_options(argc, argv);
#ifdef EMONAV_HAVE_OPENCV
    cv::setNumThreads(1);  // single thread, like emonav (and the reference figures)
#endif
    const int big = options.smoke ? 400 : 4000;
    const std::vector<std::uint8_t> grid = reference_grid(big);
    bench_inflation("costmap_inflation_" + std::to_string(big), crop(grid, big, big), options);
    const std::vector<std::uint8_t> grid1000 = options.smoke ? grid : reference_grid(1000);
    bench_inflation("costmap_inflation_200", crop(grid1000, options.smoke ? big : 1000, 200), options);
    const cm::Costmap2D world = crop(grid1000, options.smoke ? big : 1000, options.smoke ? big : 1000);
    bench_local_update("costmap_local_update_200_moving", world, 0.05, options);
    bench_local_update("costmap_local_update_200_still", world, 0.0, options);

    // Rolling the 200x200 master by one cell in x and y (in place, overlap moved by memmove).
    cm::Costmap2D rolling = crop(grid1000, options.smoke ? big : 1000, 200);
    int direction = 1;
    const double shift = en::bench::median_ns(
        [&] {
            direction = -direction;
            rolling.shift_origin(rolling.origin() + en::core::Vec2(direction * 0.05, direction * 0.05),
                                 cm::cost::unknown);
        },
        options.smoke ? 3 : 201);
    en::bench::report("costmap_shift_origin_200", shift, "", 0.0, "cells=40000");
    return 0;
}
