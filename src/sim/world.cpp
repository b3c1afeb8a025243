// The Box2D world behind emonav::sim::World.
#include "emonav/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "emonav/core/detail/splitmix64.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/costmap/map_io.hpp"
#include "emonav/sim/detail/ray_caster.hpp"
#include "emonav/sim/detail/social_force.hpp"
#include "emonav/sim/initial_overlap.hpp"

namespace emonav::sim {

using core::Vec2;

proxemics::Person PersonState::as_person() const {
    proxemics::Person p;
    p.id = id;
    p.position = position;
    p.velocity = velocity;
    p.emotion = emotion;
    p.age = age;
    p.emotion_confidence = 1.0;
    p.track_confidence = 1.0;
    return p;
}

namespace {

// What a Box2D fixture belongs to (stored in its user data).
enum class Tag : std::uintptr_t { wall = 1, furniture = 2, robot = 3, person = 4 };

// Counts the robot's contact onsets and classifies each by fault (ContactStats). Every body's user data
// holds its index into `memory` (set when the world is built).
class ContactCounter : public b2ContactListener {
public:
    struct Memory {
        int touching = 0;          // fixtures of this body touching the robot now
        double last_end = -1e300;  // [s] when the last contact with the robot ended
        bool encounter_robot_caused = false;
    };
    int touching = 0;
    ContactStats stats;
    std::vector<ContactEvent> events;
    std::vector<Memory> memory;       // per body (index in the body's user data)
    std::vector<int> person_of_body;  // per body: the person's index, or -1
    const b2Body* robot = nullptr;
    b2Vec2 command = b2Vec2(0.0f, 0.0f);  // the robot's commanded velocity, world frame
    const double* time = nullptr;

    void BeginContact(b2Contact* c) override {
        b2Fixture* mine = robot_fixture(c);
        if (!mine) return;
        ++touching;
        ++stats.onsets;
        const bool robot_is_a = mine == c->GetFixtureA();
        b2Fixture* other = robot_is_a ? c->GetFixtureB() : c->GetFixtureA();
        b2WorldManifold wm;
        c->GetWorldManifold(&wm);
        const b2Vec2 n = robot_is_a ? wm.normal : -wm.normal;  // from the robot towards the other body
        const double moving = static_cast<double>(b2Dot(robot->GetLinearVelocity(), n));
        const double commanded = static_cast<double>(b2Dot(command, n));
        const bool caused = moving > ContactStats::kRobotCausedSpeed || commanded > ContactStats::kRobotCausedSpeed;
        if (caused) {
            ++stats.robot_caused;
            if (other->GetUserData().pointer == static_cast<std::uintptr_t>(Tag::person)) ++stats.robot_caused_people;
        } else {
            ++stats.other;
        }
        ContactEvent ev;
        ev.t = *time;
        ev.person = person_of_body[other->GetBody()->GetUserData().pointer];
        ev.with_person = ev.person >= 0;
        ev.robot_caused = caused;
        ev.robot_speed_toward = moving;
        ev.command_speed_toward = commanded;
        ev.where = Vec2(static_cast<double>(robot->GetPosition().x), static_cast<double>(robot->GetPosition().y));
        events.push_back(ev);
        Memory& m = memory_of(other);
        if (m.touching++ == 0 && *time - m.last_end > ContactStats::kEncounterGap) {
            ++stats.encounters;
            m.encounter_robot_caused = false;
        }
        if (caused && !m.encounter_robot_caused) {
            m.encounter_robot_caused = true;
            ++stats.robot_caused_encounters;
        }
    }
    void EndContact(b2Contact* c) override {
        b2Fixture* mine = robot_fixture(c);
        if (!mine) return;
        --touching;
        b2Fixture* other = mine == c->GetFixtureA() ? c->GetFixtureB() : c->GetFixtureA();
        Memory& m = memory_of(other);
        if (--m.touching == 0) m.last_end = *time;
    }

private:
    static b2Fixture* robot_fixture(b2Contact* c) {
        const auto robot_tag = static_cast<std::uintptr_t>(Tag::robot);
        if (c->GetFixtureA()->GetUserData().pointer == robot_tag) return c->GetFixtureA();
        if (c->GetFixtureB()->GetUserData().pointer == robot_tag) return c->GetFixtureB();
        return nullptr;
    }
    Memory& memory_of(b2Fixture* f) { return memory[f->GetBody()->GetUserData().pointer]; }
};

// [m] a skirt's hem reaches this far beyond the standing legs' outer edges.
constexpr double kSkirtMargin = 0.03;
// [m] neighbouring returns farther apart than this form a depth edge (where mixed pixels occur).
constexpr double kMixedPixelEdge = 0.05;

/// The laser-visible outline of a person at leg height: legs, a skirt, or a coat (the hull of the legs).
void add_person_shapes(const PersonState& p, detail::RayCaster& caster) {
    using detail::HitKind;
    if (p.clothing == Clothing::skirt) {
        caster.add(detail::Circle{0.5 * (p.legs[0] + p.legs[1]), p.skirt_radius, HitKind::leg});
        return;
    }
    for (const Vec2& leg : p.legs) caster.add(detail::Circle{leg, p.leg_radius, HitKind::leg});
    if (p.clothing != Clothing::coat) return;
    // The two outer tangents of equal circles: the segments between the circles, offset by the radius.
    const Vec2 d = p.legs[1] - p.legs[0];
    const double len = d.norm();
    if (len <= 1e-9) return;
    const Vec2 normal = Vec2(-d.y(), d.x()) / len * p.leg_radius;
    caster.add(detail::Segment{p.legs[0] + normal, p.legs[1] + normal, HitKind::leg});
    caster.add(detail::Segment{p.legs[0] - normal, p.legs[1] - normal, HitKind::leg});
}

b2Vec2 to_b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
Vec2 from_b2(const b2Vec2& v) { return Vec2(static_cast<double>(v.x), static_cast<double>(v.y)); }

// Distance from p to a convex polygon (0 inside).
double polygon_distance(const std::vector<Vec2>& poly, const Vec2& p, Vec2* nearest = nullptr) {
    bool inside = true;
    double best = INFINITY;
    Vec2 best_point = p;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % n];
        const Vec2 e = b - a;
        const Vec2 d = p - a;
        if (e.x() * d.y() - e.y() * d.x() < 0.0) inside = false;
        const double u = std::clamp(d.dot(e) / e.squaredNorm(), 0.0, 1.0);
        const Vec2 q = a + u * e;
        const double dist = (p - q).norm();
        if (dist < best) {
            best = dist;
            best_point = q;
        }
    }
    if (nearest) *nearest = best_point;
    return inside ? 0.0 : best;
}

