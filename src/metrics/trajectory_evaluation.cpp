// evaluate_trajectory: an EpisodeRecorder over a recorded trajectory (emonav::emonav, beside the recorder;
// the CSV reading and writing of trajectory_csv.hpp is in emonav::io).
#include <algorithm>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/metrics/episode.hpp"
#include "emonav/metrics/trajectory_csv.hpp"

namespace emonav::metrics {

EpisodeMetrics evaluate_trajectory(const Trajectory& trajectory, const EpisodeParams& params,
                                   std::vector<SiiSample>* series) {
    EpisodeParams p = params;
    p.reserve_steps = std::max(p.reserve_steps, trajectory.steps.size());
    p.keep_sii_series = series != nullptr;
    EpisodeRecorder rec(p);
    for (std::size_t i = 0; i < trajectory.steps.size(); ++i) {
        const TrajectoryStep& s = trajectory.steps[i];
        try {
            rec.record(s.t, s.robot, s.people);
        } catch (const Error& e) {
            throw Error("step " + std::to_string(i) + " (t = " + std::to_string(s.t) + "): " + e.what());
        }
    }
    if (series) *series = rec.sii_series();
    return rec.metrics();
}

}  // namespace emonav::metrics
