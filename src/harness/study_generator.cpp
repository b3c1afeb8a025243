// Random study episodes: the five scenario families built in code from one seeded generator.
#include "emonav_harness/study_generator.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/detail/splitmix64.hpp"

namespace emonav::sim {

using core::Vec2;

namespace {

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Index drawn with probability proportional to weights[i] (the weights' sum is > 0).
template <typename Weights>
std::size_t weighted_index(std::mt19937_64& rng, const Weights& weights) {
    double sum = 0.0;
    for (double w : weights) sum += w;
    const double u = unit(rng) * sum;
    double acc = 0.0;
    std::size_t last = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (weights[i] <= 0.0) continue;
        last = i;
        acc += weights[i];
        if (u < acc) return i;
    }
    return last;
}

double side(std::mt19937_64& rng) { return (rng() & 1u) ? 1.0 : -1.0; }

// Everything drawn for one episode before the family's geometry.
struct Draws {
    proxemics::Emotion emotion;
    double speed;
    double noise;
};

PersonSpec make_person(int id, const Draws& d, proxemics::AgeGroup age, Behaviour behaviour, const core::Pose2& start) {
    PersonSpec p;
    p.id = id;
    p.emotion = d.emotion;
    p.emotion_known = true;
    p.age = age;
    p.behaviour = behaviour;
    p.start = start;
    p.body = LegParams::for_age(age);
    // Walkers: the drawn speed, scaled by the age group's default speed relative to an adult's.
    p.speed = behaviour == Behaviour::standing ? 0.0 : d.speed * p.body.desired_speed / LegParams{}.desired_speed;
    return p;
}

class EpisodeBuilder {
public:
    EpisodeBuilder(const StudyConfig& c, const StudyFamilyParams& f, std::mt19937_64& rng, const Draws& d)
        : c_(c), f_(f), rng_(rng), d_(d) {}

    proxemics::AgeGroup age() { return static_cast<proxemics::AgeGroup>(weighted_index(rng_, c_.age_weights)); }

    // Room, robot and goal common to every family.
    void room(Scenario& s, double length, double width) {
        s.bounds_min = Vec2(0.0, 0.0);
        s.bounds_max = Vec2(length + 2.0, width);
        s.walls = true;
        s.robot_start = core::Pose2(1.0, 0.5 * width, 0.0);
        s.goal = core::Pose2(1.0 + length, 0.5 * width, 0.0);
        s.goal_tolerance = 0.25;
    }

