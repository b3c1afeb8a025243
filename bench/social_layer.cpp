// Social layer update (set_people + update_bounds + reset of the dirty window + update_costs) with 1, 10
// and 50 people on a 200 x 200 window at 0.05 m, standing (the paper's scene) and walking at 1 m/s.
// Peer: a naive evaluation of the same cost formula at every cell of the window for every person.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "emonav/costmap/social_layer.hpp"
#include "emonav/proxemics.hpp"
#include "harness.hpp"

namespace {
using emonav::core::Vec2;
using namespace emonav::costmap;
using emonav::proxemics::Emotion;
using emonav::proxemics::Person;
using emonav::proxemics::ProxemicsPolicy;

std::vector<Person> make_people(int n, bool walking, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-4.5, 4.5), ang(-3.14159, 3.14159);
    std::vector<Person> people;
    for (int i = 0; i < n; ++i) {
        Person p;
        p.id = i;
        p.position = {pos(rng), pos(rng)};
        p.emotion = static_cast<Emotion>(i % 3);
        if (walking) {
            const double h = ang(rng);
            p.velocity = {std::cos(h), std::sin(h)};
        }
        people.push_back(p);
    }
    return people;
}

/// The naive peer: every cell of the window, every person, the formula with exp (as the ROS layer does per
/// cell), max combination. Per-person constants (radius, heading, variances) are computed once per update.
struct NaivePerson {
    Vec2 position;
    double radius, cos_h, sin_h, inv2var_front, inv2var;
};

void naive_update(Costmap2D& map, const std::vector<Person>& people, const ProxemicsPolicy& policy,
                  const SocialLayerParams& p, std::vector<NaivePerson>& scratch) {
    const double q_max = std::log(p.amplitude / p.cutoff);
    scratch.clear();
    for (const Person& person : people) {
        const double heading = person.heading();
        const double varx = p.covariance * (1.0 + person.velocity.norm() * p.factor);
        scratch.push_back({person.position, policy.radius(person), std::cos(heading), std::sin(heading),
                           1.0 / (2.0 * varx), 1.0 / (2.0 * p.covariance)});
    }
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x) {
            const Vec2 c = map.map_to_world(x, y);
            int best = 0;
            for (const NaivePerson& q : scratch) {
                const Vec2 d = c - q.position;
                const double h = d.norm();
                if (h <= q.radius) {
                    best = std::max(best, p.zone_cost);
                    continue;
                }
                const double mx = q.cos_h * d.x() + q.sin_h * d.y();
                const double my = -q.sin_h * d.x() + q.cos_h * d.y();
                const double f = (h - q.radius) / h;
                const double e = f * f * (mx * mx * (mx > 0.0 ? q.inv2var_front : q.inv2var) + my * my * q.inv2var);
                if (e > q_max) continue;
                best = std::max(best, static_cast<int>(p.amplitude * std::exp(-e)));
            }
            map.set_cost(x, y, static_cast<std::uint8_t>(best));
        }
}

/// Median thread CPU time of `repeats` calls of `f` [ns]: unlike wall time it leaves out the time the thread
/// was descheduled, which dominates on a shared, overloaded machine.
template <typename F>
double median_cpu_ns(F&& f, int repeats) {
    std::vector<double> samples;
    for (int i = 0; i < repeats; ++i) {
        timespec a{}, b{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
        f();
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
        samples.push_back(static_cast<double>(b.tv_sec - a.tv_sec) * 1e9 + static_cast<double>(b.tv_nsec - a.tv_nsec));
    }
    std::nth_element(samples.begin(), samples.begin() + static_cast<long>(samples.size() / 2), samples.end());
    return samples[samples.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    const auto options = emonav::bench::parse_options(argc, argv);
    const ProxemicsPolicy policy;
    const SocialLayerParams params;
    const unsigned size = options.smoke ? 60 : 200;
    for (bool walking : {false, true}) {
        for (int n : {1, 10, 50}) {
            const std::vector<Person> people = make_people(n, walking, 42u + static_cast<std::uint32_t>(n));
            Costmap2D map(size, size, 0.05, Vec2(-0.025 * size, -0.025 * size));
            SocialLayer layer(params);
            double t = 0.0;
            long written = 0;
            const auto ours = [&] {
                t += 0.1;
                layer.set_people(people, policy, t);
                WorldBounds bounds;
                UpdateContext ctx;
                ctx.time = t;
                layer.update_bounds(ctx, bounds);
                const CellWindow w = map.window_of(Vec2(bounds.min_x, bounds.min_y), Vec2(bounds.max_x, bounds.max_y));
                map.fill(w, cost::free_space);
                layer.update_costs(map, w);
                emonav::bench::do_not_optimize(map.data()[0]);
            };
            const double ours_ns = emonav::bench::median_ns(ours, options.repeats * 5, 3);
            const double ours_cpu_ns = median_cpu_ns(ours, options.repeats * 5);
            for (std::size_t i = 0; i < map.cell_count(); ++i) written += map.data()[i] != 0;
            Costmap2D peer_map(size, size, 0.05, Vec2(-0.025 * size, -0.025 * size));
            std::vector<NaivePerson> scratch;
            const auto peer = [&] {
                naive_update(peer_map, people, policy, params, scratch);
                emonav::bench::do_not_optimize(peer_map.data()[0]);
            };
            const double peer_ns = emonav::bench::median_ns(peer, options.smoke ? 1 : 5, 1);
            long differ = 0;
            for (std::size_t i = 0; i < map.cell_count(); ++i) differ += map.data()[i] != peer_map.data()[i];
            const std::string name = std::string("social_layer_") + (walking ? "walking_" : "standing_") +
                                     std::to_string(n) + "p_" + std::to_string(size) + "x" + std::to_string(size);
            emonav::bench::report(name, ours_ns, "naive_per_cell", peer_ns,
                                  "cpu_ns=" + std::to_string(static_cast<long>(ours_cpu_ns)) + " cells_written=" +
                                      std::to_string(written) + " cells_differing=" + std::to_string(differ));
        }
    }
    return 0;
}
