#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "emonav/costmap.hpp"
#include "test_paths.hpp"

using namespace emonav::costmap;
using emonav::core::LaserScan;
using emonav::core::Pose2;
using emonav::core::Vec2;

namespace {

/// A layer that records the protocol and writes a fixed value by a chosen method.
class RecordingLayer : public Layer {
public:
    RecordingLayer(std::string name, std::vector<std::string>& log, WorldBounds add = {}, double shrink = 0.0)
        : name_(std::move(name)), log_(log), add_(add), shrink_(shrink) {}
    std::string name() const override { return name_; }
    void match_size(const Costmap2D&) override { log_.push_back(name_ + ":match"); }
    void update_bounds(const UpdateContext&, WorldBounds& b) override {
        log_.push_back(name_ + ":bounds");
        b.expand(add_);
        if (shrink_ > 0.0 && !b.empty()) b.max_x -= shrink_;
    }
    void update_costs(Costmap2D& master, const CellWindow& window) override {
        log_.push_back(name_ + ":costs");
        last_window = window;
        for (int y = window.min_y; y < window.max_y; ++y)
            for (int x = window.min_x; x < window.max_x; ++x)
                master.set_cost(
                    static_cast<unsigned>(x), static_cast<unsigned>(y),
                    combine_cell(master.cost(static_cast<unsigned>(x), static_cast<unsigned>(y)), value, method));
    }
    std::uint8_t value = 7;
    CombinationMethod method = CombinationMethod::max;
    CellWindow last_window;

private:
    std::string name_;
    std::vector<std::string>& log_;
    WorldBounds add_;
    double shrink_;
};

WorldBounds box(double x0, double y0, double x1, double y1) {
    WorldBounds b;
    b.expand(x0, y0);
    b.expand(x1, y1);
    return b;
}

/// A random map with walls and blocks: free, lethal and some unknown cells.
Costmap2D random_static_map(std::mt19937& rng, unsigned w, unsigned h, double res, const Vec2& origin) {
    Costmap2D map(w, h, res, origin);
    for (unsigned x = 0; x < w; ++x) map.set_cost(x, 0, cost::lethal), map.set_cost(x, h - 1, cost::lethal);
    for (unsigned y = 0; y < h; ++y) map.set_cost(0, y, cost::lethal), map.set_cost(w - 1, y, cost::lethal);
    for (int b = 0; b < 25; ++b) {
        const unsigned x = rng() % w, y = rng() % h, bw = 1 + rng() % 6, bh = 1 + rng() % 6;
        const std::uint8_t v = rng() % 5 == 0 ? cost::unknown : cost::lethal;
        map.fill(
            CellWindow{static_cast<int>(x), static_cast<int>(y), static_cast<int>(x + bw), static_cast<int>(y + bh)},
            v);
    }
    return map;
}

/// A scan with a mix of good returns and every kind of bad range.
LaserScan random_scan(std::mt19937& rng) {
    LaserScan scan;
    const std::size_t n = 60 + rng() % 300;
    scan.angle_min = -2.0;
    scan.angle_increment = 4.0 / static_cast<double>(n);
    scan.range_min = 0.05;
    scan.range_max = 4.0;
    std::uniform_real_distribution<float> r(0.0f, 4.5f);
    scan.ranges.resize(n);
    for (auto& v : scan.ranges) {
        switch (rng() % 10) {
            case 0: v = NAN; break;
            case 1: v = INFINITY; break;
            case 2: v = -1.0f; break;
            case 3: v = -INFINITY; break;
            case 4: v = 0.01f; break;
            default: v = r(rng); break;
        }
    }
    return scan;
}

/// The costs a from-scratch update of the same data must give: static (true overwrite, unknown off
/// the static map), then the obstacle grid by max, then a full inflation.
Costmap2D reference_costs(const Costmap2D& master, std::uint8_t default_value, const Costmap2D& static_map,
                          const Costmap2D& obstacle_grid, const InflationParams& inflation, double inscribed) {
    Costmap2D ref(master.size_x(), master.size_y(), master.resolution(), master.origin(), default_value);
    for (unsigned y = 0; y < ref.size_y(); ++y)
        for (unsigned x = 0; x < ref.size_x(); ++x) {
            Cell c;
            const std::uint8_t s =
                static_map.world_to_map(ref.map_to_world(x, y), c) ? static_map.cost(c.x, c.y) : cost::unknown;
            ref.set_cost(x, y, combine_cell(s, obstacle_grid.cost(x, y), CombinationMethod::max));
        }
    Inflator(inflation, inscribed).inflate(ref);
    return ref;
}

bool same_cells(const Costmap2D& a, const Costmap2D& b) {
    return a.cell_count() == b.cell_count() && std::equal(a.data(), a.data() + a.cell_count(), b.data());
}

}  // namespace

