// Leg detection and people tracking end to end on synthetic scans: a room with a table and two people
// walking past each other. A small forest is trained on labelled synthetic scans, then LegDetector and
// PeopleTracker run scan by scan, as in a robot's control loop. Prints the tracked people once a second.
#include <emonav/perception.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace en = emonav;
namespace ep = emonav::perception;

namespace {

struct Circle {
    en::core::Vec2 c;
    double r;
};
struct Segment {
    en::core::Vec2 a, b;
};

/// Ray-casts circles (legs) and segments (walls, furniture) from the origin; labels leg beams 1, others 0.
ep::LabelledScan cast(const std::vector<Circle>& legs, const std::vector<Segment>& walls, std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, 0.005);
    ep::LabelledScan ls;
    ls.file = "synthetic";
    auto& s = ls.scan;
    s.angle_min = -2.356194496;
    s.angle_increment = 0.006135923;
    s.range_min = 0.03;
    s.range_max = 11.0;
    s.ranges.resize(768);
    ls.labels.resize(768);
    for (std::size_t i = 0; i < 768; ++i) {
        const double a = s.angle(i);
        const en::core::Vec2 d(std::cos(a), std::sin(a));
        double best = std::numeric_limits<double>::infinity();
        bool leg = false;
        for (const auto& c : legs) {
            const double b = d.dot(c.c), disc = b * b - (c.c.squaredNorm() - c.r * c.r);
            const double t = disc >= 0.0 ? b - std::sqrt(disc) : -1.0;
            if (t > 0.0 && t < best) {
                best = t;
                leg = true;
            }
        }
        for (const auto& w : walls) {
            const en::core::Vec2 e = w.b - w.a;
            const double den = d.x() * e.y() - d.y() * e.x();
            if (std::abs(den) < 1e-12) continue;
            const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
            const double u = (w.a.x() * d.y() - w.a.y() * d.x()) / den;
            if (t > 0.0 && u >= 0.0 && u <= 1.0 && t < best) {
                best = t;
                leg = false;
            }
        }
        const bool hit = best < s.range_max;
        s.ranges[i] = hit ? static_cast<float>(best + noise(rng)) : std::numeric_limits<float>::quiet_NaN();
        ls.labels[i] = hit ? (leg ? ep::kBeamLeg : ep::kBeamNotLeg) : ep::kBeamUnknown;
    }
    return ls;
}

/// A room 8 m x 6 m around the sensor, and a table.
std::vector<Segment> room() {
    return {{{-2.0, -3.0}, {6.0, -3.0}}, {{6.0, -3.0}, {6.0, 3.0}}, {{6.0, 3.0}, {-2.0, 3.0}}, {{3.0, 1.2}, {3.8, 1.2}},
            {{3.8, 1.2}, {3.8, 1.8}},    {{3.8, 1.8}, {3.0, 1.8}},  {{3.0, 1.8}, {3.0, 1.2}}};
}

/// The two legs of a person at centre c walking along +-x.
void add_legs(const en::core::Vec2& c, double dir, double t, std::vector<Circle>& legs) {
    const double swing = 0.15 * std::sin(2.0 * en::core::kPi * 0.9 * t);
    legs.push_back({c + en::core::Vec2(dir * swing, 0.1), 0.055});
    legs.push_back({c + en::core::Vec2(-dir * swing, -0.1), 0.055});
}

}  // namespace

int main() {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);

    // 1. Labelled training scans: people at random places in the room.
    std::vector<ep::LabelledScan> train;
    for (int k = 0; k < 150; ++k) {
        std::vector<Circle> legs;
        for (int p = 0; p < 3; ++p)
            add_legs({0.8 + 4.5 * u(rng), -2.5 + 5.0 * u(rng)}, u(rng) < 0.5 ? 1.0 : -1.0, 10.0 * u(rng), legs);
        train.push_back(cast(legs, room(), rng));
    }
    ep::LegSamples samples;
    ep::extract_leg_samples(train, {}, samples);
    ep::ForestParams params;
    params.trees = 30;
    params.active_features = ep::leg_feature_indices(ep::LegFeatureSet::robust);
    ep::OutOfBag oob;
    ep::LegDetector detector(ep::RandomForest::train(samples.set, params, &oob));
    std::printf("trained on %zu clusters, out-of-bag accuracy %.3f\n", samples.set.rows(), oob.accuracy);

    // 2. The loop: two people pass each other 0.6 m apart, scans at 10 Hz.
    ep::PeopleTracker tracker;
    for (int k = 0; k <= 50; ++k) {
        const double t = 0.1 * k;
        std::vector<Circle> legs;
        add_legs({0.5 + 0.8 * t, 0.3}, 1.0, t, legs);
        add_legs({4.5 - 0.8 * t, -0.3}, -1.0, t + 0.4, legs);
        const auto scan = cast(legs, room(), rng);
        const auto& people = tracker.update(detector.detect(scan.scan), t);
        if (k % 10 == 0) {
            std::printf("t=%.1f s: %zu people", t, people.size());
            for (const auto& p : people)
                std::printf("  [id %d at (%.2f, %.2f) m, v (%.2f, %.2f) m/s]", p.id, p.position.x(), p.position.y(),
                            p.velocity.x(), p.velocity.y());
            std::printf("\n");
        }
    }
    return tracker.people().size() == 2 ? 0 : 1;
}
