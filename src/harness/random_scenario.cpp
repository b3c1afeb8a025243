// Seeded random soak scenarios: random room, boxes, furniture and people.
#include "emonav_harness/random_scenario.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "emonav/core/error.hpp"
#include "seeded_stream.hpp"

namespace emonav::sim {

void RandomScenarioParams::validate() const {
    const char* s = "RandomScenarioParams";
    require(std::isfinite(min_room_size) && min_room_size >= 4.0, s, "min_room_size", min_room_size, "must be >= 4 m");
    require(std::isfinite(max_room_size) && max_room_size >= min_room_size && max_room_size <= 100.0, s,
            "max_room_size", max_room_size, "must be in [min_room_size, 100] m");
    require(min_people >= 0, s, "min_people", min_people, "must be >= 0");
    require(max_people >= min_people && max_people <= 64, s, "max_people", max_people, "must be in [min_people, 64]");
    require(max_obstacles >= 0 && max_obstacles <= 32, s, "max_obstacles", max_obstacles, "must be in [0, 32]");
    require(max_furniture >= 0 && max_furniture <= 32, s, "max_furniture", max_furniture, "must be in [0, 32]");
    require(std::isfinite(duration) && duration > 0.0, s, "duration", duration, "must be finite and > 0");
    require(std::isfinite(clearance) && clearance > 0.0, s, "clearance", clearance, "must be finite and > 0");
}

namespace {

using core::Vec2;

using Stream = detail::SeededStream;

/// A disc that new things must keep out of.
struct Disc {
    Vec2 centre;
    double radius;
};

bool free_of(const std::vector<Disc>& taken, const Vec2& p, double radius) {
    for (const Disc& d : taken)
        if ((d.centre - p).norm() < d.radius + radius) return false;
    return true;
}

}  // namespace

Scenario random_scenario(std::uint64_t seed, const RandomScenarioParams& params) {
    params.validate();
    Stream rng(seed);
    Scenario s;
    s.name = "random_" + std::to_string(seed);
    s.seed = seed;
    s.duration = params.duration;
    const double w = rng.uniform(params.min_room_size, params.max_room_size);
    const double h = rng.uniform(params.min_room_size, params.max_room_size);
    s.bounds_min = Vec2(0.0, 0.0);
    s.bounds_max = Vec2(w, h);
    s.walls = true;
    const double margin = 0.6;  // from the walls (0.1 m thick, inside the bounds' edge)

    // The robot crosses the room along its longer side, start and goal at random offsets.
    const bool along_x = w >= h;
    const double len = along_x ? w : h, wid = along_x ? h : w;
    const double a0 = rng.uniform(0.8, 1.5), a1 = len - rng.uniform(0.8, 1.5);
    const double b0 = rng.uniform(margin + 0.2, wid - margin - 0.2), b1 = rng.uniform(margin + 0.2, wid - margin - 0.2);
    const Vec2 start = along_x ? Vec2(a0, b0) : Vec2(b0, a0);
    const Vec2 goal = along_x ? Vec2(a1, b1) : Vec2(b1, a1);
    const Vec2 dir = (goal - start).normalized();
    s.robot_start = core::Pose2(start, std::atan2(dir.y(), dir.x()) + rng.uniform(-0.5, 0.5));
    s.goal = core::Pose2(goal, 0.0);

    std::vector<Disc> taken = {{start, params.clearance}, {goal, params.clearance}};
    auto free_point = [&](double radius, Vec2& out) {
        for (int attempt = 0; attempt < 200; ++attempt) {
            const Vec2 p(rng.uniform(margin + radius, w - margin - radius),
                         rng.uniform(margin + radius, h - margin - radius));
            if (free_of(taken, p, radius)) {
                out = p;
                return true;
            }
        }
        return false;
    };

    const int boxes = rng.integer(0, params.max_obstacles);
    for (int i = 0; i < boxes; ++i) {
        const Vec2 size(rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5));
        const double r = 0.5 * size.norm();
        Vec2 c;
        if (!free_point(r, c)) break;
        s.obstacles.push_back(Obstacle::box(c, size, rng.uniform(-3.14159, 3.14159)));
        taken.push_back({c, r});
    }
    const int pieces = rng.integer(0, params.max_furniture);
    for (int i = 0; i < pieces; ++i) {
        Furniture f;
        if (rng.chance(0.5)) {
            f.kind = Furniture::Kind::table;
            f.size = Vec2(rng.uniform(0.8, 1.6), rng.uniform(0.6, 1.0));
            f.leg_radius = 0.025;
        } else {
            f.kind = Furniture::Kind::chair;
            f.size = Vec2(0.45, 0.45);
            f.leg_radius = 0.015;
        }
        f.yaw = rng.uniform(-3.14159, 3.14159);
        const double r = 0.5 * f.size.norm();
        if (!free_point(r, f.center)) break;
        s.furniture.push_back(f);
        taken.push_back({f.center, r});
    }

    // People: walkers may cross the start and goal discs later; nobody starts inside them.
    const int wanted = rng.integer(params.min_people, params.max_people);
    const proxemics::Emotion emotions[] = {proxemics::Emotion::happy, proxemics::Emotion::neutral,
                                           proxemics::Emotion::angry};
    const proxemics::AgeGroup ages[] = {proxemics::AgeGroup::child, proxemics::AgeGroup::adult,
                                        proxemics::AgeGroup::elderly};
    const Behaviour behaviours[] = {Behaviour::standing, Behaviour::waypoints, Behaviour::social_force};
    // A room too full for min_people gives up its last piece of furniture, then its last box, until they fit
    // (taken holds start, goal, the boxes, the furniture, then the people).
    const auto make_room = [&]() {
        std::size_t at = 2 + s.obstacles.size() + s.furniture.size();
        if (!s.furniture.empty()) {
            s.furniture.pop_back();
        } else if (!s.obstacles.empty()) {
            s.obstacles.pop_back();
        } else {
            return false;
        }
        taken.erase(taken.begin() + static_cast<std::ptrdiff_t>(at - 1));
        return true;
    };
    for (int i = 0; i < wanted; ++i) {
        PersonSpec p;
        p.id = i + 1;
        p.emotion = emotions[rng.integer(0, 2)];
        p.emotion_known = rng.chance(0.5);
        p.age = ages[rng.integer(0, 2)];
        p.behaviour = behaviours[rng.integer(0, 2)];
        p.body = LegParams::for_age(p.age);
        p.speed = p.body.desired_speed * rng.uniform(0.6, 1.2);
        p.start_delay = rng.chance(0.3) ? rng.uniform(0.0, 10.0) : 0.0;
        Vec2 at;
        if (!free_point(p.body.body_radius + 0.3, at)) {
            if (i < params.min_people && make_room()) {
                --i;  // this person again, in the room made
                continue;
            }
            break;
        }
        p.start = core::Pose2(at, rng.uniform(-3.14159, 3.14159));
        taken.push_back({at, p.body.body_radius + 0.3});
        if (p.behaviour != Behaviour::standing) {
            const int n = rng.integer(1, 3);
            for (int k = 0; k < n; ++k)
                p.waypoints.emplace_back(rng.uniform(margin, w - margin), rng.uniform(margin, h - margin));
            p.loop = rng.chance(0.5);
        }
        s.people.push_back(p);
    }
    require(static_cast<int>(s.people.size()) >= params.min_people, "random_scenario", "seed", seed,
            "the room has no free spot for min_people people");
    s.validate();
    return s;
}

}  // namespace emonav::sim