TEST_CASE("combine_cell follows the costmap_2d combination rules") {
    using M = CombinationMethod;
    const std::uint8_t U = cost::unknown;
    CHECK(combine_cell(10, U, M::true_overwrite) == U);
    CHECK(combine_cell(10, 3, M::true_overwrite) == 3);
    CHECK(combine_cell(10, U, M::overwrite) == 10);
    CHECK(combine_cell(10, 3, M::overwrite) == 3);
    CHECK(combine_cell(10, 3, M::max) == 10);
    CHECK(combine_cell(10, 30, M::max) == 30);
    CHECK(combine_cell(U, 3, M::max) == 3);
    CHECK(combine_cell(10, U, M::max) == 10);
    CHECK(combine_cell(U, 3, M::max_without_unknown_overwrite) == U);
    CHECK(combine_cell(10, U, M::max_without_unknown_overwrite) == 10);
    CHECK(combine_cell(10, 30, M::max_without_unknown_overwrite) == 30);
    CHECK(combine_cell(100, 100, M::addition) == 200);
    CHECK(combine_cell(200, 100, M::addition) == 252);
    CHECK(combine_cell(U, 40, M::addition) == 40);
    CHECK(combine_cell(40, U, M::addition) == 40);
    // combine_span agrees with combine_cell for every pair and method.
    std::vector<std::uint8_t> master(256 * 256), layer(256 * 256);
    for (int m = 0; m < 256; ++m)
        for (int l = 0; l < 256; ++l)
            master[m * 256 + l] = static_cast<std::uint8_t>(m), layer[m * 256 + l] = static_cast<std::uint8_t>(l);
    for (M method : {M::true_overwrite, M::overwrite, M::max, M::max_without_unknown_overwrite, M::addition}) {
        std::vector<std::uint8_t> out = master;
        combine_span(out.data(), layer.data(), out.size(), method);
        for (std::size_t i = 0; i < out.size(); ++i) REQUIRE(out[i] == combine_cell(master[i], layer[i], method));
        CHECK(std::string(to_string(method)).size() > 2);
    }
    Costmap2D a(3, 3, 1.0, Vec2(0, 0)), b(4, 3, 1.0, Vec2(0, 0));
    CHECK_THROWS_WITH(combine(a, b, a.full_window(), M::max), Catch::Contains("layer size"));
}

