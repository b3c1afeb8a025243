// Labelled scans from scenarios and an in-process leg forest.
#include "emonav_harness/leg_training.hpp"

#include <cmath>

#include "emonav/perception/leg_training.hpp"

namespace emonav::sim {

perception::RandomForest train_leg_forest(const std::vector<Scenario>& scenarios, int trees, std::uint64_t seed) {
    std::vector<perception::LabelledScan> scans;
    for (const Scenario& sc : scenarios) {
        long id = 0;
        record_labelled_scans(sc, [&](const ScanRecord& r) {
            perception::LabelledScan ls;
            ls.dataset = "emonav_sim";
            ls.file = sc.name;
            ls.topic = "/scan";
            ls.scan_id = id++;
            ls.stamp = r.time;
            ls.scan = r.scan;
            for (std::size_t i = 0; i < ls.scan.size(); ++i)
                if (!ls.scan.is_valid(i)) ls.scan.ranges[i] = NAN;
            ls.labels.assign(r.labels.begin(), r.labels.end());
            scans.push_back(std::move(ls));
        });
    }
    perception::LegTrainingParams params;
    params.forest.trees = trees;
    params.forest.seed = seed;
    return perception::train_leg_model(scans, params);
}

}  // namespace emonav::sim
