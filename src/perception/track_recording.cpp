// Detector + tracker over a recording (see track_recording.hpp).
#include "emonav/perception/track_recording.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace emonav::perception {

OdometryInterpolator::OdometryInterpolator(std::vector<OdometrySample> samples, double max_extrapolation,
                                           std::string name)
    : samples_(std::move(samples)), max_extrapolation_(max_extrapolation), name_(std::move(name)) {
    require(!samples_.empty(), name_, "samples", 0, "odometry needs at least one sample");
    require(std::isfinite(max_extrapolation_) && max_extrapolation_ >= 0.0, name_, "max_extrapolation",
            max_extrapolation_, "must be finite and >= 0 [s]");
    for (std::size_t i = 1; i < samples_.size(); ++i)
        require(samples_[i].stamp > samples_[i - 1].stamp, name_, "stamp", samples_[i].stamp,
                "odometry stamps must increase");
}

core::Pose2 OdometryInterpolator::at(double stamp) const {
    const double first = samples_.front().stamp, last = samples_.back().stamp;
    require(std::isfinite(stamp) && stamp >= first - max_extrapolation_ && stamp <= last + max_extrapolation_, name_,
            "stamp", stamp,
            "outside the odometry's time span [" + std::to_string(first) + ", " + std::to_string(last) + "] s");
    if (stamp <= first) return samples_.front().pose;
    if (stamp >= last) return samples_.back().pose;
    const auto hi = std::upper_bound(samples_.begin(), samples_.end(), stamp,
                                     [](double t, const OdometrySample& s) { return t < s.stamp; });
    const OdometrySample& b = *hi;
    const OdometrySample& a = *(hi - 1);
    const double w = (stamp - a.stamp) / (b.stamp - a.stamp);
    return {a.pose.position + w * (b.pose.position - a.pose.position),
            core::normalize_angle(a.pose.yaw + w * core::angle_diff(b.pose.yaw, a.pose.yaw))};
}

LabelledScanSource::LabelledScanSource(const std::vector<LabelledScan>& scans, const OdometryInterpolator* odometry)
    : scans_(scans), odometry_(odometry) {}

bool LabelledScanSource::next(RecordingScan& out) {
    if (next_ >= scans_.size()) return false;
    const LabelledScan& s = scans_[next_];
    require(s.file == scans_.front().file && s.topic == scans_.front().topic, "scans row " + std::to_string(next_ + 1),
            "file/topic", s.file + " " + s.topic,
            "a recording is one sensor: expected " + scans_.front().file + " " + scans_.front().topic);
    out.stamp = s.stamp;
    out.scan = &s.scan;
    out.sensor_odom.reset();
    if (odometry_) out.sensor_odom = odometry_->at(s.stamp);
    ++next_;
    return true;
}

std::size_t track_recording(ScanSource& source, LegDetector& detector, PeopleTracker& tracker,
                            const std::function<void(const TrackRow&)>& sink) {
    RecordingScan rs;
    std::size_t count = 0;
    while (source.next(rs)) {
        const core::Pose2 pose = rs.sensor_odom.value_or(core::Pose2());
        const auto& legs = rs.sensor_odom ? detector.detect(*rs.scan, pose) : detector.detect(*rs.scan);
        const Eigen::Rotation2Dd to_scan = pose.rotation().inverse();
        for (const proxemics::Person& p : tracker.update(legs, rs.stamp)) {
            TrackRow row;
            row.stamp = rs.stamp;
            row.track_id = p.id;
            row.position = pose.to_local(p.position);
            row.velocity = to_scan * p.velocity;
            row.confidence = std::clamp(p.track_confidence, 0.0, 1.0);
            sink(row);
        }
        ++count;
    }
    return count;
}

}  // namespace emonav::perception