TEST_CASE("LayeredCostmap runs bounds then costs in order inside the clipped window") {
    std::vector<std::string> log;
    LayeredCostmap layered(100, 100, 0.1, Vec2(0, 0));
    auto a = std::make_shared<RecordingLayer>("a", log, box(1.0, 1.0, 2.0, 2.0));
    auto b = std::make_shared<RecordingLayer>("b", log, box(1.5, 0.5, 2.5, 1.5));
    layered.add_layer(a);
    layered.add_layer(b);
    CHECK(log == std::vector<std::string>{"a:match", "b:match"});
    log.clear();
    layered.update(Pose2(5, 5, 0));  // the first update covers the whole map
    CHECK(log == std::vector<std::string>{"a:bounds", "b:bounds", "a:costs", "b:costs"});
    CHECK(layered.last_window() == layered.costmap().full_window());
    layered.update(Pose2(5, 5, 0));
    CHECK(layered.last_window() == (CellWindow{10, 5, 26, 21}));
    CHECK(a->last_window == layered.last_window());
    CHECK(layered.costmap().cost(5, 5) == 7);
    CHECK(layered.illegal_bounds_changes() == 0);
    // A disabled layer is skipped.
    b->enabled = false;
    log.clear();
    layered.update(Pose2(5, 5, 0));
    CHECK(log == std::vector<std::string>{"a:bounds", "a:costs"});
    CHECK(layered.last_window() == (CellWindow{10, 10, 21, 21}));
    CHECK(layered.find_layer("a") == a);
    CHECK(layered.find_layer("zzz") == nullptr);
    CHECK_THROWS_AS(layered.add_layer(nullptr), emonav::Error);
}

TEST_CASE("LayeredCostmap repairs and counts a layer that shrinks the bounds") {
    std::vector<std::string> log;
    LayeredCostmap layered(50, 50, 0.1, Vec2(0, 0));
    layered.add_layer(std::make_shared<RecordingLayer>("a", log, box(1.0, 1.0, 3.0, 3.0)));
    layered.add_layer(std::make_shared<RecordingLayer>("bad", log, WorldBounds{}, 1.0));
    layered.update(Pose2(1, 1, 0));
    layered.update(Pose2(1, 1, 0));
    CHECK(layered.illegal_bounds_changes() == 2);
    CHECK(layered.last_bounds().max_x == Approx(3.0));
}

TEST_CASE("LayeredCostmap rejects a NaN robot pose before changing anything") {
    std::vector<std::string> log;
    LayeredCostmap layered(20, 20, 0.1, Vec2(0, 0), true);
    layered.add_layer(std::make_shared<RecordingLayer>("a", log));
    layered.update(Pose2(1, 1, 0));
    const Costmap2D before = layered.costmap();
    log.clear();
    CHECK_THROWS_WITH(layered.update(Pose2(NAN, 1, 0)), Catch::Contains("x"));
    CHECK_THROWS_AS(layered.update(Pose2(1, 1, INFINITY)), emonav::Error);
    CHECK(log.empty());
    CHECK(same_cells(before, layered.costmap()));
    CHECK(layered.costmap().origin() == before.origin());
}

TEST_CASE("StaticLayer copies a global map and the matching window of a rolling map") {
    std::mt19937 rng(21);
    const Costmap2D map = random_static_map(rng, 80, 60, 0.05, Vec2(-1.0, -0.5));
    // Global: same geometry, exact copy.
    LayeredCostmap global(80, 60, 0.05, Vec2(-1.0, -0.5));
    global.add_layer(std::make_shared<StaticLayer>(map));
    global.update(Pose2(0, 0, 0));
    CHECK(same_cells(global.costmap(), map));
    // Rolling 30x30 window: every cell equals the static cell at the same world point, unknown off it.
    LayeredCostmap local(30, 30, 0.05, Vec2(-1.0, -0.5), true);
    local.add_layer(std::make_shared<StaticLayer>(map));
    for (int step = 0; step < 30; ++step) {
        const Pose2 robot(-1.6 + 0.21 * step, -0.9 + 0.13 * step, 0.0);
        local.update(robot);
        const Costmap2D& m = local.costmap();
        CHECK(std::abs(m.origin().x() + 0.75 - robot.x()) <= 0.025 + 1e-9);
        for (unsigned y = 0; y < 30; ++y)
            for (unsigned x = 0; x < 30; ++x) {
                Cell c;
                const std::uint8_t expect =
                    map.world_to_map(m.map_to_world(x, y), c) ? map.cost(c.x, c.y) : cost::unknown;
                REQUIRE(m.cost(x, y) == expect);
            }
    }
}

