// Domain-randomised leg scenes (see leg_scene.hpp).
#include "emonav_harness/leg_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "seeded_stream.hpp"

namespace emonav::sim {

void LegSceneParams::validate() const {
    constexpr std::string_view s = "LegSceneParams";
    auto range = [&](double lo, double hi, const char* lo_name, const char* hi_name, double min, double max) {
        require(std::isfinite(lo) && lo >= min, s, lo_name, lo, "out of range");
        require(std::isfinite(hi) && hi >= lo && hi <= max, s, hi_name, hi, "must be >= " + std::string(lo_name));
    };
    range(min_resolution_deg, max_resolution_deg, "min_resolution_deg", "max_resolution_deg", 1e-3, 5.0);
    range(min_fov_deg, max_fov_deg, "min_fov_deg", "max_fov_deg", 1.0, 360.0);
    range(min_range_max, max_range_max, "min_range_max", "max_range_max", 0.5, 1e3);
    range(min_room_size, max_room_size, "min_room_size", "max_room_size", 4.0, 100.0);
    range(min_leg_radius, max_leg_radius, "min_leg_radius", "max_leg_radius", 0.005, 0.2);
    require(std::isfinite(max_noise_std) && max_noise_std >= 0.003 && max_noise_std <= 1.0, s, "max_noise_std",
            max_noise_std, "must be in [0.003, 1] m");
    require(std::isfinite(max_dropout) && max_dropout >= 0.0 && max_dropout <= 0.5, s, "max_dropout", max_dropout,
            "must be in [0, 0.5]");
    auto fraction = [&](double v, const char* name) {
        require(std::isfinite(v) && v >= 0.0 && v <= 1.0, s, name, v, "must be in [0, 1]");
    };
    fraction(max_mixed_pixels, "max_mixed_pixels");
    fraction(clothing_fraction, "clothing_fraction");
    fraction(standing_fraction, "standing_fraction");
    fraction(standing_robot_fraction, "standing_robot_fraction");
    require(min_people >= 0, s, "min_people", min_people, "must be >= 0");
    require(max_people >= min_people && max_people <= 64, s, "max_people", max_people, "must be in [min_people, 64]");
    auto count = [&](int v, const char* name, int max) {
        require(v >= 0 && v <= max, s, name, v, "must be in [0, " + std::to_string(max) + "]");
    };
    count(max_boxes, "max_boxes", 32);
    count(max_polygons, "max_polygons", 32);
    count(max_partitions, "max_partitions", 32);
    count(max_posts, "max_posts", 64);
    count(max_tables, "max_tables", 32);
    count(max_chairs, "max_chairs", 64);
    require(std::isfinite(max_robot_speed) && max_robot_speed >= 0.2 && max_robot_speed <= 3.0, s, "max_robot_speed",
            max_robot_speed, "must be in [0.2, 3] m/s");
    require(std::isfinite(duration) && duration > 0.0 && duration <= 3600.0, s, "duration", duration,
            "must be in (0, 3600] s");
    require(std::isfinite(rate_hz) && rate_hz > 0.0 && rate_hz <= 10.0, s, "rate_hz", rate_hz, "must be in (0, 10] Hz");
}

namespace {

using core::Vec2;
constexpr double kPi = core::kPi;

/// A disc that later things keep out of.
struct Disc {
    Vec2 centre;
    double radius;
};

/// Rejection sampling of free spots inside the room, away from everything placed so far.
class Placer {
public:
    Placer(detail::SeededStream& rng, double w, double h, double margin) : rng_(rng), w_(w), h_(h), margin_(margin) {}
    /// A free centre for a disc of `radius`, or false after 200 tries.
    bool find(double radius, Vec2& out) {
        for (int attempt = 0; attempt < 200; ++attempt) {
            const double lo = margin_ + radius;
            if (w_ - lo <= lo || h_ - lo <= lo) return false;
            const Vec2 p(rng_.uniform(lo, w_ - lo), rng_.uniform(lo, h_ - lo));
            if (is_free(p, radius)) {
                out = p;
                return true;
            }
        }
        return false;
    }
    bool is_free(const Vec2& p, double radius) const {
        for (const Disc& d : taken_)
            if ((d.centre - p).norm() < d.radius + radius) return false;
        return true;
    }
    void take(const Vec2& c, double radius) { taken_.push_back({c, radius}); }

private:
    detail::SeededStream& rng_;
    double w_, h_, margin_;
    std::vector<Disc> taken_;
};

LaserParams random_laser(detail::SeededStream& rng, const LegSceneParams& p) {
    LaserParams lp;
    lp.preset = "custom";
    const double res = core::deg_to_rad(rng.uniform(p.min_resolution_deg, p.max_resolution_deg));
    lp.fov = core::deg_to_rad(rng.uniform(p.min_fov_deg, p.max_fov_deg));
    if (lp.fov > 2.0 * kPi - res) {  // a full turn: the last beam stops one step short of the first
        lp.beams = std::max(2, static_cast<int>(std::lround(2.0 * kPi / res)));
    } else {
        lp.beams = std::max(2, static_cast<int>(std::lround(lp.fov / res)) + 1);
    }
    lp.fov = res * (lp.beams - 1);
    lp.range_min = rng.uniform(0.02, 0.15);
    lp.range_max = rng.uniform(p.min_range_max, p.max_range_max);
    lp.rate_hz = p.rate_hz;
    lp.noise_std = rng.uniform(0.003, p.max_noise_std);
    lp.dropout = rng.uniform(0.0, p.max_dropout);
    lp.mixed_pixels = rng.uniform(0.0, p.max_mixed_pixels);
    return lp;
}

/// A convex polygon: `n` sorted random angles on an ellipse of radii (a, b), rotated by yaw, about c.
Obstacle random_polygon(detail::SeededStream& rng, const Vec2& c, double a, double b) {
    const int n = rng.integer(3, 8);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2.0 * kPi));
    std::sort(angles.begin(), angles.end());
    const Eigen::Rotation2Dd rot(rng.uniform(-kPi, kPi));
    Obstacle o;
    for (double t : angles) o.vertices.push_back(c + rot * Vec2(a * std::cos(t), b * std::sin(t)));
    return o;
}

