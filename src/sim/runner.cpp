// The closed loop of emonav::sim::Runner.
#include "emonav/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

#include "emonav/costmap/cost_values.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/planning/dwa_planner.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/proxemics/emotion_source.hpp"
#include "emonav/sim/world.hpp"

namespace emonav::sim {

using core::Vec2;

std::string_view to_string(PeopleSource s) {
    return s == PeopleSource::detector ? "detector" : "ground_truth";
}

PeopleSource parse_people_source(std::string_view text, std::string_view where) {
    if (text == "ground_truth") return PeopleSource::ground_truth;
    if (text == "detector") return PeopleSource::detector;
    throw field_error(where, "people_source", text, "expected ground_truth or detector");
}

std::string_view to_string(LocalPlanner p) { return p == LocalPlanner::dwa ? "dwa" : "follower"; }

LocalPlanner parse_local_planner(std::string_view text, std::string_view where) {
    if (text == "follower") return LocalPlanner::follower;
    if (text == "dwa") return LocalPlanner::dwa;
    throw field_error(where, "local_planner", text, "expected follower or dwa");
}

void RunnerParams::validate() const {
    constexpr std::string_view self = "RunnerParams";
    auto pos = [&](double v, const char* f) { require(std::isfinite(v) && v > 0.0, self, f, v, "must be finite and > 0"); };
    auto nonneg = [&](double v, const char* f) { require(std::isfinite(v) && v >= 0.0, self, f, v, "must be finite and >= 0"); };
    nonneg(truth_position_std, "truth_position_std");
    pos(replan_period, "replan_period");
    pos(lookahead, "lookahead");
    pos(max_speed, "max_speed");
    pos(max_yaw_rate, "max_yaw_rate");
    pos(slow_radius, "slow_radius");
    nonneg(block_check_distance, "block_check_distance");
    nonneg(inflation_radius, "inflation_radius");
    pos(cost_scaling_factor, "cost_scaling_factor");
    pos(obstacle_range, "obstacle_range");
    nonneg(zone_margin, "zone_margin");
    require(people_source != PeopleSource::detector || !leg_model.empty(), self, "leg_model", leg_model,
            "a forest file is required for people_source detector");
    proxemics.validate();
    social.validate();
    dijkstra.validate();
    dwa.validate();
}

void RunnerParams::apply_overrides(const std::map<std::string, std::string>& overrides, const std::string& source) {
    RunnerParams p = *this;
    for (const auto& [key, text] : overrides) {
        double v = 0.0;
        std::size_t used = 0;
        bool numeric = true;
        try {
            v = std::stod(text, &used);
            numeric = used == text.size();
        } catch (const std::exception&) {
            numeric = false;
        }
        auto num = [&]() {
            if (!numeric) throw field_error(source, "overrides." + key, text, "must be a number");
            return v;
        };
        auto boolean = [&]() {
            if (text == "true") return true;
            if (text == "false") return false;
            throw field_error(source, "overrides." + key, text, "must be true or false");
        };
        // clang-format off
        if (key == "runner.max_speed") p.max_speed = num();
        else if (key == "runner.lookahead") p.lookahead = num();
        else if (key == "runner.replan_period") p.replan_period = num();
        else if (key == "runner.zone_margin") p.zone_margin = num();
        else if (key == "runner.inflation_radius") p.inflation_radius = num();
        else if (key == "runner.cost_scaling_factor") p.cost_scaling_factor = num();
        else if (key == "runner.truth_position_std") p.truth_position_std = num();
        else if (key == "runner.obstacle_range") p.obstacle_range = num();
        else if (key == "proxemics.happy_radius") p.proxemics.happy_radius = num();
        else if (key == "proxemics.neutral_radius") p.proxemics.neutral_radius = num();
        else if (key == "proxemics.angry_radius") p.proxemics.angry_radius = num();
        else if (key == "proxemics.child_extra") p.proxemics.child_extra = num();
        else if (key == "proxemics.elderly_extra") p.proxemics.elderly_extra = num();
        else if (key == "social.amplitude") p.social.amplitude = num();
        else if (key == "social.covariance") p.social.covariance = num();
        else if (key == "social.factor") p.social.factor = num();
        else if (key == "social.use_personal_zone") p.social.use_personal_zone = boolean();
        else if (key == "runner.local_planner") p.local_planner = parse_local_planner(text, source + ": overrides." + key);
        else if (key == "dwa.sim_time") p.dwa.sim_time = num();
        else if (key == "dwa.path_distance") p.dwa.weights.path_distance = num();
        else if (key == "dwa.goal_distance") p.dwa.weights.goal_distance = num();
        else if (key == "dwa.obstacle") p.dwa.weights.obstacle = num();
        else if (key == "dijkstra.neutral_cost") p.dijkstra.neutral_cost = num();
        else if (key == "dijkstra.cost_factor") p.dijkstra.cost_factor = num();
        else if (key == "dijkstra.use_astar") p.dijkstra.use_astar = boolean();
        else throw field_error(source, "overrides." + key, text, "unknown override (see docs/scenarios.md)");
        // clang-format on
    }
    try {
        p.validate();
    } catch (const Error& e) {
        throw Error(source + ": overrides: " + e.what());
    }
    *this = p;
}

namespace {

// costmap_2d's inflation cost at distance d from an obstacle cell.
std::uint8_t inflation_cost(double d, double inscribed, double radius, double scaling) {
    if (d <= 0.0) return costmap::cost::lethal;
    if (d <= inscribed) return costmap::cost::inscribed;
    if (d > radius) return costmap::cost::free_space;
    const double c = (costmap::cost::inscribed - 1) * std::exp(-scaling * (d - inscribed));
    return static_cast<std::uint8_t>(std::clamp(c, 0.0, 252.0));
}

// A square stamp of inflation costs around one obstacle cell.
struct Kernel {
    int half = 0;
    std::vector<std::uint8_t> cost;  // (2 half + 1)^2
    void build(double res, double inscribed, double radius, double scaling) {
        half = static_cast<int>(std::ceil(radius / res));
        const int w = 2 * half + 1;
        cost.assign(static_cast<std::size_t>(w * w), 0);
        for (int dy = -half; dy <= half; ++dy)
            for (int dx = -half; dx <= half; ++dx)
                cost[static_cast<std::size_t>((dy + half) * w + dx + half)] =
                    inflation_cost(res * std::hypot(dx, dy), inscribed, radius, scaling);
    }
    void stamp(costmap::Costmap2D& m, int cx, int cy) const {
        const int w = 2 * half + 1;
        const int nx = static_cast<int>(m.size_x()), ny = static_cast<int>(m.size_y());
        const int y0 = std::max(0, cy - half), y1 = std::min(ny - 1, cy + half);
        const int x0 = std::max(0, cx - half), x1 = std::min(nx - 1, cx + half);
        std::uint8_t* data = m.data();
        for (int y = y0; y <= y1; ++y) {
            const std::uint8_t* k = &cost[static_cast<std::size_t>((y - cy + half) * w + (x0 - cx + half))];
            std::uint8_t* row = data + static_cast<std::size_t>(y) * m.size_x();
            for (int x = x0; x <= x1; ++x, ++k) row[x] = std::max(row[x], *k);
        }
    }
};

metrics::EpisodeParams episode_params(const Scenario& sc) {
    metrics::EpisodeParams ep;
    ep.name = sc.name;
    ep.has_goal = true;
    ep.goal = sc.goal.position;
    ep.goal_tolerance = sc.goal_tolerance;
    ep.robot.radius = sc.pepper.radius;
    ep.clearance_backend = metrics::ClearanceBackend::analytic;
    ep.reserve_steps = static_cast<std::size_t>(sc.duration * sc.control_rate) + 2;
    return ep;
}

}  // namespace

struct Runner::Impl {
    RunnerParams params;
    std::optional<perception::RandomForest> forest;