TEST_CASE("StaticLayer rejects a master of another resolution or off its lattice") {
    const Costmap2D map(10, 10, 0.05, Vec2(0, 0));
    LayeredCostmap other_res(10, 10, 0.1, Vec2(0, 0));
    CHECK_THROWS_WITH(other_res.add_layer(std::make_shared<StaticLayer>(map)), Catch::Contains("resolution"));
    LayeredCostmap off_lattice(10, 10, 0.05, Vec2(0.01, 0));
    CHECK_THROWS_WITH(off_lattice.add_layer(std::make_shared<StaticLayer>(map)), Catch::Contains("origin"));
    CHECK_THROWS_AS(StaticLayer(Costmap2D()), emonav::Error);
    StaticLayerParams p;
    p.use_maximum = true;
    CHECK(p.combination() == CombinationMethod::max);
}

TEST_CASE("ObstacleLayer marks within obstacle_range and clears by Bresenham up to raytrace_range") {
    ObstacleLayerParams p;
    p.footprint_clearing_enabled = false;
    auto layer = std::make_shared<ObstacleLayer>(p);
    LayeredCostmap layered(200, 100, 0.05, Vec2(0, 0));
    layered.add_layer(layer);
    LaserScan scan;
    scan.angle_min = 0.0;
    scan.angle_increment = 0.01;
    scan.range_min = 0.1;
    scan.range_max = 8.0;
    scan.ranges = {2.0f};
    const Pose2 sensor(1.025, 2.525, 0.0);  // cell (20, 50), beam along +x
    layer->add_scan(scan, sensor);
    CHECK(layer->pending_scans() == 1);
    layered.update(sensor);
    CHECK(layer->pending_scans() == 0);
    const Costmap2D& g = layer->grid();
    CHECK(g.cost(60, 50) == cost::lethal);  // 1.025 + 2.0 = 3.025 m -> cell 60
    for (unsigned x = 20; x < 60; ++x) CHECK(g.cost(x, 50) == cost::free_space);
    CHECK(g.cost(19, 50) == cost::unknown);
    CHECK(g.cost(61, 50) == cost::unknown);
    CHECK(g.cost(40, 51) == cost::unknown);
    CHECK(layered.costmap().cost(60, 50) == cost::lethal);

    // Beyond obstacle_range (2.5 m): cleared up to the return (raytrace_range 3.0), not marked.
    scan.ranges = {2.8f};
    layer->add_scan(scan, Pose2(1.025, 1.025, 0.0));  // row 20
    // No return (NaN): clears up to raytrace_range without marking.
    LaserScan no_return = scan;
    no_return.ranges = {NAN};
    layer->add_scan(no_return, Pose2(1.025, 4.025, 0.0));  // row 80
    layered.update(sensor);
    CHECK(g.cost(76, 20) == cost::free_space);  // 1.025 + 2.8 = 3.825 -> cell 76 cleared, not marked
    CHECK(g.cost(77, 20) == cost::unknown);
    CHECK(g.cost(80, 80) == cost::free_space);  // 1.025 + 3.0 = 4.025 -> cell 80
    CHECK(g.cost(81, 80) == cost::unknown);
    // A later clearing ray through an obstacle removes it.
    scan.ranges = {3.5f};
    layer->add_scan(scan, sensor);
    layered.update(sensor);
    CHECK(g.cost(60, 50) == cost::free_space);
}