/// Points on an ellipse are in convex position; reject slivers (near-duplicate angles) so the outline is
/// strictly convex with a usable area.
bool usable_polygon(const Obstacle& o) {
    const std::size_t n = o.vertices.size();
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = o.vertices[i];
        const Vec2& b = o.vertices[(i + 1) % n];
        const Vec2& c = o.vertices[(i + 2) % n];
        const Vec2 e1 = b - a, e2 = c - b;
        if (e1.norm() < 0.05 || e1.x() * e2.y() - e1.y() * e2.x() <= 1e-4) return false;
        area += a.x() * b.y() - a.y() * b.x();
    }
    return area > 0.02;
}

PersonSpec random_person(detail::SeededStream& rng, const LegSceneParams& p, int id, const Vec2& at, double w,
                         double h) {
    PersonSpec ps;
    ps.id = id;
    const proxemics::Emotion emotions[] = {proxemics::Emotion::happy, proxemics::Emotion::neutral,
                                           proxemics::Emotion::angry};
    ps.emotion = emotions[rng.integer(0, 2)];
    ps.age = rng.chance(0.15) ? proxemics::AgeGroup::child : proxemics::AgeGroup::adult;
    ps.body = LegParams::for_age(ps.age);
    ps.body.leg_radius = rng.uniform(p.min_leg_radius, p.max_leg_radius);
    const double min_sep = 2.0 * ps.body.leg_radius + 0.02;
    ps.body.leg_separation = std::max(min_sep, rng.uniform(0.12, 0.40));
    ps.body.body_radius = std::max(ps.body.body_radius, 0.5 * ps.body.leg_separation + ps.body.leg_radius + 0.02);
    ps.body.cadence = rng.uniform(1.4, 2.4);
    ps.body.stride_scale = rng.uniform(0.5, 1.5);
    if (rng.chance(p.clothing_fraction)) ps.body.clothing = rng.chance(0.5) ? Clothing::skirt : Clothing::coat;
    ps.start = core::Pose2(at, rng.uniform(-kPi, kPi));
    if (rng.chance(p.standing_fraction)) {
        ps.behaviour = Behaviour::standing;
        ps.speed = 0.0;
        return ps;
    }
    ps.behaviour = rng.chance(0.5) ? Behaviour::social_force : Behaviour::waypoints;
    ps.speed = rng.uniform(0.3, 1.6);
    const double margin = 0.6;
    const int n = rng.integer(1, 4);
    for (int k = 0; k < n; ++k)
        ps.waypoints.emplace_back(rng.uniform(margin, w - margin), rng.uniform(margin, h - margin));
    ps.loop = rng.chance(0.5);
    ps.start_delay = rng.chance(0.2) ? rng.uniform(0.0, 5.0) : 0.0;
    return ps;
}

}  // namespace

