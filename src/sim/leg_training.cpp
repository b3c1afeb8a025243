// Labelled scans from scenarios and an in-process leg forest.
#include "emonav/sim/leg_training.hpp"

#include <cmath>

#include "emonav/perception/leg_dataset.hpp"
#include "emonav/sim/straight_driver.hpp"

namespace emonav::sim {

long record_labelled_scans(const Scenario& sc,
                           const std::function<void(double, const core::LaserScan&, const BeamLabels&)>& sink) {
    World world(sc);
    core::LaserScan scan;
    BeamLabels labels;
    long count = 0;
    const long ticks = static_cast<long>(std::ceil(sc.duration * sc.control_rate - 1e-9));
    for (long k = 0; k <= ticks; ++k) {
        if (world.scan_due()) {
            world.laser_scan(scan, &labels);
            sink(world.time(), scan, labels);
            ++count;
        }
        if (k == ticks) break;
        const core::Pose2 pose = world.robot_pose();
        if ((pose.position - sc.goal.position).norm() <= sc.goal_tolerance) break;
        world.step(straight_to_goal(pose, sc.goal.position, 0.4, sc.goal_tolerance));
    }
    return count;
}

perception::RandomForest train_leg_forest(const std::vector<Scenario>& scenarios, int trees, std::uint64_t seed) {
    std::vector<perception::LabelledScan> scans;
    for (const Scenario& sc : scenarios) {
        long id = 0;
        record_labelled_scans(sc, [&](double t, const core::LaserScan& scan, const BeamLabels& labels) {
            perception::LabelledScan ls;
            ls.dataset = "emonav_sim";
            ls.file = sc.name;
            ls.topic = "/scan";
            ls.scan_id = id++;
            ls.stamp = t;
            ls.scan = scan;
            for (std::size_t i = 0; i < ls.scan.size(); ++i)
                if (!ls.scan.is_valid(i)) ls.scan.ranges[i] = NAN;
            ls.labels.assign(labels.begin(), labels.end());
            scans.push_back(std::move(ls));
        });
    }
    perception::LegSamples samples;
    perception::extract_leg_samples(scans, perception::SegmentationParams{}, samples);
    perception::ForestParams fp;
    fp.trees = trees;
    fp.seed = seed;
    fp.out_of_bag = false;
    return perception::RandomForest::train(samples.set, fp);
}

}  // namespace emonav::sim