TEST_CASE("ObstacleLayer survives bad ranges and an off-map sensor") {
    auto layer = std::make_shared<ObstacleLayer>();
    LayeredCostmap layered(100, 100, 0.05, Vec2(0, 0));
    layered.add_layer(layer);
    LaserScan scan;
    scan.angle_min = -3.0;
    scan.angle_increment = 0.01;
    scan.range_min = 0.1;
    scan.range_max = 5.0;
    scan.ranges = {NAN, INFINITY, -INFINITY, -1.0f, 0.0f, 0.05f, 1e30f, 5.0f, 1.0f};
    layer->add_scan(scan, Pose2(2.5, 2.5, 0.3));
    // Off the map: no clearing; the return 1 m ahead lands on the map and is marked.
    scan.ranges = {NAN, 1.0f};
    scan.angle_min = 0.0;
    layer->add_scan(scan, Pose2(-0.5, 1.0, 0.0));
    // Far off the map: nothing lands on it.
    layer->add_scan(scan, Pose2(1e6, -1e6, 0.0));
    REQUIRE_NOTHROW(layered.update(Pose2(2.5, 2.5, 0.0)));
    const Costmap2D& g = layer->grid();
    Cell c;
    REQUIRE(g.world_to_map(Vec2(-0.5 + std::cos(0.01), 1.0 + std::sin(0.01)), c));
    CHECK(g.cost(c.x, c.y) == cost::lethal);
    for (std::size_t i = 0; i < layered.costmap().cell_count(); ++i) {
        const std::uint8_t v = layered.costmap().data()[i];
        CHECK((v <= cost::lethal || v == cost::unknown));
    }
    // Malformed headers and poses throw before anything is queued.
    LaserScan bad = scan;
    bad.angle_increment = 0.0;
    CHECK_THROWS_WITH(layer->add_scan(bad, Pose2(1, 1, 0)), Catch::Contains("angle_increment"));
    CHECK_THROWS_WITH(layer->add_scan(scan, Pose2(1, NAN, 0)), Catch::Contains("sensor_pose"));
    CHECK_THROWS_WITH(layer->add_scan(scan, Pose2(1, 1, 0), 3), Catch::Contains("source"));
    CHECK(layer->pending_scans() == 0);
    ObstacleLayerParams p;
    p.sources[0].raytrace_range = NAN;
    CHECK_THROWS_WITH(ObstacleLayer(p), Catch::Contains("raytrace_range"));
    p.sources.clear();
    CHECK_THROWS_WITH(ObstacleLayer(p), Catch::Contains("sources"));
}

TEST_CASE("ObstacleLayer clears the robot footprint") {
    auto layer = std::make_shared<ObstacleLayer>();
    LayeredCostmap layered(100, 100, 0.05, Vec2(0, 0));
    layered.add_layer(layer);
    LaserScan scan;
    scan.angle_min = 0.0;
    scan.angle_increment = 0.1;
    scan.range_min = 0.0;
    scan.range_max = 5.0;
    scan.ranges = {0.2f};  // a "return" inside Pepper's 0.30 m circle
    ObstacleLayerParams marking_only;
    marking_only.sources[0].clearing = false;
    layer = std::make_shared<ObstacleLayer>(marking_only);
    LayeredCostmap l2(100, 100, 0.05, Vec2(0, 0));
    l2.add_layer(layer);
    layer->add_scan(scan, Pose2(2.5, 2.5, 0.0));
    l2.update(Pose2(2.5, 2.5, 0.0));
    Cell c;
    REQUIRE(layer->grid().world_to_map(Vec2(2.7, 2.5), c));
    CHECK(layer->grid().cost(c.x, c.y) == cost::free_space);
    // With footprint clearing off, the mark stays.
    marking_only.footprint_clearing_enabled = false;
    auto keep = std::make_shared<ObstacleLayer>(marking_only);
    LayeredCostmap l3(100, 100, 0.05, Vec2(0, 0));
    l3.add_layer(keep);
    keep->add_scan(scan, Pose2(2.5, 2.5, 0.0));
    l3.update(Pose2(2.5, 2.5, 0.0));
    CHECK(keep->grid().cost(c.x, c.y) == cost::lethal);
    keep->reset();
    CHECK(keep->grid().cost(c.x, c.y) == cost::unknown);
}

