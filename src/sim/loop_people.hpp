#pragma once
// The loop's perception stage (internal to emonav::sim): who the robot perceives this tick, which true
// person each one is (for the emotion source and the figures), and what emotion the robot assigns them.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/core/laser_scan.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/sim/runner.hpp"
#include "emonav/sim/world.hpp"

namespace emonav::sim::detail {

/// Perceived people for one episode. Buffers are reserved once; update() does not allocate after the
/// first ticks. One thread per instance.
class PeopleStage {
public:
    /// `forest` is required (non-null) for PeopleSource::detector and must outlive the stage.
    PeopleStage(const RunnerParams& params, const Scenario& scenario, const perception::RandomForest* forest);

    /// Perceives the people of this tick from `scan` taken at `sensor` (map frame) at time `t` [s], matches
    /// them to the world's true people and annotates their emotion and age.
    void update(const World& world, const core::LaserScan& scan, const core::Pose2& sensor, double t);

    /// The people the robot plans with this tick (map frame).
    const std::vector<proxemics::Person>& seen() const { return seen_; }
    /// For each seen person, the index of the true person (scenario order) it corresponds to, or -1.
    const std::vector<int>& truth_index() const { return truth_; }

private:
    void from_detector(const World& world, const core::LaserScan& scan, const core::Pose2& sensor, double t);
    void from_ground_truth(const World& world, const core::Pose2& sensor);

    const Scenario& scenario_;
    double truth_std_;
    std::optional<perception::LegDetector> detector_;
    std::optional<perception::PeopleTracker> tracker_;
    std::unique_ptr<proxemics::EmotionSource> emotions_;
    std::mt19937_64 truth_rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    std::vector<proxemics::Person> seen_;
    std::vector<int> truth_;
};

}  // namespace emonav::sim::detail