std::vector<Vec2> box_outline(const Vec2& center, const Vec2& size, double yaw) {
    return Obstacle::box(center, size, yaw).vertices;
}

}  // namespace

struct World::Impl {
    Scenario sc;
    b2World world{b2Vec2(0.0f, 0.0f)};
    ContactCounter contacts;
    b2Body* robot = nullptr;
    std::vector<b2Body*> person_bodies;
    std::vector<PersonState> people;
    std::vector<detail::WalkerState> walkers;
    std::vector<std::vector<Vec2>> solids;  // every static outline (walls, obstacles, furniture footprints)
    std::vector<detail::Segment> segments;  // laser-visible static segments
    std::vector<detail::Circle> circles;    // laser-visible static circles (furniture legs)
    detail::RayCaster caster;
    std::vector<double> mixed_dist;  // cast ranges after mixed pixels (mix_edges)
    std::vector<detail::HitKind> mixed_kind;
    std::vector<std::uint8_t> blank;  // per beam: never returns
    std::mt19937_64 laser_rng, odom_rng;
    std::normal_distribution<double> normal{0.0, 1.0};
    std::uniform_real_distribution<double> uniform{0.0, 1.0};
    core::Twist2 velocity;  // body frame, after the limits
    core::Pose2 odom;
    long ticks = 0;
    long scans = 0;
    double time = 0.0;

    // The index of the next body in contacts.memory.
    std::uintptr_t next_body_index(int person = -1) {
        contacts.memory.emplace_back();
        contacts.person_of_body.push_back(person);
        return contacts.memory.size() - 1;
    }

    explicit Impl(const Scenario& s) : sc(s) {
        sc.validate();
        require_no_initial_overlap(sc);
        contacts.time = &time;
        contacts.events.reserve(64);
        std::uint64_t seed = sc.seed;
        laser_rng.seed(core::detail::splitmix64_next(seed));
        odom_rng.seed(core::detail::splitmix64_next(seed));
        world.SetContactListener(&contacts);
        build_static();
        build_robot();
        build_people();
        blank.assign(static_cast<std::size_t>(sc.laser.beams), 0);
        for (const auto& r : sc.laser.blank_ranges)
            for (int i = r.first; i < r.second; ++i) blank[static_cast<std::size_t>(i)] = 1;
        odom = robot_pose();
    }

