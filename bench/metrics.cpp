// Metrics: SII over 20 people, and the robot-person surface distance with FCL (GJK/EPA via libccd)
// against the analytic cylinder distance (|c1 - c2| - r1 - r2) as the peer, for the Pepper cylinder and
// box; plus a full EpisodeRecorder step with 20 people.
#include <emonav/metrics.hpp>

#include <random>
#include <string>
#include <vector>

#include "harness.hpp"

int main(int argc, char** argv) {
    namespace em = emonav::metrics;
    using emonav::core::Pose2;
    using emonav::core::Vec2;
    const auto options = emonav::bench::parse_options(argc, argv);
    const int batches = options.smoke ? 10 : 1000;

    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    std::vector<em::HumanState> people(20);
    for (std::size_t i = 0; i < people.size(); ++i) {
        people[i].id = static_cast<int>(i);
        people[i].position = Vec2(u(rng), u(rng));
        people[i].velocity = Vec2(0.1 * u(rng), 0.1 * u(rng));
        people[i].personal_distance = (i % 3 == 0) ? 0.5 : (i % 3 == 1 ? 1.0 : 1.5);
    }
    std::vector<Pose2> robots(64);
    for (Pose2& r : robots) r = Pose2(u(rng), u(rng), u(rng));

    double sink = 0.0;
    // SII of 20 people, per robot pose (ns per call = median / (batches * robots)).
    const double calls = static_cast<double>(batches) * static_cast<double>(robots.size());
    const double sii = emonav::bench::median_ns(
        [&] {
            for (int b = 0; b < batches; ++b)
                for (const Pose2& r : robots) sink += em::sii_true(r.position, people);
        },
        options.repeats);
    emonav::bench::report("metrics_sii_20_people", sii / calls, "", 0.0, "unit=per_call");

    // Surface distance per robot-person pair: FCL vs analytic.
    for (const auto shape : {em::RobotShape::cylinder, em::RobotShape::box}) {
        em::RobotBodyParams p;
        p.shape = shape;
        em::ClearanceChecker fcl(p, em::ClearanceBackend::fcl);
        const double pairs = calls * static_cast<double>(people.size());
        const double fcl_ns = emonav::bench::median_ns(
            [&] {
                for (int b = 0; b < batches / 10 + 1; ++b)
                    for (const Pose2& r : robots)
                        for (const em::HumanState& h : people) sink += fcl.query(r, h.position, h.body_radius).distance;
            },
            options.repeats);
        const double analytic_ns = emonav::bench::median_ns(
            [&] {
                for (int b = 0; b < batches / 10 + 1; ++b)
                    for (const Pose2& r : robots)
                        for (const em::HumanState& h : people)
                            sink += em::analytic_clearance(p, r, h.position, h.body_radius).distance;
            },
            options.repeats);
        // Accuracy of FCL against the closed form over the same pairs.
        double max_err = 0.0;
        for (const Pose2& r : robots)
            for (const em::HumanState& h : people) {
                const double e = std::abs(fcl.query(r, h.position, h.body_radius).distance -
                                          em::analytic_clearance(p, r, h.position, h.body_radius).distance);
                max_err = std::max(max_err, e);
            }
        const double n = pairs / static_cast<double>(batches) * static_cast<double>(batches / 10 + 1);
        const std::string name =
            shape == em::RobotShape::cylinder ? "metrics_fcl_distance_cylinder_pair" : "metrics_fcl_distance_box_pair";
        emonav::bench::report(name, fcl_ns / n, "analytic", analytic_ns / n,
                              "unit=per_pair max_abs_err_m=" + std::to_string(max_err));
    }

    // One EpisodeRecorder step with 20 people (FCL backend), per step.
    em::EpisodeParams ep;
    ep.reserve_steps = 4096;
    ep.keep_sii_series = false;
    em::EpisodeRecorder rec(ep);
    double t = 0.0;
    const int steps = options.smoke ? 20 : 2000;
    const double step_ns = emonav::bench::median_ns(
        [&] {
            for (int k = 0; k < steps; ++k) {
                t += 0.1;
                sink += rec.record(t, robots[static_cast<std::size_t>(k) % robots.size()], people).sii_true;
            }
        },
        options.repeats);
    emonav::bench::report("metrics_episode_step_20_people", step_ns / steps, "", 0.0, "unit=per_step");
    emonav::bench::do_not_optimize(sink);
    return 0;
}
