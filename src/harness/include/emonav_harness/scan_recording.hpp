#pragma once
/// \file
/// Recordings from the simulator: every laser scan of a scenario with its per-beam labels and its ground
/// truth (the sensor's pose, odometry, the people), and the writer of the three recording files
/// (labelled scans, annotated people, odometry) in the formats of the perception tools.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/tracking_csv.hpp"
#include "emonav/sim/scenario.hpp"
#include "emonav/sim/world.hpp"

namespace emonav::sim {

/// One scan of a recording with its ground truth. References are valid during the sink call only.
struct ScanRecord {
    double time = 0.0;                       ///< [s] simulated time of the scan
    const core::LaserScan& scan;             ///< the scan (ranges: see World::laser_scan)
    const BeamLabels& labels;                ///< per beam: 1 leg (or a person's clothing), 0 other, -1 none
    core::Pose2 sensor_pose;                 ///< [m, rad] the laser in the world (ground truth)
    core::Pose2 sensor_odom;                 ///< [m, rad] the laser in the odometry frame
    const std::vector<PersonState>& people;  ///< ground truth, world frame
};

/// Runs `scenario` with straight_to_goal at `speed` [m/s] (0: the robot stands still) until the goal or
/// the duration, calling `sink` with every laser scan (at the laser's rate). Returns the number of scans.
/// Throws emonav::Error when the scenario is invalid or `speed` is negative or not finite.
long record_labelled_scans(const Scenario& scenario, const std::function<void(const ScanRecord&)>& sink,
                           double speed = 0.4);

/// A person seen in a scan.
struct VisiblePerson {
    int id = 0;                                ///< the scenario's person id
    core::Vec2 position = core::Vec2::Zero();  ///< [m] body centre in the scan's (sensor) frame
    int points = 0;                            ///< valid beams labelled 1 that hit this person
};

/// The people of `record` hit by at least `min_points` valid beams labelled 1 (each such beam counts for
/// the person whose body centre is nearest its end point), the leg_tracker benchmarks' annotation rule
/// ("visible when at least 3 laser points cluster on them"). Clears and fills `out`, in scenario order.
void visible_people(const ScanRecord& record, std::vector<VisiblePerson>& out, int min_points = 3);

/// Writes recordings: labelled scans (perception::ScanCsvWriter) and, when their paths are not empty,
/// the visible people (`stamp,person_id,x,y`, scan frame) and the laser's odometry (`stamp,x,y,yaw`).
class RecordingWriter {
public:
    /// Creates the files (truncated). Throws emonav::Error naming a path that cannot be created.
    explicit RecordingWriter(const std::string& scans_path, const std::string& truth_path = "",
                             const std::string& odometry_path = "");
    ~RecordingWriter();
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;

    /// Appends one scan (dataset, file and topic as in the scans CSV; the stamp is record.time).
    void write(std::string_view dataset, std::string_view file, std::string_view topic, long long scan_id,
               const ScanRecord& record);
    /// Flushes every file; throws emonav::Error naming a file that fails.
    void flush();

private:
    perception::ScanCsvWriter scans_;
    std::unique_ptr<perception::TrackingCsvWriter> truth_, odometry_;
    std::vector<VisiblePerson> visible_;
};

}  // namespace emonav::sim