    void add_static_polygon(const std::vector<Vec2>& poly, Tag tag, bool laser_visible) {
        b2BodyDef bd;
        bd.type = b2_staticBody;
        bd.userData.pointer = next_body_index();
        b2Body* body = world.CreateBody(&bd);
        std::vector<b2Vec2> pts;
        for (const Vec2& v : poly) pts.push_back(to_b2(v));
        b2PolygonShape shape;
        shape.Set(pts.data(), static_cast<int32>(pts.size()));
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.friction = 0.0f;
        fd.userData.pointer = static_cast<std::uintptr_t>(tag);
        body->CreateFixture(&fd);
        solids.push_back(poly);
        if (laser_visible)
            for (std::size_t i = 0; i < poly.size(); ++i)
                segments.push_back({poly[i], poly[(i + 1) % poly.size()], detail::HitKind::wall});
    }

    // A map_server map: each row's runs of lethal cells, merged with identical runs of the rows above
    // into rectangles, become static boxes (a straight wall is one box).
    void build_from_map() {
        const costmap::Costmap2D map = costmap::load_map(sc.map_file);
        const double r = map.resolution();
        struct Open {
            unsigned x0, x1, y0;
        };
        std::vector<Open> open, next;
        auto emit = [&](const Open& o, unsigned y_end) {
            const Vec2 lo = map.origin() + Vec2(o.x0 * r, o.y0 * r);
            const Vec2 hi = map.origin() + Vec2(o.x1 * r, y_end * r);
            add_static_polygon(box_outline(0.5 * (lo + hi), hi - lo, 0.0), Tag::wall, true);
        };
        for (unsigned y = 0; y <= map.size_y(); ++y) {
            next.clear();
            if (y < map.size_y()) {
                unsigned x = 0;
                while (x < map.size_x()) {
                    if (map.cost(x, y) != costmap::cost::lethal) {
                        ++x;
                        continue;
                    }
                    const unsigned x0 = x;
                    while (x < map.size_x() && map.cost(x, y) == costmap::cost::lethal) ++x;
                    next.push_back({x0, x, y});
                }
            }
            // Runs continuing an open rectangle extend it; the others start one; unmatched ones close.
            for (Open& n : next)
                for (const Open& o : open)
                    if (o.x0 == n.x0 && o.x1 == n.x1) n.y0 = o.y0;
            for (const Open& o : open) {
                bool continued = false;
                for (const Open& n : next) continued = continued || (n.x0 == o.x0 && n.x1 == o.x1);
                if (!continued) emit(o, y);
            }
            open.swap(next);
        }
    }

    void build_static() {
        if (!sc.map_file.empty()) build_from_map();
        if (sc.walls) {
            const double t = 0.1;
            const Vec2 lo = sc.bounds_min, hi = sc.bounds_max;
            const double w = hi.x() - lo.x(), h = hi.y() - lo.y();
            add_static_polygon(box_outline(Vec2(lo.x() + 0.5 * w, lo.y() - 0.5 * t), Vec2(w + 2 * t, t), 0.0),
                               Tag::wall, true);
            add_static_polygon(box_outline(Vec2(lo.x() + 0.5 * w, hi.y() + 0.5 * t), Vec2(w + 2 * t, t), 0.0),
                               Tag::wall, true);
            add_static_polygon(box_outline(Vec2(lo.x() - 0.5 * t, lo.y() + 0.5 * h), Vec2(t, h), 0.0), Tag::wall, true);
            add_static_polygon(box_outline(Vec2(hi.x() + 0.5 * t, lo.y() + 0.5 * h), Vec2(t, h), 0.0), Tag::wall, true);
        }
        for (const Obstacle& o : sc.obstacles) add_static_polygon(o.vertices, Tag::wall, true);
        for (const Furniture& f : sc.furniture) {
            add_static_polygon(box_outline(f.center, f.size, f.yaw), Tag::furniture, false);
            for (const Vec2& c : f.leg_centers()) circles.push_back({c, f.leg_radius, detail::HitKind::furniture});
        }
    }

