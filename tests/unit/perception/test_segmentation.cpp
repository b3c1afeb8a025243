#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <random>

#include "emonav/perception/segmentation.hpp"
#include "scan_shapes.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
/// Brute force: components of the "closer than d" graph over all pairs of valid beams.
std::vector<int> brute_components(const core::LaserScan& s, double d) {
    const std::size_t n = s.size();
    std::vector<int> comp(n, -1);
    auto valid = [&](std::size_t i) {
        const double r = s.ranges[i];
        return std::isfinite(r) && r > s.range_min && r < s.range_max;
    };
    int next = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!valid(i) || comp[i] >= 0) continue;
        std::vector<std::size_t> stack{i};
        comp[i] = next;
        while (!stack.empty()) {
            const std::size_t q = stack.back();
            stack.pop_back();
            for (std::size_t j = 0; j < n; ++j)
                if (valid(j) && comp[j] < 0 && (s.point(j) - s.point(q)).norm() < d) {
                    comp[j] = next;
                    stack.push_back(j);
                }
        }
        ++next;
    }
    return comp;
}
}  // namespace

TEST_CASE("segmentation separates two legs and a wall") {
    const auto scan = test::cast_scan({{{1.5, 0.2}, 0.06}, {{1.5, -0.2}, 0.06}}, {{{4.0, -3.0}, {4.0, 3.0}}});
    Segmenter seg;
    Segmentation out;
    seg.segment(scan, out);
    // The wall is cut in three pieces by the legs' shadows, plus the two legs.
    REQUIRE(out.clusters.size() == 5);
    int legs = 0;
    for (const auto& c : out.clusters) {
        if (c.centroid.x() < 2.0) {
            ++legs;
            CHECK(std::abs(std::abs(c.centroid.y()) - 0.2) < 0.05);
        }
        for (std::uint32_t m = 1; m < c.count; ++m) CHECK(out.beams[c.begin + m] > out.beams[c.begin + m - 1]);
        CHECK(out.beams[c.begin] == c.first_beam);
        CHECK(out.beams[c.begin + c.count - 1] == c.last_beam);
    }
    CHECK(legs == 2);
}

TEST_CASE("segmentation handles invalid beams min points and max range") {
    core::LaserScan s;
    s.angle_min = -0.1;
    s.angle_increment = 0.01;
    s.range_min = 0.05;
    s.range_max = 20.0;
    s.ranges.assign(21, 2.0f);
    s.ranges[10] = NAN;   // splits? no: 2 cm apart beams across one missing beam stay within 0.13 m
    s.ranges[3] = 0.01f;  // below range_min: invalid
    Segmenter seg;
    Segmentation out;
    seg.segment(s, out);
    REQUIRE(out.clusters.size() == 1);
    CHECK(out.clusters[0].count == 19);
    CHECK(out.valid[3] == 0);
    CHECK(out.valid[10] == 0);

    // Everything beyond max_range is dropped.
    s.ranges.assign(21, 12.0f);
    seg.segment(s, out);
    CHECK(out.clusters.empty());
    // Isolated points are dropped by min_points.
    s.ranges.assign(21, NAN);
    s.ranges[4] = 1.0f;
    s.ranges[5] = 1.0f;
    seg.segment(s, out);
    CHECK(out.clusters.empty());
    SegmentationParams p;
    p.min_points = 2;
    Segmenter seg2(p);
    seg2.segment(s, out);
    CHECK(out.clusters.size() == 1);
    // All beams invalid.
    s.ranges.assign(21, NAN);
    seg.segment(s, out);
    CHECK(out.clusters.empty());
}

