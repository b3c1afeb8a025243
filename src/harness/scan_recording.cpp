// Simulator recordings: scans with ground truth, and their files.
#include "emonav_harness/scan_recording.hpp"

#include <cmath>

#include "emonav/sim/straight_driver.hpp"

namespace emonav::sim {

long record_labelled_scans(const Scenario& sc, const std::function<void(const ScanRecord&)>& sink, double speed) {
    require(std::isfinite(speed) && speed >= 0.0, "record_labelled_scans", "speed", speed,
            "must be finite and >= 0 [m/s]");
    World world(sc);
    core::LaserScan scan;
    BeamLabels labels;
    long count = 0;
    const long ticks = static_cast<long>(std::ceil(sc.duration * sc.control_rate - 1e-9));
    for (long k = 0; k <= ticks; ++k) {
        if (world.scan_due()) {
            world.laser_scan(scan, &labels);
            const ScanRecord record{world.time(),
                                    scan,
                                    labels,
                                    world.robot_pose().compose(sc.laser.mount),
                                    world.odom_pose().compose(sc.laser.mount),
                                    world.people()};
            sink(record);
            ++count;
        }
        if (k == ticks) break;
        const core::Pose2 pose = world.robot_pose();
        if (speed > 0.0 && (pose.position - sc.goal.position).norm() <= sc.goal_tolerance) break;
        world.step(speed > 0.0 ? straight_to_goal(pose, sc.goal.position, speed, sc.goal_tolerance) : core::Twist2());
    }
    return count;
}

void visible_people(const ScanRecord& record, std::vector<VisiblePerson>& out, int min_points) {
    out.clear();
    const auto& people = record.people;
    for (const PersonState& p : people) out.push_back({p.id, record.sensor_pose.to_local(p.position), 0});
    if (people.empty()) return;
    for (std::size_t i = 0; i < record.scan.size(); ++i) {
        if (record.labels[i] != 1 || !record.scan.is_valid(i)) continue;
        const core::Vec2 hit = record.sensor_pose.to_parent(record.scan.point(i));
        std::size_t best = 0;
        for (std::size_t k = 1; k < people.size(); ++k)
            if ((people[k].position - hit).squaredNorm() < (people[best].position - hit).squaredNorm()) best = k;
        ++out[best].points;
    }
    std::size_t kept = 0;
    for (const VisiblePerson& v : out)
        if (v.points >= min_points) out[kept++] = v;
    out.resize(kept);
}

RecordingWriter::RecordingWriter(const std::string& scans_path, const std::string& truth_path,
                                 const std::string& odometry_path)
    : scans_(scans_path) {
    using Kind = perception::TrackingCsvWriter::Kind;
    if (!truth_path.empty()) truth_ = std::make_unique<perception::TrackingCsvWriter>(Kind::truth, truth_path);
    if (!odometry_path.empty())
        odometry_ = std::make_unique<perception::TrackingCsvWriter>(Kind::odometry, odometry_path);
}

RecordingWriter::~RecordingWriter() = default;

void RecordingWriter::write(std::string_view dataset, std::string_view file, std::string_view topic, long long scan_id,
                            const ScanRecord& record) {
    scans_.write(dataset, file, topic, scan_id, record.time, record.scan, record.labels);
    if (truth_) {
        visible_people(record, visible_);
        for (const VisiblePerson& v : visible_) truth_->write(perception::TruthRow{record.time, v.id, v.position});
    }
    if (odometry_) odometry_->write(perception::OdometrySample{record.time, record.sensor_odom});
}

void RecordingWriter::flush() {
    scans_.flush();
    if (truth_) truth_->flush();
    if (odometry_) odometry_->flush();
}

}  // namespace emonav::sim
