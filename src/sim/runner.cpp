// The closed loop of emonav::sim::Runner: world -> laser -> people (detector + tracker, or noisy truth)
// -> emotion source -> costmaps -> Dijkstra -> DWA (or follower) -> Pepper, with metrics on ground truth.
#include "emonav/sim/runner.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "emonav/perception/default_model.hpp"
#include "emonav/sim/world.hpp"
#include "loop_control.hpp"
#include "loop_costmaps.hpp"
#include "loop_people.hpp"

namespace emonav::sim {

namespace {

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

proxemics::ProxemicsPolicy policy(const RunnerParams& rp, const Scenario& sc, double margin) {
    proxemics::ProxemicsParams p = rp.proxemics;
    p.happy_radius += margin;
    p.neutral_radius += margin;
    p.angry_radius += margin;
    p.robot_radius = sc.pepper.radius;
    return proxemics::ProxemicsPolicy(p);
}

// The static world for the figures.
void describe_world(const Scenario& sc, const World& world, const proxemics::ProxemicsPolicy& truth, RunResult& out) {
    out.name = sc.name;
    out.bounds_min = sc.bounds_min;
    out.bounds_max = sc.bounds_max;
    out.goal = sc.goal.position;
    out.goal_tolerance = sc.goal_tolerance;
    out.robot_radius = sc.pepper.radius;
    out.outlines = world.static_outlines();
    for (const auto& p : sc.people) {
        out.true_radius.push_back(truth.radius(p.emotion, 1.0, p.age));
        out.body_radius.push_back(p.body.body_radius);
    }
}

}  // namespace

struct Runner::Impl {
    RunnerParams params;
    std::optional<perception::RandomForest> forest;

    explicit Impl(const RunnerParams& p) : params(p) {
        params.validate();
        if (params.people_source == PeopleSource::detector) {
            if (params.leg_model.empty()) params.leg_model = perception::default_leg_model_path();
            forest = perception::RandomForest::load(params.leg_model);
        }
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
        if (rp.people_source == PeopleSource::detector && !forest) {
            const std::string where = sc.source.empty() ? sc.name : sc.source;
            throw Error(where + ": overrides: runner.people_source detector needs a Runner built with a forest");
        }
        const proxemics::ProxemicsPolicy plan_policy = policy(rp, sc, rp.zone_margin);
        const proxemics::ProxemicsPolicy true_policy = policy(rp, sc, 0.0);

        World world(sc);
        RunResult out;
        describe_world(sc, world, true_policy, out);
        out.static_map = world.static_map();

        detail::PeopleStage people(rp, sc, forest ? &*forest : nullptr);
        detail::CostmapStage maps(rp, sc, out.static_map);
        detail::Controller controller(rp, sc);
        planning::DijkstraPlanner planner(rp.dijkstra);
        planning::PlanResult plan;

        metrics::EpisodeRecorder recorder(episode_params(sc));
        std::vector<metrics::HumanState> humans(sc.people.size());
        core::LaserScan scan;
        std::vector<double> planned(sc.people.size(), 0.0);

        const long ticks = static_cast<long>(std::ceil(sc.duration * sc.control_rate - 1e-9));
        const std::size_t n_people = sc.people.size();
        out.people_count = n_people;
        out.ticks.reserve(static_cast<std::size_t>(ticks) + 1);
        out.people_log.reserve((static_cast<std::size_t>(ticks) + 1) * n_people);
        out.planned_radius_log.reserve((static_cast<std::size_t>(ticks) + 1) * n_people);
        double next_replan = 0.0, next_local = 0.0;
        long last_progress = -1;
        std::uint64_t hash = 1469598103934665603ull;
        const auto wall0 = std::chrono::steady_clock::now();

        for (long k = 0;; ++k) {
            const double t = world.time();
            const core::Pose2 pose = world.robot_pose();

            // Metrics on ground truth.
            out.ticks.push_back({t, pose, world.collisions()});
            for (std::size_t i = 0; i < n_people; ++i) {
                const PersonState& ps = world.people()[i];
                metrics::HumanState& h = humans[i];
                h.id = ps.id;
                h.position = ps.position;
                h.velocity = ps.velocity;
                h.personal_distance = out.true_radius[i];
                h.body_radius = sc.people[i].body.body_radius;
                h.emotion = ps.emotion;
                h.age = ps.age;
                out.people_log.push_back(ps.as_person());
            }
            recorder.record(t, pose, humans);
            const bool reached = (pose.position - sc.goal.position).norm() <= sc.goal_tolerance;
            if (reached || k >= ticks) {
                out.planned_radius_log.insert(out.planned_radius_log.end(), planned.begin(), planned.end());
                out.reached_goal = reached;
                break;
            }

            // Perception and the emotion source.
            world.laser_scan(scan);
            const core::Pose2 sensor = pose.compose(sc.laser.mount);
            people.update(world, scan, sensor, t);
            std::fill(planned.begin(), planned.end(), 0.0);
            for (std::size_t j = 0; j < people.seen().size(); ++j)
                if (const int i = people.truth_index()[j]; i >= 0)
                    planned[static_cast<std::size_t>(i)] = plan_policy.radius(people.seen()[j]);
            out.planned_radius_log.insert(out.planned_radius_log.end(), planned.begin(), planned.end());

            // Costmaps: the local one at its update rate, the global one when planning.
            maps.set_people(people.seen(), plan_policy, t);
            if (k == 0 || t + 1e-9 >= next_local) {
                next_local = t + rp.local_update_period;
                maps.update_local(scan, sensor, pose, t);
            }

            // Global planning on a period, or when the path ahead is blocked by an obstacle or a zone.
            const bool blocked = !controller.has_path() ||
                                 controller.path_ahead_blocked(pose, [&](const core::Vec2& p) { return maps.blocked(p); });
            if (blocked || t + 1e-9 >= next_replan) {
                next_replan = t + rp.replan_period;
                maps.update_global(scan, sensor, pose, t);
                planner.plan(maps.plan_map(), pose, sc.goal, plan);
                // Standing inside a zone: plan on the map without people to get out.
                if (plan.status != planning::PlanStatus::ok && &maps.plan_map() != &maps.global())
                    planner.plan(maps.global(), pose, sc.goal, plan);
                ++out.replans;
                if (plan.status == planning::PlanStatus::ok) {
                    controller.set_path(plan.path);
                } else {
                    ++out.plan_failures;
                    controller.clear_path();
                }
            }

            bool replan_now = false;
            const core::Twist2 cmd = controller.command(pose, world.robot_velocity(), maps.local(), replan_now);
            if (replan_now) next_replan = t;  // at the next tick
            world.step(cmd);
            hash = (hash ^ world.state_hash()) * 1099511628211ull;
            for (const proxemics::Person& p : people.seen()) {
                std::uint64_t bits[2];
                std::memcpy(bits, p.position.data(), sizeof bits);
                hash = (hash ^ bits[0] ^ (bits[1] << 1)) * 1099511628211ull;
            }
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
        out.dwa_no_trajectory = controller.dwa_no_trajectory();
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
