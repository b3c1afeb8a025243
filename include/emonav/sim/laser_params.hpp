#pragma once
/// \file
/// Parameters of the simulated planar laser, with the two presets: a dense scanner for leg detection and
/// Pepper's own sparse merged laser.

#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "emonav/core/error.hpp"
#include "emonav/core/geometry.hpp"

namespace emonav::sim {

/// A simulated 2D laser. Beam i points at angle_min() + i * angle_increment() in the sensor frame; the
/// sensor sits at `mount` in the robot's base frame. Plain data; validate() before use.
struct LaserParams {
    /// Preset name it was built from ("dense", "pepper" or "custom"); informational.
    std::string preset = "dense";
    /// Number of beams [-], >= 2. Dense default 720: 0.375 deg resolution over 270 deg, between the
    /// Hokuyo UTM-30LX (0.25 deg) and the leg_tracker training scans (768 beams over 270 deg, 0.35 deg),
    /// so that a 0.12 m leg at 5 m still returns >= 3 points (leg_tracker's min_points_per_cluster).
    int beams = 720;
    /// Field of view from the first to the last beam [rad], in (0, 2 pi]. Dense: 270 deg (Hokuyo-class).
    double fov = core::deg_to_rad(270.0);
    /// Minimum valid range [m]. Dense: 0.05 (below the leg_tracker scans' 0.03 would include the robot).
    double range_min = 0.05;
    /// Maximum range [m]. Dense: 10 m, leg_tracker's max_detect_distance.
    double range_max = 10.0;
    /// Scan rate [Hz], > 0. Dense: 10 Hz, the control rate (naoqi_driver also publishes its scan at 10 Hz).
    double rate_hz = 10.0;
    /// Standard deviation of additive Gaussian range noise [m], >= 0. 0.01: the Gazebo Pepper/Hokuyo noise.
    double noise_std = 0.01;
    /// Probability that a beam with a return reports none (NaN) [-], in [0, 1).
    double dropout = 0.0;
    /// Probability [-] that a beam next to a depth edge (two neighbouring returns more than 0.05 m apart)
    /// returns a mixed pixel: a range drawn uniformly between the two surfaces (the beam's footprint
    /// straddles the edge), labelled as the surface it lies nearer to; in [0, 1]. 0: exact edges.
    double mixed_pixels = 0.0;
    /// Sensor pose in the robot base frame [m, rad]. Default: at the base centre, facing forward.
    core::Pose2 mount{0.0, 0.0, 0.0};
    /// Beam index ranges [first, last) that never return (NaN), e.g. the gaps between Pepper's three lasers.
    std::vector<std::pair<int, int>> blank_ranges;

    /// Angle between beams [rad]: fov / (beams - 1).
    double angle_increment() const { return fov / static_cast<double>(beams - 1); }
    /// Angle of the first beam in the sensor frame [rad]: -fov / 2 (symmetric about the sensor's +x).
    double angle_min() const { return -0.5 * fov; }

    /// The dense default (values above).
    static LaserParams dense() { return LaserParams{}; }

    /// Pepper's merged surround laser as naoqi_driver publishes it (social-metrics-pepper reference 4.1):
    /// 61 beams at 240/61 deg spacing, ordered right 15 | 8 blank | front 15 | 8 blank | left 15,
    /// 0.1-3.0 m, 10 Hz, Gazebo noise 0.01 m. All beams are cast from the base centre (the real lasers sit
    /// within 0.1 m of it). The fan is centred: first beam at -30 beams, last at +30 beams.
    static LaserParams pepper() {
        LaserParams p;
        p.preset = "pepper";
        p.beams = 61;
        p.fov = 60.0 * (core::deg_to_rad(240.0) / 61.0);
        p.range_min = 0.1;
        p.range_max = 3.0;
        p.rate_hz = 10.0;
        p.noise_std = 0.01;
        p.dropout = 0.0;
        p.blank_ranges = {{15, 23}, {38, 46}};
        return p;
    }

    /// The preset called `name` ("dense" | "pepper"); throws emonav::Error naming `where` otherwise.
    static LaserParams from_preset(std::string_view name, std::string_view where = "LaserParams") {
        if (name == "dense") return dense();
        if (name == "pepper") return pepper();
        throw field_error(where, "preset", name, "expected dense or pepper");
    }

    /// Throws emonav::Error naming the field when a value is out of range.
    void validate(std::string_view where = "LaserParams") const {
        require(beams >= 2 && beams <= 100000, where, "beams", beams, "must be in [2, 100000]");
        require(std::isfinite(fov) && fov > 0.0 && fov <= 2.0 * core::kPi + 1e-12, where, "fov", fov,
                "must be in (0, 2 pi] rad");
        require(std::isfinite(range_min) && range_min >= 0.0, where, "range_min", range_min, "must be >= 0");
        require(std::isfinite(range_max) && range_max > range_min, where, "range_max", range_max,
                "must be finite and > range_min");
        require(std::isfinite(rate_hz) && rate_hz > 0.0, where, "rate_hz", rate_hz, "must be > 0");
        require(std::isfinite(noise_std) && noise_std >= 0.0, where, "noise_std", noise_std, "must be >= 0");
        require(std::isfinite(dropout) && dropout >= 0.0 && dropout < 1.0, where, "dropout", dropout,
                "must be in [0, 1)");
        require(std::isfinite(mixed_pixels) && mixed_pixels >= 0.0 && mixed_pixels <= 1.0, where, "mixed_pixels",
                mixed_pixels, "must be in [0, 1]");
        mount.validate(std::string(where) + ".mount");
        for (const auto& r : blank_ranges)
            require(r.first >= 0 && r.first < r.second && r.second <= beams, where, "blank_ranges",
                    std::to_string(r.first) + ".." + std::to_string(r.second),
                    "must satisfy 0 <= first < last <= beams");
    }
};

}  // namespace emonav::sim