TEST_CASE("bresenham visits a connected line including both ends") {
    std::mt19937 rng(4);
    for (int i = 0; i < 500; ++i) {
        const long x0 = rng() % 40, y0 = rng() % 40, x1 = rng() % 40, y1 = rng() % 40;
        std::vector<std::pair<long, long>> cells;
        bresenham(x0, y0, x1, y1, [&](long x, long y) { cells.emplace_back(x, y); });
        REQUIRE(cells.front() == std::make_pair(x0, y0));
        REQUIRE(cells.back() == std::make_pair(x1, y1));
        REQUIRE(cells.size() == static_cast<std::size_t>(std::max(std::labs(x1 - x0), std::labs(y1 - y0)) + 1));
        for (std::size_t k = 1; k < cells.size(); ++k) {
            REQUIRE(std::labs(cells[k].first - cells[k - 1].first) <= 1);
            REQUIRE(std::labs(cells[k].second - cells[k - 1].second) <= 1);
        }
    }
}

TEST_CASE("property: global costmap window updates equal a full update of the same data") {
    std::mt19937 rng(31);
    for (int trial = 0; trial < 6; ++trial) {
        const Costmap2D map = random_static_map(rng, 90 + rng() % 40, 70 + rng() % 30, 0.05, Vec2(-2.0, 1.0));
        GlobalCostmapParams p;
        p.inflation.inflation_radius = 0.2 + 0.1 * (rng() % 5);
        NavigationCostmap global = make_global_costmap(map, p);
        std::uniform_real_distribution<double> ux(-1.8, -2.0 + map.size_x_m() - 0.2),
            uy(1.2, 1.0 + map.size_y_m() - 0.2);
        for (int tick = 0; tick < 12; ++tick) {
            const Pose2 robot(ux(rng), uy(rng), 0.3 * tick);
            const int scans = rng() % 3;
            for (int s = 0; s < scans; ++s) global.add_scan(random_scan(rng), robot);
            global.update(robot, 0.1 * tick);
            const Costmap2D ref = reference_costs(global.costmap(), cost::unknown, map, global.obstacle_layer().grid(),
                                                  p.inflation, global.inflation_layer().inscribed_radius());
            REQUIRE(same_cells(global.costmap(), ref));
        }
        CHECK(global.layered().illegal_bounds_changes() == 0);
    }
}

TEST_CASE("property: rolling local costmap updates equal a full update and bounds only grow") {
    std::mt19937 rng(37);
    for (int trial = 0; trial < 4; ++trial) {
        const Costmap2D map = random_static_map(rng, 160, 120, 0.05, Vec2(0.0, 0.0));
        LocalCostmapParams p;
        p.size_m = 2.0 + 0.5 * trial;
        NavigationCostmap local = make_local_costmap(map, p);
        Pose2 robot(4.0, 3.0, 0.0);
        for (int tick = 0; tick < 25; ++tick) {
            // Small moves (often less than a cell), sometimes a jump, sometimes off the static map.
            const int kind = rng() % 10;
            std::normal_distribution<double> step(0.0, kind == 0 ? 2.0 : 0.04);
            robot = Pose2(robot.x() + step(rng), robot.y() + step(rng), robot.yaw + 0.1);
            if (rng() % 2 == 0) local.add_scan(random_scan(rng), robot);
            local.update(robot);
            const Costmap2D& m = local.costmap();
            REQUIRE(m.origin().x() + 0.5 * m.size_x_m() == Approx(robot.x()).margin(0.5 * m.resolution() + 1e-9));
            const Costmap2D ref = reference_costs(m, cost::free_space, map, local.obstacle_layer().grid(), p.inflation,
                                                  local.inflation_layer().inscribed_radius());
            REQUIRE(same_cells(m, ref));
        }
        CHECK(local.layered().illegal_bounds_changes() == 0);
    }
}