    void build_robot() {
        b2BodyDef bd;
        bd.type = b2_dynamicBody;
        bd.position = to_b2(sc.robot_start.position);
        bd.angle = static_cast<float>(sc.robot_start.yaw);
        bd.bullet = true;
        bd.userData.pointer = next_body_index();
        robot = world.CreateBody(&bd);
        contacts.robot = robot;
        b2CircleShape shape;
        shape.m_radius = static_cast<float>(sc.pepper.radius);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.density = static_cast<float>(sc.pepper.mass / (core::kPi * sc.pepper.radius * sc.pepper.radius));
        fd.friction = 0.0f;
        fd.userData.pointer = static_cast<std::uintptr_t>(Tag::robot);
        robot->CreateFixture(&fd);
    }

    void build_people() {
        for (const PersonSpec& p : sc.people) {
            b2BodyDef bd;
            bd.type = b2_dynamicBody;
            bd.position = to_b2(p.start.position);
            bd.fixedRotation = true;
            bd.userData.pointer = next_body_index(static_cast<int>(person_bodies.size()));
            b2Body* body = world.CreateBody(&bd);
            b2CircleShape shape;
            shape.m_radius = static_cast<float>(p.body.body_radius);
            b2FixtureDef fd;
            fd.shape = &shape;
            fd.density = static_cast<float>(p.body.mass / (core::kPi * p.body.body_radius * p.body.body_radius));
            fd.friction = 0.0f;
            fd.userData.pointer = static_cast<std::uintptr_t>(Tag::person);
            body->CreateFixture(&fd);
            person_bodies.push_back(body);
            PersonState st;
            st.id = p.id;
            st.position = p.start.position;
            st.yaw = p.start.yaw;
            st.leg_radius = p.body.leg_radius;
            st.clothing = p.body.clothing;
            st.skirt_radius = 0.5 * p.body.leg_separation + p.body.leg_radius + kSkirtMargin;
            st.emotion = p.emotion;
            st.emotion_known = p.emotion_known;
            st.age = p.age;
            people.push_back(st);
            detail::WalkerState w;
            w.yaw = p.start.yaw;
            walkers.push_back(w);
            update_legs(people.size() - 1);
        }
    }

    core::Pose2 robot_pose() const {
        return {from_b2(robot->GetPosition()), core::normalize_angle(static_cast<double>(robot->GetAngle()))};
    }

    void update_legs(std::size_t i) {
        const PersonSpec& spec = sc.people[i];
        PersonState& st = people[i];
        const detail::WalkerState& w = walkers[i];
        const Vec2 h(std::cos(w.yaw), std::sin(w.yaw));
        const Vec2 left(-h.y(), h.x());
        const double amp = spec.body.stride_scale * detail::gait_amplitude(w.speed, spec.body.cadence);
        const double s = amp * std::sin(w.phase);
        st.legs[0] = st.position + 0.5 * spec.body.leg_separation * left + s * h;
        st.legs[1] = st.position - 0.5 * spec.body.leg_separation * left - s * h;
        st.yaw = w.yaw;
    }

    void substep(const core::Twist2& cmd, double dt) {
        // Pepper: acceleration limits towards the command, then velocity limits.
        const PepperParams& pp = sc.pepper;
        core::Twist2 target = cmd;
        const double sp = std::hypot(target.vx, target.vy);
        if (sp > pp.max_linear) {
            target.vx *= pp.max_linear / sp;
            target.vy *= pp.max_linear / sp;
        }
        target.wz = std::clamp(target.wz, -pp.max_angular, pp.max_angular);
        double dvx = target.vx - velocity.vx, dvy = target.vy - velocity.vy;
        const double dv = std::hypot(dvx, dvy), dv_max = pp.max_linear_acc * dt;
        if (dv > dv_max) {
            dvx *= dv_max / dv;
            dvy *= dv_max / dv;
        }
        velocity.vx += dvx;
        velocity.vy += dvy;
        velocity.wz += std::clamp(target.wz - velocity.wz, -pp.max_angular_acc * dt, pp.max_angular_acc * dt);
        const double yaw = static_cast<double>(robot->GetAngle());
        const Vec2 vw = Eigen::Rotation2Dd(yaw) * Vec2(velocity.vx, velocity.vy);
        robot->SetLinearVelocity(to_b2(vw));
        contacts.command = to_b2(Eigen::Rotation2Dd(yaw) * Vec2(cmd.vx, cmd.vy));
        robot->SetAngularVelocity(static_cast<float>(velocity.wz));

        // Pedestrians.
        const core::Pose2 rp = robot_pose();
        for (std::size_t i = 0; i < people.size(); ++i) {
            people[i].position = from_b2(person_bodies[i]->GetPosition());
            people[i].velocity = walkers[i].velocity;
        }
        for (std::size_t i = 0; i < people.size(); ++i) {
            detail::Neighbours nb{people, i, rp.position, vw, sc.pepper.radius, solids};
            detail::advance_walker(sc.people[i], sc.social_force, walkers[i], people[i].position, nb, time, dt);
            person_bodies[i]->SetLinearVelocity(to_b2(walkers[i].velocity));
        }

        world.Step(static_cast<float>(dt), 8, 3);
        time += dt;
        for (std::size_t i = 0; i < people.size(); ++i) {
            people[i].position = from_b2(person_bodies[i]->GetPosition());
            people[i].velocity = walkers[i].velocity;
            update_legs(i);
        }
    }

