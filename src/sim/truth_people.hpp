#pragma once
// What the simulated robot knows about people (internal to emonav::sim): the scenario's truth matched to
// the navigator's perceived people (for emotions, ages and the logs), and noisy ground-truth people for
// PeopleSource::ground_truth.

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/sim/world.hpp"

namespace emonav::sim::detail {

/// The true person (scenario order) nearest to `p` within 0.6 m of its body centre, or -1 (a leg's
/// distance from the body centre is 0.1-0.2 m; a track lags a walker by a few centimetres).
int match_truth(const World& world, const proxemics::Person& p);

/// The simulator's emotion source: each perceived person is matched to the truth (match_truth); their age
/// group is written, and their true emotion when the scenario says the robot knows it (else unknown), and
/// then the recogniser annotates: the emotion as written (accuracy 1), or a proxemics::NoisyEmotionSource
/// with that accuracy, sticky per track and seeded from the scenario.
class TruthAnnotator final : public proxemics::EmotionSource {
public:
    /// `world` must outlive the annotator.
    TruthAnnotator(const World& world, double emotion_accuracy, std::uint64_t seed);
    std::string name() const override { return "simulator:" + recogniser_->name(); }
    void annotate(std::vector<proxemics::Person>& people, double time) override;

private:
    const World& world_;
    std::unique_ptr<proxemics::EmotionSource> recogniser_;
};

/// The world's people within the laser's range and field of view, with Gaussian position noise (two draws
/// per person per tick, seen or not, so that the noise does not depend on what the robot sees). Buffers
/// reserved once.
class GroundTruthPeople {
public:
    GroundTruthPeople(double position_std, const Scenario& scenario);
    /// This tick's people (map frame, true ids; emotion unknown for the annotator to fill).
    const std::vector<proxemics::Person>& update(const World& world, const core::Pose2& sensor);

private:
    double std_;
    const Scenario& scenario_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    std::vector<proxemics::Person> people_;
};

}  // namespace emonav::sim::detail
