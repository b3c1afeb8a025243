// Loads the example office map (map_server YAML + PGM), builds the global and the local costmap, feeds
// them a synthetic 360-degree laser scan that sees the walls and a box that is not on the map, and writes
// the combined global costmap into the current directory:
//   costmap_combined.pgm      every cell's cost as a grey level (white free, black lethal, mid-grey unknown)
//   costmap_saved.yaml/.pgm   the same costmap as a map_server map (ROS map_saver convention)
// The map is found through $EMONAV_SOURCE_DIR (the source tree, as ctest sets it), else in the tree the
// example was built from.
#include <emonav/costmap.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace cm = emonav::costmap;
using emonav::core::LaserScan;
using emonav::core::Pose2;
using emonav::core::Vec2;

namespace {

/// A 720-beam scan from `pose`, ray-marched through `map` plus a 0.6 m square box centred on `box`.
LaserScan synthetic_scan(const cm::Costmap2D& map, const Pose2& pose, const Vec2& box) {
    LaserScan scan;
    scan.angle_min = -emonav::core::kPi;
    scan.angle_increment = 2.0 * emonav::core::kPi / 720.0;
    scan.range_min = 0.05;
    scan.range_max = 8.0;
    scan.ranges.assign(720, std::numeric_limits<float>::quiet_NaN());  // NaN: no return
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double a = pose.yaw + scan.angle(i);
        for (double r = 0.1; r < scan.range_max; r += 0.01) {
            const Vec2 p = pose.position + r * Vec2(std::cos(a), std::sin(a));
            cm::Cell c;
            const bool wall = map.world_to_map(p, c) && map.cost(c.x, c.y) == cm::cost::lethal;
            const bool in_box = std::abs(p.x() - box.x()) <= 0.3 && std::abs(p.y() - box.y()) <= 0.3;
            if (wall || in_box) {
                scan.ranges[i] = static_cast<float>(r);
                break;
            }
        }
    }
    return scan;
}

}  // namespace

int main() {
    // The source tree: $EMONAV_SOURCE_DIR when set (ctest sets it), else the tree this was built from.
    const char* env = std::getenv("EMONAV_SOURCE_DIR");
    const char* source = env != nullptr ? env : EMONAV_EXAMPLE_SOURCE_DIR;
    try {
        const std::string yaml = std::string(source) + "/examples/maps/office.yaml";
        const cm::Costmap2D map = cm::load_map(yaml);
        std::printf("loaded %s: %ux%u cells at %.3f m\n", yaml.c_str(), map.size_x(), map.size_y(), map.resolution());

        cm::NavigationCostmap global = cm::make_global_costmap(map);
        cm::LocalCostmapParams local_params;  // 6 m x 6 m rolling window
        cm::NavigationCostmap local = cm::make_local_costmap(map, local_params);

        const Pose2 robot(3.0, 4.0, 0.0);
        const Vec2 box(4.5, 3.0);  // an object the map does not know about
        const LaserScan scan = synthetic_scan(map, robot, box);
        global.add_scan(scan, robot);
        local.add_scan(scan, robot);
        global.update(robot);
        local.update(robot);

        const cm::Costmap2D& costs = global.costmap();
        cm::PgmImage image;
        image.width = costs.size_x();
        image.height = costs.size_y();
        image.pixels.resize(costs.cell_count());
        std::size_t lethal = 0, inscribed = 0, graded = 0, unknown = 0;
        for (unsigned y = 0; y < costs.size_y(); ++y)
            for (unsigned x = 0; x < costs.size_x(); ++x) {
                const std::uint8_t c = costs.cost(x, y);
                lethal += c == cm::cost::lethal;
                inscribed += c == cm::cost::inscribed;
                graded += c > 0 && c < cm::cost::inscribed;
                unknown += c == cm::cost::unknown;
                const std::size_t row = costs.size_y() - 1 - y;  // image rows run top to bottom
                image.pixels[row * costs.size_x() + x] =
                    c == cm::cost::unknown ? 128 : static_cast<std::uint16_t>(254 - c);
            }
        cm::write_pgm(image, "costmap_combined.pgm");
        cm::save_map(costs, "costmap_saved.yaml");

        cm::Cell box_cell;
        costs.world_to_map(box + Vec2(-0.3, 0.0), box_cell);
        std::printf("global: lethal %zu, inscribed %zu, graded %zu, unknown %zu cells; box face cost %u\n", lethal,
                    inscribed, graded, unknown, static_cast<unsigned>(costs.cost(box_cell.x, box_cell.y)));
        const cm::Costmap2D& window = local.costmap();
        std::printf("local: %ux%u window, origin (%.2f, %.2f)\n", window.size_x(), window.size_y(), window.origin().x(),
                    window.origin().y());
        std::printf("wrote costmap_combined.pgm and costmap_saved.yaml/.pgm\n");
        return lethal > 0 && graded > 0 ? 0 : 1;
    } catch (const emonav::Error& e) {
        std::fprintf(stderr, "costmap_from_map: %s\n", e.what());
        return 1;
    }
}
