#pragma once
/// \file
/// Segmentation of a laser scan into clusters of nearby points (leg_tracker's region growing rule).

#include <cstdint>
#include <string_view>
#include <vector>

#include "emonav/core/laser_scan.hpp"

namespace emonav::perception {

/// Parameters of the segmentation. Defaults are leg_tracker's (angusleigh/leg_tracker,
/// detect_leg_clusters.cpp: cluster_dist_euclid, min_points_per_cluster, max_detect_distance).
struct SegmentationParams {
    /// [m] two valid points closer than this (within the beam window, see docs) join one cluster;
    /// leg_tracker `cluster_dist_euclid` 0.13. Must be > 0.
    double cluster_distance = 0.13;
    /// [points] clusters with fewer points are dropped; leg_tracker `min_points_per_cluster` 3. >= 1.
    int min_points = 3;
    /// [m] clusters whose centroid is farther from the sensor are dropped; leg_tracker
    /// `max_detect_distance` 10. Must be > 0.
    double max_range = 10.0;

    /// Throws emonav::Error naming SegmentationParams, the field and the value when out of range.
    void validate() const;
};

/// One cluster: a set of valid beams, stored as a range [begin, begin + count) of Segmentation::beams
/// (beam indices in increasing order).
struct Cluster {
    std::uint32_t begin = 0;                   ///< first entry in Segmentation::beams
    std::uint32_t count = 0;                   ///< number of beams (points)
    std::uint32_t first_beam = 0;              ///< lowest beam index
    std::uint32_t last_beam = 0;               ///< highest beam index
    core::Vec2 centroid = core::Vec2::Zero();  ///< mean of the points, sensor frame [m]
};

/// Output of Segmenter::segment, owned by the caller and reused across scans (no allocation once the
/// vectors have grown to the largest scan).
struct Segmentation {
    std::vector<Cluster> clusters;     ///< in order of their first beam
    std::vector<std::uint32_t> beams;  ///< beam indices, grouped by cluster
    std::vector<core::Vec2> points;    ///< the point of every beam of the scan (+inf for invalid beams) [m]
    std::vector<std::uint8_t> valid;   ///< 1 when the beam carries a return (see Segmenter::segment)
};

/// Splits scans into clusters. A beam is valid when its range r is finite and range_min < r < range_max.
/// Clusters are the connected components of the graph linking valid points closer than cluster_distance
/// (exact: every pair of points that close is found, see docs/perception.md; leg_tracker's region growing
/// checks a slightly narrower beam window). Clusters with fewer than min_points points or a centroid
/// farther than max_range are dropped.
/// Cost: the sum over beams of the beam window that can hold a point within cluster_distance (a few beams
/// for real scanners); when that sum would exceed 64 x beams (tiny angle increments, e.g. fuzzed or
/// synthetic scans), an exact grid search over the points is used instead, so no scan is quadratic
/// unless it has two dense blobs of points just over cluster_distance apart.
/// Not thread-safe (scratch buffers); one Segmenter per thread.
class Segmenter {
public:
    /// Throws emonav::Error when `params` are invalid.
    explicit Segmenter(const SegmentationParams& params = {});

    /// Segments `scan` into `out` (cleared first). Throws emonav::Error when scan.validate() fails.
    /// No allocation once `out` and the scratch buffers have grown to the scan size.
    void segment(const core::LaserScan& scan, Segmentation& out);

    const SegmentationParams& params() const { return params_; }

private:
    std::uint32_t find(std::uint32_t i);
    std::uint32_t unite(std::uint32_t a, std::uint32_t b);
    void link_by_grid(const Segmentation& out, double d2, double cell);

    struct GridPoint {
        std::int64_t cx, cy;  // cell of the point
        std::uint32_t beam;
    };

    SegmentationParams params_;
    std::vector<std::uint32_t> parent_;
    std::vector<std::uint32_t> count_;
    std::vector<std::uint32_t> window_end_;  // per valid beam: one past the last beam its window reaches
    std::vector<std::int32_t> cluster_of_root_;
    std::vector<double> cos_, sin_;     // beam directions of the last scan geometry
    std::vector<GridPoint> grid_;       // grid search (dense scans): points sorted by cell
    std::vector<std::uint32_t> cells_;  // first index in grid_ of each cell, then grid_.size()
    double cached_angle_min_ = 0.0;
    double cached_increment_ = 0.0;
};

}  // namespace emonav::perception

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/perception/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/perception/impl/segmentation.hpp"
#endif