TEST_CASE("segmentation equals brute-force components on random scans") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        core::LaserScan s;
        s.angle_min = -1.5;
        s.angle_increment = trial % 2 ? 0.0061 : -0.02;
        s.range_min = 0.03;
        s.range_max = 11.0;
        const int n = 50 + trial * 7;
        double r = 0.1 + 3.0 * u(rng);
        for (int i = 0; i < n; ++i) {
            if (u(rng) < 0.1) r = 0.05 + 6.0 * u(rng);
            r += 0.03 * (u(rng) - 0.5);
            s.ranges.push_back(u(rng) < 0.05 ? NAN : static_cast<float>(std::max(0.01, r)));
        }
        SegmentationParams p;
        p.min_points = 1;
        p.max_range = 100.0;
        Segmenter seg(p);
        Segmentation out;
        seg.segment(s, out);
        const auto comp = brute_components(s, p.cluster_distance);
        // Each cluster is exactly one brute-force component.
        std::size_t covered = 0;
        for (const auto& c : out.clusters) {
            const int id = comp[out.beams[c.begin]];
            std::size_t size = 0;
            for (int v : comp) size += (v == id);
            CHECK(size == c.count);
            for (std::uint32_t m = 0; m < c.count; ++m) CHECK(comp[out.beams[c.begin + m]] == id);
            covered += c.count;
        }
        std::size_t valid = 0;
        for (int v : comp) valid += (v >= 0);
        CHECK(covered == valid);
    }
}

TEST_CASE("segmentation params are validated") {
    SegmentationParams p;
    p.cluster_distance = 0.0;
    CHECK_THROWS_AS(Segmenter(p), Error);
    p = {};
    p.min_points = 0;
    CHECK_THROWS_WITH(Segmenter(p), Catch::Contains("SegmentationParams: min_points = 0"));
    p = {};
    p.max_range = NAN;
    CHECK_THROWS_AS(p.validate(), Error);
    core::LaserScan empty;
    Segmenter seg;
    Segmentation out;
    CHECK_THROWS_AS(seg.segment(empty, out), Error);
}

namespace {
/// Each cluster of `out` is exactly one brute-force component and every valid beam is covered.
void check_against_brute_force(const core::LaserScan& s, const SegmentationParams& p, const Segmentation& out) {
    const auto comp = brute_components(s, p.cluster_distance);
    std::vector<std::size_t> size(s.size() + 1, 0);
    for (int v : comp)
        if (v >= 0) ++size[static_cast<std::size_t>(v)];
    std::size_t covered = 0;
    for (const auto& c : out.clusters) {
        const int id = comp[out.beams[c.begin]];
        CHECK(size[static_cast<std::size_t>(id)] == c.count);
        for (std::uint32_t m = 0; m < c.count; ++m) CHECK(comp[out.beams[c.begin + m]] == id);
        covered += c.count;
    }
    std::size_t valid = 0;
    for (int v : comp) valid += (v >= 0);
    CHECK(covered == valid);
}
}  // namespace

TEST_CASE("segmentation of dense scans uses the grid search and equals brute force") {
    // Tiny angle increments (thousands of beams within cluster_distance of each other) take the grid
    // path; the components must still be exactly those of the brute-force graph.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 12; ++trial) {
        core::LaserScan s;
        s.angle_min = -0.3;
        s.angle_increment = trial % 2 ? 2e-5 : -7e-5;
        s.range_min = 0.0;
        s.range_max = 8.0;
        const int n = 1500 + 150 * trial;
        double r = 0.05 + 2.0 * u(rng);
        for (int i = 0; i < n; ++i) {
            if (u(rng) < 0.01) r = 0.02 + 4.0 * u(rng);  // jumps split the scan into components
            r += 0.01 * (u(rng) - 0.5);
            s.ranges.push_back(u(rng) < 0.05 ? NAN : static_cast<float>(std::max(0.005, r)));
        }
        SegmentationParams p;
        p.min_points = 1;
        p.max_range = 100.0;
        Segmenter seg(p);
        Segmentation out;
        seg.segment(s, out);
        check_against_brute_force(s, p, out);
    }
}

TEST_CASE("segmentation of a huge scan at a tiny increment stays fast") {
    // Found by fuzz/fuzz_scan.cpp: 200 000+ beams at a tiny increment took seconds (the beam window covered
    // every beam). With the grid search it is linear in the beams.
    core::LaserScan s;
    s.angle_min = 0.0;
    s.angle_increment = 1e-7;
    s.range_min = 0.0;
    s.range_max = 10.0;
    s.ranges.assign(262144, 2.0f);
    for (std::size_t i = 0; i < s.ranges.size(); i += 1000) s.ranges[i] = NAN;
    Segmenter seg;
    Segmentation out;
    const auto t0 = std::chrono::steady_clock::now();
    seg.segment(s, out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(seconds < 2.0);               // the window search took minutes here
    REQUIRE(out.clusters.size() == 1);  // all points lie within 0.06 mm of each other
    CHECK(out.clusters[0].count == 262144 - 263);
}