    explicit Impl(const RunnerParams& p) : params(p) {
        params.validate();
        if (params.people_source == PeopleSource::detector) forest = perception::RandomForest::load(params.leg_model);
    }
    Impl(const RunnerParams& p, perception::RandomForest f) : params(p) {
        params.people_source = PeopleSource::detector;
        if (params.leg_model.empty()) params.leg_model = "<in-process forest>";
        params.validate();
        forest = std::move(f);
    }

    RunResult run(const Scenario& sc, const std::function<void(double)>& progress) {
        RunnerParams rp = params;
        rp.apply_overrides(sc.overrides, sc.source.empty() ? sc.name : sc.source);
        proxemics::ProxemicsParams plan_prox = rp.proxemics;
        plan_prox.happy_radius += rp.zone_margin;
        plan_prox.neutral_radius += rp.zone_margin;
        plan_prox.angry_radius += rp.zone_margin;
        plan_prox.robot_radius = sc.pepper.radius;
        const proxemics::ProxemicsPolicy plan_policy(plan_prox);
        proxemics::ProxemicsParams true_prox = rp.proxemics;
        true_prox.robot_radius = sc.pepper.radius;
        const proxemics::ProxemicsPolicy true_policy(true_prox);

        World world(sc);
        RunResult out;
        out.name = sc.name;
        out.bounds_min = sc.bounds_min;
        out.bounds_max = sc.bounds_max;
        out.goal = sc.goal.position;
        for (const auto& o : sc.obstacles) out.outlines.push_back(o.vertices);
        for (const auto& f : sc.furniture) out.outlines.push_back(Obstacle::box(f.center, f.size, f.yaw).vertices);
        for (const auto& p : sc.people) out.true_radius.push_back(true_policy.radius(p.emotion, 1.0, p.age));

        // Costmaps: the static layer inflated once; each tick the obstacle layer's marks (inflated) and the
        // social layer are combined on a copy ("local": 4 layers). The planner falls back to the 3-layer map
        // without the social layer when the robot already stands inside a zone.
        const costmap::Costmap2D static_map = world.static_map();
        out.static_map = static_map;
        const double res = static_map.resolution();
        Kernel kernel;
        kernel.build(res, sc.pepper.radius, std::max(rp.inflation_radius, sc.pepper.radius), rp.cost_scaling_factor);
        costmap::Costmap2D static_inflated = static_map;
        for (unsigned y = 0; y < static_map.size_y(); ++y)
            for (unsigned x = 0; x < static_map.size_x(); ++x)
                if (static_map.cost(x, y) == costmap::cost::lethal)
                    kernel.stamp(static_inflated, static_cast<int>(x), static_cast<int>(y));
        costmap::Costmap2D global = static_inflated;  // static + obstacle + inflation
        costmap::Costmap2D local = static_inflated;   // + social
        costmap::SocialLayer social(rp.social);
        social.match_size(local);
        planning::DijkstraPlanner planner(rp.dijkstra);
        planning::PlanResult plan;
        std::vector<Vec2> path;
        planning::DwaParams dwa_params = rp.dwa;
        dwa_params.max_vel_x = std::min(dwa_params.max_vel_x, sc.pepper.max_linear);
        dwa_params.max_vel_trans = std::min(dwa_params.max_vel_trans, sc.pepper.max_linear);
        dwa_params.control_period = sc.control_dt();
        dwa_params.xy_goal_tolerance = std::min(dwa_params.xy_goal_tolerance, 0.5 * sc.goal_tolerance);
        planning::DwaPlanner dwa(dwa_params);
        planning::DwaResult dwa_result;
        planning::Path dwa_path;
        dwa_path.poses.reserve(4096);

        std::optional<perception::LegDetector> detector;
        std::optional<perception::PeopleTracker> tracker;
        if (rp.people_source == PeopleSource::detector) {
            detector.emplace(*forest);
            tracker.emplace();
        }
        std::mt19937_64 truth_rng(sc.seed * 0x9E3779B97F4A7C15ull + 17);
        std::normal_distribution<double> normal(0.0, 1.0);

        metrics::EpisodeRecorder recorder(episode_params(sc));
        std::vector<metrics::HumanState> humans(sc.people.size());
        std::vector<proxemics::Person> seen;
        seen.reserve(sc.people.size() + 16);
        std::vector<int> seen_truth;  // index of the true person each seen person corresponds to, or -1
        core::LaserScan scan;
        std::vector<double> planned(sc.people.size(), 0.0);

        const long ticks = static_cast<long>(std::ceil(sc.duration * sc.control_rate - 1e-9));
        out.ticks.reserve(static_cast<std::size_t>(ticks) + 1);
        double next_replan = 0.0;
        std::size_t path_index = 0;
        long last_progress = -1;
        std::uint64_t hash = 1469598103934665603ull;
        const auto wall0 = std::chrono::steady_clock::now();

        for (long k = 0;; ++k) {
            const double t = world.time();
            const core::Pose2 pose = world.robot_pose();

            // Metrics on ground truth.
            TickSample sample;
            sample.t = t;
            sample.robot = pose;
            for (std::size_t i = 0; i < sc.people.size(); ++i) {
                const PersonState& ps = world.people()[i];
                metrics::HumanState& h = humans[i];
                h.id = ps.id;
                h.position = ps.position;
                h.velocity = ps.velocity;
                h.personal_distance = out.true_radius[i];
                h.body_radius = sc.people[i].body.body_radius;
                h.emotion = ps.emotion;
                h.age = ps.age;
                sample.people.push_back(ps.as_person());
            }
            recorder.record(t, pose, humans);
            const bool reached = (pose.position - sc.goal.position).norm() <= sc.goal_tolerance;
            if (reached || k >= ticks) {
                sample.planned_radius = planned;
                out.ticks.push_back(std::move(sample));
                out.reached_goal = reached;
                break;
            }

            // Perception.
            world.laser_scan(scan);
            const core::Pose2 sensor = pose.compose(sc.laser.mount);
            seen.clear();
            seen_truth.clear();
            if (detector) {
                const auto& legs = detector->detect(scan, sensor);
                const auto& tracks = tracker->update(legs, t);
                for (const auto& p : tracks) {
                    seen.push_back(p);
                    int best = -1;
                    double best_d = 0.6;
                    for (std::size_t i = 0; i < sc.people.size(); ++i) {
                        const double d = (world.people()[i].position - p.position).norm();
                        if (d < best_d) best_d = d, best = static_cast<int>(i);
                    }
                    seen_truth.push_back(best);
                }
            } else {
                for (std::size_t i = 0; i < sc.people.size(); ++i) {
                    const PersonState& ps = world.people()[i];
                    const Vec2 rel = sensor.to_local(ps.position);
                    const double r = rel.norm(), a = std::atan2(rel.y(), rel.x());
                    const double nx = rp.truth_position_std * normal(truth_rng);
                    const double ny = rp.truth_position_std * normal(truth_rng);
                    if (r > sc.laser.range_max || std::abs(a) > 0.5 * sc.laser.fov) continue;
                    proxemics::Person p = ps.as_person();
                    p.position += Vec2(nx, ny);
                    seen.push_back(p);
                    seen_truth.push_back(static_cast<int>(i));
                }
            }
            // Emotion source: the true emotion of people the scenario says the robot knows, else unknown.
            for (std::size_t j = 0; j < seen.size(); ++j) {
                const int i = seen_truth[j];
                const bool known = i >= 0 && sc.people[static_cast<std::size_t>(i)].emotion_known;
                seen[j].emotion = known ? sc.people[static_cast<std::size_t>(i)].emotion : proxemics::Emotion::unknown;
                seen[j].emotion_confidence = known ? 1.0 : 0.0;
                if (i >= 0) seen[j].age = sc.people[static_cast<std::size_t>(i)].age;
            }
            std::fill(planned.begin(), planned.end(), 0.0);
            for (std::size_t j = 0; j < seen.size(); ++j)
                if (seen_truth[j] >= 0) planned[static_cast<std::size_t>(seen_truth[j])] = plan_policy.radius(seen[j]);
            sample.planned_radius = planned;
            out.ticks.push_back(std::move(sample));

            // Costmaps: obstacle marks from the scan (not already static), inflated; then the social layer.
            std::copy(static_inflated.data(), static_inflated.data() + static_inflated.cell_count(), global.data());
            for (std::size_t i = 0; i < scan.size(); ++i) {
                if (!scan.is_valid(i) || scan.ranges[i] > rp.obstacle_range) continue;
                const Vec2 hit = sensor.to_parent(scan.point(i));
                costmap::Cell c;
                if (!static_map.world_to_map(hit, c) || static_map.cost(c.x, c.y) == costmap::cost::lethal) continue;
                if (global.cost(c.x, c.y) == costmap::cost::lethal) continue;
                kernel.stamp(global, static_cast<int>(c.x), static_cast<int>(c.y));
            }
            social.set_people(seen, plan_policy, t);

            // Global planning on a period, or when the path ahead is blocked (by an obstacle cell, or by a
            // personal zone: the social layer's cost_at, so the local map is only drawn when planning).
            bool blocked = path.empty();
            if (!blocked) {
                double along = 0.0;
                for (std::size_t i = path_index; i + 1 < path.size() && along < rp.block_check_distance; ++i) {
                    along += (path[i + 1] - path[i]).norm();
                    if ((path[i + 1] - pose.position).norm() <= 0.4) continue;
                    costmap::Cell c;
                    const bool hit = global.world_to_map(path[i + 1], c) && global.cost(c.x, c.y) >= costmap::cost::inscribed;
                    if (hit || social.cost_at(path[i + 1]) >= costmap::cost::inscribed) {
                        blocked = true;
                        break;
                    }
                }
            }
            const bool use_dwa = rp.local_planner == LocalPlanner::dwa;
            if (use_dwa || blocked || t + 1e-9 >= next_replan) {
                std::copy(global.data(), global.data() + global.cell_count(), local.data());
                costmap::WorldBounds bounds;
                social.update_bounds({pose, t}, bounds);
                if (!bounds.empty())
                    social.update_costs(local, local.window_of(Vec2(bounds.min_x, bounds.min_y), Vec2(bounds.max_x, bounds.max_y)));
            }
            if (blocked || t + 1e-9 >= next_replan) {
                next_replan = t + rp.replan_period;
                planner.plan(local, pose, sc.goal, plan);
                if (plan.status != planning::PlanStatus::ok) planner.plan(global, pose, sc.goal, plan);
                ++out.replans;
                if (plan.status == planning::PlanStatus::ok) {
                    path.clear();
                    for (const auto& p : plan.path.poses) path.push_back(p.position);
                    path_index = 0;
                } else {
                    ++out.plan_failures;
                    path.clear();
                }
            }

            // Local control: follow the path's carrot (holonomic), facing the direction of travel.
            core::Twist2 cmd;
            if (use_dwa && !path.empty()) {
                dwa_path.poses.clear();
                for (std::size_t i = path_index; i < path.size(); ++i) dwa_path.poses.push_back(plan.path.poses[std::min(i, plan.path.poses.size() - 1)]);
                dwa_path.poses.back().yaw = sc.goal.yaw;
                dwa.compute({pose, world.robot_velocity()}, dwa_path, local, dwa_result);
                cmd = dwa_result.cmd;
                if (dwa_result.status == planning::DwaStatus::no_valid_trajectory ||
                    dwa_result.status == planning::DwaStatus::path_blocked)
                    next_replan = t;  // replan at the next tick
                // Keep path_index near the robot for the path trimming above.
                double best = INFINITY;
                const std::size_t end = std::min(path.size(), path_index + 40);
                for (std::size_t i = path_index; i < end; ++i) {
                    const double d = (path[i] - pose.position).squaredNorm();
                    if (d < best) best = d, path_index = i;
                }
            } else if (!path.empty()) {
                double best = INFINITY;
                const std::size_t end = std::min(path.size(), path_index + 40);
                for (std::size_t i = path_index; i < end; ++i) {
                    const double d = (path[i] - pose.position).squaredNorm();
                    if (d < best) best = d, path_index = i;
                }
                std::size_t c = path_index;
                double along = 0.0;
                while (c + 1 < path.size() && along < rp.lookahead) {
                    along += (path[c + 1] - path[c]).norm();
                    ++c;
                }
                const Vec2 to = path[c] - pose.position;
                const double goal_d = (sc.goal.position - pose.position).norm();
                const double speed = rp.max_speed * std::min(1.0, goal_d / rp.slow_radius);
                if (to.norm() > 1e-6) {
                    const Vec2 v = pose.rotation().inverse() * (to.normalized() * speed);
                    cmd.vx = v.x();
                    cmd.vy = v.y();
                    cmd.wz = std::clamp(1.5 * core::angle_diff(std::atan2(to.y(), to.x()), pose.yaw), -rp.max_yaw_rate,
                                        rp.max_yaw_rate);
                }
            }
            world.step(cmd);
            hash = (hash ^ world.state_hash()) * 1099511628211ull;
            if (progress) {
                const long pct = 100 * k / std::max(1L, ticks);
                if (pct != last_progress) {
                    last_progress = pct;
                    progress(static_cast<double>(k) / static_cast<double>(std::max(1L, ticks)));
                }
            }
        }
        const auto wall1 = std::chrono::steady_clock::now();
        out.wall_time_s = std::chrono::duration<double>(wall1 - wall0).count();
        out.sim_time_s = world.time();
        out.real_time_factor = out.wall_time_s > 0.0 ? out.sim_time_s / out.wall_time_s : 0.0;
        out.metrics = recorder.metrics();
        out.sii = recorder.sii_series();
        out.world_collisions = world.collisions();
        out.state_hash = hash;
        if (progress) progress(1.0);
        return out;
    }
};

Runner::Runner(const RunnerParams& params) : impl_(std::make_unique<Impl>(params)) {}
Runner::Runner(const RunnerParams& params, perception::RandomForest forest)
    : impl_(std::make_unique<Impl>(params, std::move(forest))) {}
Runner::~Runner() = default;
Runner::Runner(Runner&&) noexcept = default;
Runner& Runner::operator=(Runner&&) noexcept = default;
RunResult Runner::run(const Scenario& scenario, const std::function<void(double)>& progress) {
    return impl_->run(scenario, progress);
}
const RunnerParams& Runner::params() const { return impl_->params; }

}  // namespace emonav::sim