LegScene random_leg_scene(std::uint64_t seed, const LegSceneParams& params) {
    params.validate();
    detail::SeededStream rng(seed ^ 0x1e65ce11e5ULL);
    LegScene out;
    Scenario& s = out.scenario;
    s.name = "legscene_" + std::to_string(seed);
    s.seed = seed;
    s.duration = params.duration;
    s.laser = random_laser(rng, params);
    const double w = rng.uniform(params.min_room_size, params.max_room_size);
    const double h = rng.uniform(params.min_room_size, params.max_room_size);
    s.bounds_min = Vec2(0.0, 0.0);
    s.bounds_max = Vec2(w, h);
    s.walls = true;
    Placer place(rng, w, h, 0.5);

    // The sensor: a start and a goal across the room; it stands still in some scenes.
    const Vec2 start(rng.uniform(1.0, w - 1.0), rng.uniform(1.0, h - 1.0));
    Vec2 goal(rng.uniform(1.0, w - 1.0), rng.uniform(1.0, h - 1.0));
    if ((goal - start).norm() < 1.0) goal = Vec2(w - start.x(), h - start.y());
    s.robot_start = core::Pose2(start, rng.uniform(-kPi, kPi));
    s.goal = core::Pose2(goal, 0.0);
    out.robot_speed = rng.chance(params.standing_robot_fraction) ? 0.0 : rng.uniform(0.2, params.max_robot_speed);
    place.take(start, s.pepper.radius + 0.3);
    place.take(goal, 0.3);

    // Walls and objects of many shapes.
    const int partitions = rng.integer(0, params.max_partitions);
    for (int i = 0; i < partitions; ++i) {
        const Vec2 size(rng.uniform(0.08, 0.3), rng.uniform(1.0, 0.5 * std::min(w, h)));
        Vec2 c;
        if (!place.find(0.5 * size.norm(), c)) break;
        const double yaw = rng.chance(0.7) ? (rng.chance(0.5) ? 0.0 : 0.5 * kPi) : rng.uniform(-kPi, kPi);
        s.obstacles.push_back(Obstacle::box(c, size, yaw));
        place.take(c, 0.5 * size.norm());
    }
    const int boxes = rng.integer(0, params.max_boxes);
    for (int i = 0; i < boxes; ++i) {
        const Vec2 size(rng.uniform(0.2, 2.0), rng.uniform(0.2, 1.2));
        Vec2 c;
        if (!place.find(0.5 * size.norm(), c)) break;
        s.obstacles.push_back(Obstacle::box(c, size, rng.uniform(-kPi, kPi)));
        place.take(c, 0.5 * size.norm());
    }
    const int polygons = rng.integer(0, params.max_polygons);
    for (int i = 0; i < polygons; ++i) {
        const double a = rng.uniform(0.15, 1.0), b = rng.uniform(0.15, 1.0);
        Vec2 c;
        if (!place.find(std::max(a, b), c)) break;
        Obstacle o = random_polygon(rng, c, a, b);
        if (!usable_polygon(o)) continue;
        s.obstacles.push_back(std::move(o));
        place.take(c, std::max(a, b));
    }
    const int posts = rng.integer(0, params.max_posts);
    for (int i = 0; i < posts; ++i) {
        const double r = 0.02 * std::exp(rng.uniform(0.0, std::log(20.0)));  // 0.02-0.4 m, log-uniform
        Vec2 c;
        if (!place.find(r * 1.5, c)) break;
        s.furniture.push_back(Furniture::post(c, r));
        place.take(c, r * 1.5);
    }
    const int tables = rng.integer(0, params.max_tables);
    for (int i = 0; i < tables; ++i) {
        Furniture f;
        f.kind = Furniture::Kind::table;
        f.size = Vec2(rng.uniform(0.6, 1.8), rng.uniform(0.5, 1.0));
        f.leg_radius = rng.uniform(0.012, 0.05);
        f.yaw = rng.uniform(-kPi, kPi);
        if (!place.find(0.5 * f.size.norm(), f.center)) break;
        s.furniture.push_back(f);
        place.take(f.center, 0.5 * f.size.norm());
    }
    const int chairs = rng.integer(0, params.max_chairs);
    for (int i = 0; i < chairs; ++i) {
        Furniture f;
        f.kind = Furniture::Kind::chair;
        const double side = rng.uniform(0.38, 0.55);
        f.size = Vec2(side, side * rng.uniform(0.9, 1.1));
        f.leg_radius = rng.uniform(0.008, 0.025);
        f.yaw = rng.uniform(-kPi, kPi);
        if (!place.find(0.5 * f.size.norm(), f.center)) break;
        s.furniture.push_back(f);
        place.take(f.center, 0.5 * f.size.norm());
    }

    // People.
    const int wanted = rng.integer(params.min_people, params.max_people);
    for (int i = 0; i < wanted; ++i) {
        Vec2 at;
        if (!place.find(0.45, at)) break;
        PersonSpec ps = random_person(rng, params, i + 1, at, w, h);
        place.take(at, ps.body.body_radius + 0.1);
        s.people.push_back(std::move(ps));
    }
    s.validate();
    return out;
}

}  // namespace emonav::sim