    void step(const core::Twist2& cmd) {
        const core::Pose2 before = robot_pose();
        const int n = sc.physics_substeps;
        const double dt = sc.control_dt() / n;
        for (int k = 0; k < n; ++k) substep(cmd, dt);
        ++ticks;
        time = static_cast<double>(ticks) * sc.control_dt();  // no drift from summing substeps
        const core::Pose2 after = robot_pose();
        core::Pose2 delta = before.inverse().compose(after);
        if (sc.pepper.odom_noise_xy > 0.0) {
            delta.position.x() *= 1.0 + sc.pepper.odom_noise_xy * normal(odom_rng);
            delta.position.y() *= 1.0 + sc.pepper.odom_noise_xy * normal(odom_rng);
        }
        if (sc.pepper.odom_noise_yaw > 0.0) delta.yaw *= 1.0 + sc.pepper.odom_noise_yaw * normal(odom_rng);
        odom = odom.compose(delta);
    }

    // Mixed pixels: at each depth edge between beams i and i + 1, with probability p one of the two beams
    // (either side, equally likely) returns a range uniform between the two surfaces, with the kind of
    // the surface it lies nearer to. Works on copies of the cast ranges (mixed_dist, mixed_kind).
    void mix_edges(double p) {
        mixed_dist = caster.distances();
        mixed_kind = caster.kinds();
        const auto& d = caster.distances();
        const auto& k = caster.kinds();
        for (std::size_t i = 0; i + 1 < d.size(); ++i) {
            if (!std::isfinite(d[i]) || !std::isfinite(d[i + 1]) || std::abs(d[i] - d[i + 1]) <= kMixedPixelEdge)
                continue;
            if (uniform(laser_rng) >= p) continue;
            const std::size_t at = uniform(laser_rng) < 0.5 ? i : i + 1;
            const double w = uniform(laser_rng);
            const double v = d[i] + w * (d[i + 1] - d[i]);
            mixed_dist[at] = v;
            mixed_kind[at] = w < 0.5 ? k[i] : k[i + 1];
        }
    }

    void laser_scan(core::LaserScan& scan, BeamLabels* labels) {
        const LaserParams& lp = sc.laser;
        const core::Pose2 sensor = robot_pose().compose(lp.mount);
        const std::size_t n = static_cast<std::size_t>(lp.beams);
        caster.begin(sensor.position, sensor.yaw + lp.angle_min(), lp.angle_increment(), n, lp.range_max);
        for (const auto& s : segments) caster.add(s);
        for (const auto& c : circles) caster.add(c);
        for (const PersonState& p : people) add_person_shapes(p, caster);
        caster.finish();
        if (lp.mixed_pixels > 0.0) mix_edges(lp.mixed_pixels);
        scan.angle_min = lp.angle_min();
        scan.angle_increment = lp.angle_increment();
        scan.range_min = lp.range_min;
        scan.range_max = lp.range_max;
        scan.scan_time = 1.0 / lp.rate_hz;
        scan.time_increment = 0.0;
        scan.ranges.resize(n);
        scan.intensities.clear();
        if (labels) labels->resize(n);
        const auto& dist = lp.mixed_pixels > 0.0 ? mixed_dist : caster.distances();
        const auto& kind = lp.mixed_pixels > 0.0 ? mixed_kind : caster.kinds();
        for (std::size_t i = 0; i < n; ++i) {
            // Draw the same number of variates per beam whatever it hits, so the stream stays aligned.
            const double noise = lp.noise_std > 0.0 ? lp.noise_std * normal(laser_rng) : 0.0;
            const bool drop = lp.dropout > 0.0 && uniform(laser_rng) < lp.dropout;
            float r;
            std::int8_t label = -1;
            if (blank[i] || drop) {
                r = NAN;
            } else if (!std::isfinite(dist[i])) {
                r = INFINITY;
            } else {
                const double v = dist[i] + noise;
                if (v < lp.range_min) r = -INFINITY;
                else if (v > lp.range_max) r = INFINITY;
                else {
                    r = static_cast<float>(v);
                    label = kind[i] == detail::HitKind::leg ? 1 : 0;
                }
            }
            scan.ranges[i] = r;
            if (labels) (*labels)[i] = label;
        }
        ++scans;
    }