    void build(Scenario& s) {
        const double length = f_.length.draw(rng_);
        const double width = f_.width.draw(rng_);
        room(s, length, width);
        const double cy = 0.5 * width;
        switch (f_.family) {
            case StudyFamily::passing_standing: {
                const double x = 1.0 + f_.person_distance.draw(rng_);
                const double y = cy + side(rng_) * f_.lateral_offset.draw(rng_);
                s.people.push_back(make_person(1, d_, age(), Behaviour::standing, core::Pose2(x, y, core::kPi)));
                break;
            }
            case StudyFamily::corridor_oncoming: {
                const double y = cy + side(rng_) * f_.lateral_offset.draw(rng_);
                PersonSpec p =
                    make_person(1, d_, age(), Behaviour::social_force, core::Pose2(1.0 + length, y, core::kPi));
                p.waypoints = {Vec2(1.0, y)};
                s.people.push_back(p);
                break;
            }
            case StudyFamily::crossing: {
                const double d = f_.person_distance.draw(rng_);
                const double dir = side(rng_);  // +1: from the right (low y) to the left
                const double y0 = dir > 0 ? 0.8 : width - 0.8, y1 = dir > 0 ? width - 0.8 : 0.8;
                PersonSpec p =
                    make_person(1, d_, age(), Behaviour::social_force, core::Pose2(1.0 + d, y0, dir * 0.5 * core::kPi));
                p.waypoints = {Vec2(1.0 + d, y1)};
                // Meet the robot near the crossing point: the robot needs about d / 0.5 m/s (+0.5 s to
                // accelerate), the walker (cy - 0.8) / speed; plus a random jitter.
                const double robot_t = d / 0.5 + 0.5, walker_t = (cy - 0.8) / std::max(0.1, p.speed);
                p.start_delay = std::max(0.0, robot_t - walker_t + f_.timing_jitter.draw(rng_));
                s.people.push_back(p);
                break;
            }
            case StudyFamily::group: {
                const int n = f_.group_size.draw_int(rng_);
                // People at least 0.6 m apart on the circle (adult bodies are 0.5 m wide).
                const double r = std::max(f_.group_radius.draw(rng_), 0.3 / std::sin(core::kPi / n));
                const double x = 1.0 + f_.person_distance.draw(rng_);
                double y = cy + side(rng_) * f_.lateral_offset.draw(rng_);
                y = r + 0.4 <= width - r - 0.4 ? std::clamp(y, r + 0.4, width - r - 0.4) : cy;
                const double phase = 2.0 * core::kPi * unit(rng_);
                for (int k = 0; k < n; ++k) {
                    const double a = phase + 2.0 * core::kPi * k / n;
                    const Vec2 at(x + r * std::cos(a), y + r * std::sin(a));
                    s.people.push_back(make_person(k + 1, d_, age(), Behaviour::standing,
                                                   core::Pose2(at.x(), at.y(), core::normalize_angle(a + core::kPi))));
                }
                break;
            }
            case StudyFamily::cluttered_room: {
                const double x = 1.0 + f_.person_distance.draw(rng_);
                const double y = cy + side(rng_) * f_.lateral_offset.draw(rng_);
                s.people.push_back(make_person(1, d_, age(), Behaviour::standing, core::Pose2(x, y, core::kPi)));
                furnish(s, f_.furniture.draw_int(rng_), Vec2(x, y));
                break;
            }
        }
    }

private:
    // Places `count` tables and chairs by rejection sampling: inside the room, 1.5 m clear of the robot's
    // start and goal, 1 m clear of the person, not overlapping each other (bounding circles 0.2 m apart).
    // A piece that finds no place in 50 tries is left out.
    void furnish(Scenario& s, int count, const Vec2& person) {
        const Vec2 lo = s.bounds_min, hi = s.bounds_max;
        std::vector<std::pair<Vec2, double>> placed;  // centre, bounding radius
        for (int k = 0; k < count; ++k) {
            Furniture f;
            const bool table = unit(rng_) < 0.4;
            f.kind = table ? Furniture::Kind::table : Furniture::Kind::chair;
            f.size = table ? Vec2(1.2, 0.8) : Vec2(0.45, 0.45);
            f.leg_radius = table ? 0.025 : 0.015;
            const double br = 0.5 * f.size.norm();
            for (int attempt = 0; attempt < 50; ++attempt) {
                const Vec2 c(lo.x() + 0.2 + br + (hi.x() - lo.x() - 0.4 - 2 * br) * unit(rng_),
                             lo.y() + 0.2 + br + (hi.y() - lo.y() - 0.4 - 2 * br) * unit(rng_));
                const double yaw = core::kPi * unit(rng_);
                bool ok = (c - s.robot_start.position).norm() > 1.5 + br && (c - s.goal.position).norm() > 1.5 + br &&
                          (c - person).norm() > 1.0 + br;
                for (const auto& [pc, pr] : placed) ok = ok && (c - pc).norm() > br + pr + 0.2;
                if (!ok) continue;
                f.center = c;
                f.yaw = yaw;
                s.furniture.push_back(f);
                placed.emplace_back(c, br);
                break;
            }
        }
    }

    const StudyConfig& c_;
    const StudyFamilyParams& f_;
    std::mt19937_64& rng_;
    const Draws& d_;
};

}  // namespace

std::uint64_t study_episode_seed(std::uint64_t study_seed, int index) {
    using core::detail::splitmix64_hash;
    return splitmix64_hash(splitmix64_hash(study_seed) ^
                           (static_cast<std::uint64_t>(index) * 0xD1B54A32D192ED03ull + 1));
}

StudyEpisode generate_study_episode(const StudyConfig& config, int index) {
    config.validate();
    require(index >= 0, "generate_study_episode", "index", index, "must be >= 0");
    StudyEpisode e;
    e.index = index;
    e.seed = study_episode_seed(config.seed, index);
    std::mt19937_64 rng(e.seed);

    std::vector<double> weights;
    for (const auto& f : config.families) weights.push_back(f.weight);
    const StudyFamilyParams& family = config.families[weighted_index(rng, weights)];
    e.family = family.family;
    Draws d;
    d.emotion = config.emotions[std::min(
        config.emotions.size() - 1, static_cast<std::size_t>(unit(rng) * static_cast<double>(config.emotions.size())))];
    d.speed = config.walker_speed.draw(rng);
    d.noise = config.laser_noise.draw(rng);

    Scenario& s = e.scenario;
    s.name = "study_" + std::to_string(index);
    s.seed = e.seed;
    s.duration = config.duration;
    s.map_resolution = config.map_resolution;
    s.laser = LaserParams::from_preset(config.laser, "StudyConfig.laser");
    s.laser.noise_std = d.noise;
    EpisodeBuilder(config, family, rng, d).build(s);
    s.validate();

    e.emotion = d.emotion;
    e.laser_noise = d.noise;
    e.people = static_cast<int>(s.people.size());
    e.age = s.people.front().age;
    e.walker_speed = 0.0;
    for (const auto& p : s.people)
        if (p.behaviour != Behaviour::standing) e.walker_speed = p.speed;
    return e;
}

Scenario apply_study_condition(const StudyEpisode& episode, const StudyCondition& condition) {
    Scenario s = episode.scenario;
    for (auto& p : s.people) p.emotion_known = condition.kind != StudyConditionKind::blind;
    return s;
}

}  // namespace emonav::sim
