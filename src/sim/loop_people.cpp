// The loop's perception stage: leg detector + tracker (or noisy ground truth), matching to the truth,
// and the emotion source.
#include "loop_people.hpp"

#include <cmath>

namespace emonav::sim::detail {

namespace {

// A seen person is the true person nearest to it within this distance [m] (a leg's length from the body
// centre is ~0.1-0.2 m; a track lags a walker by a few centimetres).
constexpr double kMatchDistance = 0.6;

// The emotion sources read the emotion the robot may know from the person itself: the stage writes the
// true emotion of known people (unknown otherwise) before annotate() replaces it with the estimate.
std::optional<proxemics::Emotion> emotion_written_in(const proxemics::Person& p) {
    if (p.emotion == proxemics::Emotion::unknown) return std::nullopt;
    return p.emotion;
}

std::unique_ptr<proxemics::EmotionSource> make_emotion_source(const RunnerParams& params, const Scenario& sc) {
    if (params.emotion_accuracy >= 1.0) return std::make_unique<proxemics::KnownEmotionSource>(emotion_written_in);
    const auto seed = static_cast<std::uint32_t>((sc.seed * 0x9E3779B97F4A7C15ull + 0x5EED) >> 32);
    return std::make_unique<proxemics::NoisyEmotionSource>(
        emotion_written_in, proxemics::ConfusionMatrix::with_accuracy(params.emotion_accuracy), seed,
        proxemics::NoiseMode::sticky);
}

}  // namespace

PeopleStage::PeopleStage(const RunnerParams& params, const Scenario& scenario, const perception::RandomForest* forest)
    : scenario_(scenario),
      truth_std_(params.truth_position_std),
      emotions_(make_emotion_source(params, scenario)),
      truth_rng_(scenario.seed * 0x9E3779B97F4A7C15ull + 17) {
    if (params.people_source == PeopleSource::detector) {
        require(forest != nullptr, "PeopleStage", "forest", "null", "the detector needs a forest");
        detector_.emplace(*forest);
        perception::PeopleTrackerParams tp;
        tp.min_leg_probability = detector_->threshold();
        tracker_.emplace(tp);
    }
    seen_.reserve(scenario.people.size() + 16);
    truth_.reserve(scenario.people.size() + 16);
}

void PeopleStage::update(const World& world, const core::LaserScan& scan, const core::Pose2& sensor, double t) {
    seen_.clear();
    truth_.clear();
    if (detector_) from_detector(world, scan, sensor, t);
    else from_ground_truth(world, sensor);
    for (std::size_t j = 0; j < seen_.size(); ++j) {
        proxemics::Person& p = seen_[j];
        p.emotion = proxemics::Emotion::unknown;
        if (truth_[j] < 0) continue;
        const PersonSpec& spec = scenario_.people[static_cast<std::size_t>(truth_[j])];
        if (spec.emotion_known) p.emotion = spec.emotion;
        p.age = spec.age;
    }
    emotions_->annotate(seen_, t);
}

void PeopleStage::from_detector(const World& world, const core::LaserScan& scan, const core::Pose2& sensor, double t) {
    const auto& legs = detector_->detect(scan, sensor);
    for (const proxemics::Person& p : tracker_->update(legs, t)) {
        int best = -1;
        double best_d = kMatchDistance;
        for (std::size_t i = 0; i < world.people().size(); ++i) {
            const double d = (world.people()[i].position - p.position).norm();
            if (d < best_d) best_d = d, best = static_cast<int>(i);
        }
        seen_.push_back(p);
        truth_.push_back(best);
    }
}

void PeopleStage::from_ground_truth(const World& world, const core::Pose2& sensor) {
    for (std::size_t i = 0; i < world.people().size(); ++i) {
        const PersonState& ps = world.people()[i];
        const core::Vec2 rel = sensor.to_local(ps.position);
        const double r = rel.norm(), a = std::atan2(rel.y(), rel.x());
        // Two draws per person per tick, seen or not, so that the noise sequence does not depend on what
        // the robot sees.
        const double nx = truth_std_ * normal_(truth_rng_);
        const double ny = truth_std_ * normal_(truth_rng_);
        if (r > scenario_.laser.range_max || std::abs(a) > 0.5 * scenario_.laser.fov) continue;
        proxemics::Person p = ps.as_person();
        p.position += core::Vec2(nx, ny);
        seen_.push_back(p);
        truth_.push_back(static_cast<int>(i));
    }
}

}  // namespace emonav::sim::detail