    std::uint64_t hash() const {
        std::uint64_t h = 1469598103934665603ull;
        auto mix = [&](const void* data, std::size_t size) {
            const auto* b = static_cast<const unsigned char*>(data);
            for (std::size_t i = 0; i < size; ++i) {
                h ^= b[i];
                h *= 1099511628211ull;
            }
        };
        auto mix_body = [&](const b2Body* body) {
            const b2Vec2 p = body->GetPosition();
            const float a = body->GetAngle();
            const b2Vec2 v = body->GetLinearVelocity();
            const float w = body->GetAngularVelocity();
            mix(&p, sizeof p);
            mix(&a, sizeof a);
            mix(&v, sizeof v);
            mix(&w, sizeof w);
        };
        mix(&ticks, sizeof ticks);
        mix_body(robot);
        for (const b2Body* b : person_bodies) mix_body(b);
        for (const PersonState& p : people)
            for (const Vec2& l : p.legs) mix(l.data(), 2 * sizeof(double));
        mix(odom.position.data(), 2 * sizeof(double));
        mix(&odom.yaw, sizeof(double));
        return h;
    }
};

World::World(const Scenario& scenario) : impl_(std::make_unique<Impl>(scenario)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step(const core::Twist2& cmd) {
    cmd.validate("World::step cmd");
    impl_->step(cmd);
}
void World::laser_scan(core::LaserScan& scan, BeamLabels* labels) { impl_->laser_scan(scan, labels); }
bool World::scan_due() const {
    const double period = 1.0 / impl_->sc.laser.rate_hz;
    return impl_->time + 1e-9 >= static_cast<double>(impl_->scans) * period;
}
double World::time() const { return impl_->time; }
const Scenario& World::scenario() const { return impl_->sc; }
core::Pose2 World::robot_pose() const { return impl_->robot_pose(); }
core::Twist2 World::robot_velocity() const { return impl_->velocity; }
core::Pose2 World::odom_pose() const { return impl_->odom; }
const std::vector<PersonState>& World::people() const { return impl_->people; }
int World::collisions() const { return impl_->contacts.stats.onsets; }
const ContactStats& World::contacts() const { return impl_->contacts.stats; }
const std::vector<ContactEvent>& World::contact_events() const { return impl_->contacts.events; }
const std::vector<std::vector<Vec2>>& World::static_outlines() const { return impl_->solids; }
bool World::in_contact() const { return impl_->contacts.touching > 0; }
std::uint64_t World::state_hash() const { return impl_->hash(); }

double World::robot_static_clearance() const {
    const Vec2 p = impl_->robot_pose().position;
    double best = INFINITY;
    for (const auto& poly : impl_->solids) best = std::min(best, polygon_distance(poly, p));
    return best;
}

costmap::Costmap2D World::static_map() const {
    const Scenario& sc = impl_->sc;
    const double res = sc.map_resolution;
    const double pad = 0.2;
    const Vec2 origin = sc.bounds_min - Vec2(pad, pad);
    const Vec2 extent = sc.bounds_max - sc.bounds_min + Vec2(2 * pad, 2 * pad);
    const auto nx = static_cast<unsigned>(std::ceil(extent.x() / res));
    const auto ny = static_cast<unsigned>(std::ceil(extent.y() / res));
    costmap::Costmap2D map(nx, ny, res, origin, costmap::cost::free_space);
    for (const auto& poly : impl_->solids) {
        Vec2 lo = poly[0], hi = poly[0];
        for (const Vec2& v : poly) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        const costmap::CellWindow w = map.window_of(lo - Vec2(res, res), hi + Vec2(res, res));
        for (int my = w.min_y; my < w.max_y; ++my)
            for (int mx = w.min_x; mx < w.max_x; ++mx) {
                const Vec2 c = map.map_to_world(mx, my);
                if (polygon_distance(poly, c) < 0.5 * res - 1e-9)
                    map.set_cost(static_cast<unsigned>(mx), static_cast<unsigned>(my), costmap::cost::lethal);
            }
    }
    return map;
}

}  // namespace emonav::sim
