// What the simulated robot knows about people.
#include "truth_people.hpp"

#include <cmath>
#include <optional>

namespace emonav::sim::detail {
namespace {

constexpr double kMatchDistance = 0.6;  // [m]

// The recognisers read the emotion the robot may know from the person itself: the annotator writes the
// true emotion of known people (unknown otherwise) before the recogniser replaces it with its estimate.
std::optional<proxemics::Emotion> emotion_written_in(const proxemics::Person& p) {
    if (p.emotion == proxemics::Emotion::unknown) return std::nullopt;
    return p.emotion;
}

std::unique_ptr<proxemics::EmotionSource> make_recogniser(double accuracy, std::uint64_t seed) {
    if (accuracy >= 1.0) return std::make_unique<proxemics::KnownEmotionSource>(emotion_written_in);
    const auto s = static_cast<std::uint32_t>((seed * 0x9E3779B97F4A7C15ull + 0x5EED) >> 32);
    return std::make_unique<proxemics::NoisyEmotionSource>(
        emotion_written_in, proxemics::ConfusionMatrix::with_accuracy(accuracy), s, proxemics::NoiseMode::sticky);
}

}  // namespace

int match_truth(const World& world, const proxemics::Person& p) {
    int best = -1;
    double best_d = kMatchDistance;
    for (std::size_t i = 0; i < world.people().size(); ++i) {
        const double d = (world.people()[i].position - p.position).norm();
        if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    return best;
}

TruthAnnotator::TruthAnnotator(const World& world, double emotion_accuracy, std::uint64_t seed)
    : world_(world), recogniser_(make_recogniser(emotion_accuracy, seed)) {}

void TruthAnnotator::annotate(std::vector<proxemics::Person>& people, double time) {
    const Scenario& sc = world_.scenario();
    for (proxemics::Person& p : people) {
        p.emotion = proxemics::Emotion::unknown;
        const int i = match_truth(world_, p);
        if (i < 0) continue;
        const PersonSpec& spec = sc.people[static_cast<std::size_t>(i)];
        if (spec.emotion_known) p.emotion = spec.emotion;
        p.age = spec.age;
    }
    recogniser_->annotate(people, time);
}

GroundTruthPeople::GroundTruthPeople(double position_std, const Scenario& scenario)
    : std_(position_std), scenario_(scenario), rng_(scenario.seed * 0x9E3779B97F4A7C15ull + 17) {
    people_.reserve(scenario.people.size());
}

const std::vector<proxemics::Person>& GroundTruthPeople::update(const World& world, const core::Pose2& sensor) {
    people_.clear();
    for (const PersonState& ps : world.people()) {
        const core::Vec2 rel = sensor.to_local(ps.position);
        const double r = rel.norm(), a = std::atan2(rel.y(), rel.x());
        const double nx = std_ * normal_(rng_);
        const double ny = std_ * normal_(rng_);
        if (r > scenario_.laser.range_max || std::abs(a) > 0.5 * scenario_.laser.fov) continue;
        proxemics::Person p = ps.as_person();
        p.position += core::Vec2(nx, ny);
        p.emotion = proxemics::Emotion::unknown;
        people_.push_back(p);
    }
    return people_;
}

}  // namespace emonav::sim::detail