TEST_CASE("property: rolling shifts keep world-fixed obstacles world-fixed") {
    std::mt19937 rng(41);
    const Costmap2D map(200, 200, 0.05, Vec2(0, 0));  // all free
    LocalCostmapParams p;
    p.obstacle_layer.sources[0].clearing = false;
    p.obstacle_layer.footprint_clearing_enabled = false;
    NavigationCostmap local = make_local_costmap(map, p);
    std::vector<Vec2> marked;
    Pose2 robot(5.0, 5.0, 0.0);
    local.update(robot);
    for (int tick = 0; tick < 40; ++tick) {
        std::normal_distribution<double> step(0.0, 0.3);
        robot = Pose2(std::clamp(robot.x() + step(rng), 1.0, 9.0), std::clamp(robot.y() + step(rng), 1.0, 9.0), 0.0);
        if (tick % 4 == 0) {
            LaserScan scan;
            scan.angle_min = 0.0;
            scan.angle_increment = 0.5;
            scan.range_min = 0.0;
            scan.range_max = 10.0;
            scan.ranges.assign(12, 0.0f);
            for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
                scan.ranges[i] = static_cast<float>(0.4 + 0.15 * (rng() % 12));
                marked.push_back(robot.position +
                                 scan.ranges[i] * Vec2(std::cos(scan.angle(i)), std::sin(scan.angle(i))));
            }
            local.add_scan(scan, robot);
        }
        local.update(robot);
        const Costmap2D& m = local.costmap();
        const Costmap2D& g = local.obstacle_layer().grid();
        // A point that leaves the window is forgotten (the rolling grid holds only what is in view).
        marked.erase(std::remove_if(marked.begin(), marked.end(),
                                    [&](const Vec2& w) {
                                        Cell c;
                                        return !m.world_to_map(w, c);
                                    }),
                     marked.end());
        std::size_t expected_lethal = 0;
        std::vector<std::uint8_t> seen(g.cell_count(), 0);
        for (const Vec2& w : marked) {
            Cell c;
            REQUIRE(m.world_to_map(w, c));
            CHECK(m.cost(c.x, c.y) == cost::lethal);
            if (!seen[g.index(c.x, c.y)]++) ++expected_lethal;
        }
        std::size_t lethal = 0;
        for (std::size_t i = 0; i < g.cell_count(); ++i) lethal += g.data()[i] == cost::lethal;
        CHECK(lethal == expected_lethal);
    }
}

TEST_CASE("property: every layer keeps costs in range") {
    std::mt19937 rng(43);
    const Costmap2D map = random_static_map(rng, 120, 120, 0.05, Vec2(0, 0));
    LocalCostmapParams lp;
    NavigationCostmap local = make_local_costmap(map, lp);
    NavigationCostmap global = make_global_costmap(map);
    std::uniform_real_distribution<double> u(0.5, 5.5);
    for (int tick = 0; tick < 30; ++tick) {
        const Pose2 robot(u(rng), u(rng), u(rng));
        const LaserScan scan = random_scan(rng);
        local.add_scan(scan, robot);
        global.add_scan(scan, robot);
        local.update(robot);
        global.update(robot);
        for (const NavigationCostmap* c : {&local, &global}) {
            const Costmap2D& m = c->costmap();
            const Costmap2D& g = c->obstacle_layer().grid();
            for (std::size_t i = 0; i < m.cell_count(); ++i) {
                const std::uint8_t v = m.data()[i];
                // Inflated costs are 0..252 or 253; only layers mark 254 and 255.
                REQUIRE((v <= cost::lethal || v == cost::unknown));
                const std::uint8_t o = g.data()[i];
                REQUIRE((o == cost::free_space || o == cost::lethal || o == cost::unknown));
                if (o == cost::lethal) REQUIRE(v == cost::lethal);
            }
        }
    }
}

