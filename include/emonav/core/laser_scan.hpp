#pragma once
/// \file
/// A planar laser scan with the fields of sensor_msgs/LaserScan, free of any middleware type.

#include <cmath>
#include <cstddef>
#include <string_view>
#include <vector>

#include "emonav/core/error.hpp"
#include "emonav/core/geometry.hpp"

namespace emonav::core {

/// One sweep of a planar range finder, in the sensor's frame (REP-103: beam angle 0 along +x, CCW positive).
/// Beam i points at angle_min + i * angle_increment. A range that is NaN, infinite, below range_min or
/// above range_max means "no return" for that beam (sensor_msgs/LaserScan semantics).
struct LaserScan {
    double angle_min = 0.0;          ///< angle of the first beam [rad]
    double angle_increment = 0.0;    ///< angle between beams [rad]; negative for clockwise scanners; != 0
    double time_increment = 0.0;     ///< time between beams [s] (informational)
    double scan_time = 0.0;          ///< time between scans [s] (informational)
    double range_min = 0.0;          ///< minimum valid range [m], >= 0
    double range_max = 0.0;          ///< maximum valid range [m], > range_min
    std::vector<float> ranges;       ///< [m], one per beam
    std::vector<float> intensities;  ///< optional, empty or one per beam

    std::size_t size() const { return ranges.size(); }
    /// The last beam's angle, sensor_msgs' angle_max [rad].
    double angle_max() const {
        return ranges.empty() ? angle_min : angle_min + angle_increment * static_cast<double>(ranges.size() - 1);
    }
    /// The angle of beam i [rad].
    double angle(std::size_t i) const { return angle_min + angle_increment * static_cast<double>(i); }
    /// True when beam i carries a return: finite and within [range_min, range_max].
    bool is_valid(std::size_t i) const {
        const double r = ranges[i];
        return std::isfinite(r) && r >= range_min && r <= range_max;
    }
    /// The end point of beam i in the sensor frame [m] (meaningful only for finite ranges).
    Vec2 point(std::size_t i) const {
        const double a = angle(i);
        const double r = ranges[i];
        return {r * std::cos(a), r * std::sin(a)};
    }

    /// Checks the header fields and sizes. Individual bad ranges (NaN, inf, negative) are not an error:
    /// they are beams without a return. Throws emonav::Error naming the field on: an empty scan,
    /// non-finite angle_min, zero or non-finite angle_increment, negative or non-finite range_min,
    /// range_max not above range_min, intensities present with a size different from ranges.
    void validate(std::string_view what = "LaserScan") const {
        require(!ranges.empty(), what, "ranges.size()", ranges.size(), "scan has no beams");
        require(std::isfinite(angle_min), what, "angle_min", angle_min, "must be finite");
        require(std::isfinite(angle_increment) && angle_increment != 0.0, what, "angle_increment", angle_increment,
                "must be finite and non-zero");
        require(std::isfinite(range_min) && range_min >= 0.0, what, "range_min", range_min, "must be finite and >= 0");
        require(std::isfinite(range_max) && range_max > range_min, what, "range_max", range_max,
                "must be finite and > range_min");
        require(intensities.empty() || intensities.size() == ranges.size(), what, "intensities.size()",
                intensities.size(), "must be 0 or equal to ranges.size()");
    }
};

}  // namespace emonav::core
