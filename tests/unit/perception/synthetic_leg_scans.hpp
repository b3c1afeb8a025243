#pragma once
// Test utility: labelled scans of legs (circles of 4-7 cm radius) among walls and boxes (segments), in
// `recordings` recordings named synthetic_<k> (scan s belongs to recording s mod recordings).
#include <random>
#include <string>
#include <vector>

#include "emonav/perception/scan_csv.hpp"
#include "scan_shapes.hpp"

namespace emonav::test {

inline std::vector<perception::LabelledScan> synthetic_leg_scans(int count, unsigned seed, int recordings) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<perception::LabelledScan> out;
    for (int s = 0; s < count; ++s) {
        std::vector<CircleShape> legs;
        std::vector<SegmentShape> clutter;
        for (int k = 0; k < 3; ++k) {
            const double r = 1.0 + 4.0 * u(rng), a = -1.5 + 3.0 * u(rng);
            const core::Vec2 c(r * std::cos(a), r * std::sin(a));
            legs.push_back({c, 0.04 + 0.03 * u(rng)});
        }
        for (int k = 0; k < 4; ++k) {
            const double r = 1.0 + 5.0 * u(rng), a = -2.0 + 4.0 * u(rng), len = 0.2 + 1.5 * u(rng), o = 3.0 * u(rng);
            const core::Vec2 c(r * std::cos(a), r * std::sin(a)), d(std::cos(o), std::sin(o));
            clutter.push_back({c - 0.5 * len * d, c + 0.5 * len * d});
        }
        perception::LabelledScan ls;
        ls.dataset = "synthetic";
        ls.file = "synthetic_" + std::to_string(s % recordings);
        ls.topic = "/scan";
        ls.scan_id = s / recordings;
        ls.stamp = 0.1 * static_cast<double>(s / recordings);
        ls.scan = cast_scan(legs, clutter);
        ls.labels.assign(ls.scan.size(), perception::kBeamUnknown);
        for (std::size_t i = 0; i < ls.scan.size(); ++i) {
            if (!ls.scan.is_valid(i)) continue;
            const core::Vec2 p = ls.scan.point(i);
            bool leg = false;
            for (const auto& c : legs) leg = leg || std::abs((p - c.center).norm() - c.radius) < 1e-3;
            ls.labels[i] = leg ? perception::kBeamLeg : perception::kBeamNotLeg;
        }
        out.push_back(std::move(ls));
    }
    return out;
}

}  // namespace emonav::test