TEST_CASE("make_local_costmap geometry layers and the extra-layer slot") {
    const Costmap2D map(240, 160, 0.05, Vec2(0, 0));
    std::vector<std::string> log;
    LocalCostmapParams p;
    auto social = std::make_shared<RecordingLayer>("social", log);
    p.extra_layers.push_back(social);
    NavigationCostmap local = make_local_costmap(map, p);
    CHECK(local.costmap().size_x() == 120);
    CHECK(local.costmap().resolution() == 0.05);
    CHECK(local.layered().rolling_window());
    const auto& layers = local.layered().layers();
    REQUIRE(layers.size() == 4);
    CHECK(layers[0]->name() == "static");
    CHECK(layers[1]->name() == "obstacle");
    CHECK(layers[2]->name() == "inflation");
    CHECK(layers[3] == social);
    CHECK(local.find_layer("social") == social);
    local.update(Pose2(6.0, 4.0, 0.0));
    CHECK(local.costmap().origin().x() == Approx(3.0));
    CHECK(local.costmap().origin().y() == Approx(1.0));
    CHECK(social->last_window == local.costmap().full_window());
    NavigationCostmap global = make_global_costmap(map);
    CHECK(global.costmap().size_x() == 240);
    CHECK_FALSE(global.layered().rolling_window());
    CHECK(global.layered().layers().size() == 3);
    CHECK(global.static_layer().map().size_x() == 240);
    CHECK(global.inflation_layer().params().inflation_radius == 0.55);
    CHECK(global.obstacle_layer().params().sources[0].obstacle_range == 2.5);

    LocalCostmapParams bad;
    bad.size_m = 0.0;
    CHECK_THROWS_WITH(make_local_costmap(map, bad), Catch::Contains("size_m"));
    bad = LocalCostmapParams{};
    bad.extra_layers.push_back(nullptr);
    CHECK_THROWS_WITH(make_local_costmap(map, bad), Catch::Contains("extra_layers"));
    GlobalCostmapParams gbad;
    gbad.inflation.inflation_radius = -1.0;
    CHECK_THROWS_WITH(make_global_costmap(map, gbad), Catch::Contains("inflation_radius"));
    CHECK_THROWS_AS(make_global_costmap(Costmap2D()), emonav::Error);
}

TEST_CASE("StaticLayer from_file loads the example map") {
    const std::string yaml = (emonav::test::source_dir() / "examples" / "maps" / "office.yaml").string();
    auto layer = std::make_shared<StaticLayer>(StaticLayer::from_file(yaml));
    CHECK(layer->map().size_x() == 240);
    CHECK(layer->name() == "static");
    CHECK_THROWS_WITH(StaticLayer::from_file("no_such_map.yaml"), Catch::Contains("no_such_map.yaml"));
}

TEST_CASE("ObstacleLayer sources mark and clear by their own flags") {
    ObstacleLayerParams p;
    p.footprint_clearing_enabled = false;
    ObservationSource marker;  // costmap_2d defaults: marking only
    marker.name = "marker";
    ObservationSource clearer = laser_source();
    clearer.name = "clearer";
    clearer.marking = false;
    p.sources = {marker, clearer};
    auto layer = std::make_shared<ObstacleLayer>(p);
    LayeredCostmap layered(100, 100, 0.05, Vec2(0, 0));
    layered.add_layer(layer);
    LaserScan scan;
    scan.angle_min = 0.0;
    scan.angle_increment = 0.1;
    scan.range_min = 0.0;
    scan.range_max = 5.0;
    scan.ranges = {1.0f};
    const Pose2 sensor(1.025, 1.025, 0.0);  // cell (20, 20), beam along +x to cell 40
    layer->add_scan(scan, sensor, 0);
    layered.update(sensor);
    CHECK(layer->grid().cost(40, 20) == cost::lethal);
    CHECK(layer->grid().cost(30, 20) == cost::unknown);  // the marking source does not clear
    scan.ranges = {2.0f};
    layer->add_scan(scan, sensor, 1);
    layered.update(sensor);
    CHECK(layer->grid().cost(40, 20) == cost::free_space);  // cleared by the clearing source
    CHECK(layer->grid().cost(60, 20) == cost::free_space);  // its end point is cleared, not marked
}
