// Core geometry: integrating a body twist over a batch of poses (used by every DWA rollout).
// Peer: the same integration written with Eigen's Isometry2d, the textbook way.
#include <emonav/core.hpp>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "harness.hpp"

int main(int argc, char** argv) {
    namespace en = emonav;
    const auto options = en::bench::parse_options(argc, argv);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<en::core::Pose2> poses(10000);
    for (auto& p : poses) p = en::core::Pose2(u(rng) * 5, u(rng) * 5, u(rng) * 3);
    const en::core::Twist2 twist{0.4, 0.1, 0.8};

    double sink = 0.0;
    const double ours = en::bench::median_ns(
        [&] {
            for (const auto& p : poses) sink += en::core::integrate(p, twist, 0.05).yaw;
        },
        options.repeats);
    const double peer = en::bench::median_ns(
        [&] {
            for (const auto& p : poses) {
                Eigen::Isometry2d T = Eigen::Translation2d(p.position) * Eigen::Rotation2Dd(p.yaw);
                Eigen::Isometry2d step =
                    Eigen::Translation2d(twist.vx * 0.05, twist.vy * 0.05) * Eigen::Rotation2Dd(twist.wz * 0.05);
                sink += Eigen::Rotation2Dd((T * step).rotation()).angle();
            }
        },
        options.repeats);
    en::bench::do_not_optimize(sink);
    en::bench::report("core_integrate_10k", ours, "eigen_isometry_euler", peer);
    return 0;
}
