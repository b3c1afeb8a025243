#pragma once
/// \file
/// Leg detection and people tracking over a whole recording (`emonav legs track`): scans in time order
/// from a pluggable source (a scans CSV with an optional odometry CSV here; a rosbag reader can implement
/// the same interface), the detector and the tracker, and one TrackRow per confirmed track per scan, in
/// that scan's own frame. With odometry the legs are tracked in the odometry frame, so the robot's own
/// motion does not enter the people's velocities.
/// Compiled: link emonav::emonav.

#include <functional>
#include <optional>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/tracking_csv.hpp"

namespace emonav::perception {

/// One scan of a recording as the tracker consumes it.
struct RecordingScan {
    double stamp = 0.0;                      ///< [s]
    const core::LaserScan* scan = nullptr;   ///< valid until the source's next call
    std::optional<core::Pose2> sensor_odom;  ///< [m, rad] the scan frame in the odometry frame, when known
};

/// The scans of a recording in time order.
class ScanSource {
public:
    virtual ~ScanSource() = default;
    /// Fills `out` with the next scan and returns true, or returns false at the end. Throws emonav::Error
    /// naming the input when a scan cannot be read or placed.
    virtual bool next(RecordingScan& out) = 0;
};

/// Poses between odometry samples: linear in position, along the shorter arc in yaw.
class OdometryInterpolator {
public:
    /// `samples` must have strictly increasing stamps (read_odometry_csv checks it) and not be empty;
    /// `max_extrapolation` [s] >= 0 is how far before the first or after the last sample a stamp may lie
    /// (its pose is then the end sample's). `name` names the odometry in errors. Throws emonav::Error.
    OdometryInterpolator(std::vector<OdometrySample> samples, double max_extrapolation = 0.2,
                         std::string name = "odometry");
    /// The pose at `stamp`; throws emonav::Error naming the stamp and the odometry's time span when it
    /// lies farther outside it than max_extrapolation.
    core::Pose2 at(double stamp) const;

private:
    std::vector<OdometrySample> samples_;
    double max_extrapolation_;
    std::string name_;
};

/// The scans of a scans CSV (already read), in row order, with poses from `odometry` when it is not null
/// (it must outlive the source). Only scans whose `file` and `topic` equal the first scan's are accepted:
/// a recording is one sensor; another throws emonav::Error naming the row.
class LabelledScanSource : public ScanSource {
public:
    LabelledScanSource(const std::vector<LabelledScan>& scans, const OdometryInterpolator* odometry = nullptr);
    bool next(RecordingScan& out) override;

private:
    const std::vector<LabelledScan>& scans_;
    const OdometryInterpolator* odometry_;
    std::size_t next_ = 0;
};

/// Runs `detector` and `tracker` over every scan of `source` and calls `sink` with each confirmed track
/// of each scan: position in that scan's frame; velocity over the ground (odometry frame when the scan
/// has a pose, else the scan frame) expressed in that scan's axes. Returns the number of scans. Throws
/// emonav::Error from the source, the detector or the tracker (e.g. a stamp earlier than the last).
std::size_t track_recording(ScanSource& source, LegDetector& detector, PeopleTracker& tracker,
                            const std::function<void(const TrackRow&)>& sink);

}  // namespace emonav::perception
