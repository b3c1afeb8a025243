// The closed loop of emonav::sim::Runner: the world supplies the scan, pose, odometry (and people as ground
// truth), nav::SocialNavigator commands Pepper, and the metrics judge on ground truth.
#include "emonav/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "emonav/perception/default_model.hpp"
#include "emonav/planning/dijkstra_planner.hpp"
#include "emonav/sim/memory_estimate.hpp"
#include "emonav/sim/world.hpp"
#include "truth_people.hpp"

namespace emonav::sim {

namespace {

constexpr double kStuckWindow = 10.0;   // [s] an episode that ends at the time limit is stuck when the robot
constexpr double kStuckDistance = 0.5;  // [m] moved less than this in the last kStuckWindow seconds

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

// The TRUE zones the metrics judge against: the policy's radius for each person's true emotion and age.
proxemics::ProxemicsPolicy truth_policy(const RunnerParams& rp, const Scenario& sc) {
    proxemics::ProxemicsParams p = rp.navigator.proxemics;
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

// Whether the goal can be reached on the static map alone (inflated as the navigator inflates it).
bool feasible_without_people(const costmap::Costmap2D& static_map, const nav::NavigatorParams& np, const Scenario& sc) {
    costmap::NavigationCostmap global = costmap::make_global_costmap(static_map, nav::global_costmap_params(np));
    global.update(sc.robot_start, 0.0);
    planning::DijkstraPlanner planner(np.dijkstra);
    return planner.plan(global.costmap(), sc.robot_start, sc.goal).status == planning::PlanStatus::ok;
}

// Why an episode that hit the time limit did not arrive.
EpisodeEnd time_limit_reason(const RunResult& r, nav::NavStatus last) {
    if (!r.feasible_without_people) return EpisodeEnd::infeasible;
    if (last == nav::NavStatus::blocked || last == nav::NavStatus::no_path) return EpisodeEnd::blocked;
    const TickSample& end = r.ticks.back();
    for (auto it = r.ticks.rbegin(); it != r.ticks.rend() && end.t - it->t <= kStuckWindow; ++it)
        if ((it->robot.position - end.robot.position).norm() > kStuckDistance) return EpisodeEnd::slow;
    return end.t >= kStuckWindow ? EpisodeEnd::stuck : EpisodeEnd::slow;
}

bool same_poses(const planning::Path& a, const planning::Path& b) {
    return a.size() == b.size() &&
           std::equal(a.poses.begin(), a.poses.end(), b.poses.begin(), [](const core::Pose2& p, const core::Pose2& q) {
               return p.position == q.position && p.yaw == q.yaw;
           });
}

// The index in out.plans of `plan` (as its vertices), appended unless it is the last one stored.
std::size_t record_plan(const planning::Path& plan, RunResult& out) {
    planning::Path vertices = plan_vertices(plan);
    if (out.plans.empty() || !same_poses(out.plans.back(), vertices)) out.plans.push_back(std::move(vertices));
    return out.plans.size() - 1;
}

// Appends this tick's navigator diagnostics to the run's logs.
void record_diagnostics(const nav::NavigatorOutput& o, RunResult& out) {
    NavTickLog log;
    log.status = o.status;
    log.local_status = o.local_status;
    log.safety_cut = o.safety_cut;
    log.speed_limit = o.speed_limit;
    // Only a replan changes the plan; the first tick stores whatever is held (possibly none).
    log.plan = o.replanned || out.plans.empty() ? record_plan(*o.plan, out) : out.plans.size() - 1;
    log.trajectory_begin = out.trajectory_poses.size();
    out.trajectory_poses.insert(out.trajectory_poses.end(), o.trajectory->poses.begin(), o.trajectory->poses.end());
    log.trajectory_end = out.trajectory_poses.size();
    log.zones_begin = out.zone_log.size();
    out.zone_log.insert(out.zone_log.end(), o.predictions->begin(), o.predictions->end());
    log.zones_end = out.zone_log.size();
    out.nav_log.push_back(log);
}

// Whether `p` lies on the segment a-b (within kOnSegment).
bool on_segment(const core::Vec2& p, const core::Vec2& a, const core::Vec2& b) {
    constexpr double kOnSegment = 1e-6;  // [m]
    const core::Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + ab * u - p).norm() <= kOnSegment;
}

}  // namespace

planning::Path plan_vertices(const planning::Path& path) {
    constexpr double kSameHeading = 1e-6;  // [rad]
    planning::Path out;
    const std::vector<core::Pose2>& p = path.poses;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool interior = i > 0 && i + 1 < p.size();
        if (interior && on_segment(p[i].position, out.poses.back().position, p[i + 1].position) &&
            std::abs(core::normalize_angle(p[i].yaw - out.poses.back().yaw)) <= kSameHeading)
            continue;
        out.poses.push_back(p[i]);
    }
    return out;
}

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
        require_memory_within_limit(sc, rp);  // before any grid is built
        const bool detector = rp.people_source == PeopleSource::detector;
        if (detector && !forest) {
            const std::string where = sc.source.empty() ? sc.name : sc.source;
            throw Error(where + ": overrides: runner.people_source detector needs a Runner built with a forest");
        }
        const nav::NavigatorParams np = navigator_params(rp, sc);
        const proxemics::ProxemicsPolicy true_policy = truth_policy(rp, sc);

        World world(sc);
        RunResult out;
        describe_world(sc, world, true_policy, out);
        out.local_horizon_s = np.dwa.sim_time;
        out.static_map = world.static_map();
        out.feasible_without_people = feasible_without_people(out.static_map, np, sc);

        nav::SocialNavigator navigator(out.static_map, np,
                                       detector ? forest : std::optional<perception::RandomForest>());
        auto annotator = std::make_unique<detail::TruthAnnotator>(world, rp.emotion_accuracy, sc.seed);
        navigator.set_emotion_source(std::move(annotator));
        navigator.set_goal(sc.goal);
        detail::GroundTruthPeople truth_people(rp.truth_position_std, sc);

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
        long last_progress = -1;
        std::uint64_t hash = 1469598103934665603ull;
        nav::NavStatus last_status = nav::NavStatus::idle;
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

            // One tick of the navigator on what the robot senses.
            world.laser_scan(scan);
            nav::NavigatorInput in;
            in.time = t;
            in.robot_pose = pose;
            in.velocity = world.robot_velocity();
            in.scan = &scan;
            in.sensor_pose = pose.compose(sc.laser.mount);
            if (!detector) in.people = &truth_people.update(world, in.sensor_pose);
            const nav::NavigatorOutput& o = navigator.tick(in);
            last_status = o.status;

            // The zone the robot kept from each true person this tick (0: not perceived).
            std::fill(planned.begin(), planned.end(), 0.0);
            for (const nav::PlannedPerson& p : *o.people)
                if (const int i = detail::match_truth(world, p.person); i >= 0)
                    planned[static_cast<std::size_t>(i)] = p.effective_radius;
            out.planned_radius_log.insert(out.planned_radius_log.end(), planned.begin(), planned.end());
            if (rp.record_diagnostics) record_diagnostics(o, out);

            world.step(o.cmd);
            hash = (hash ^ world.state_hash()) * 1099511628211ull;
            for (const nav::PlannedPerson& p : *o.people) {
                std::uint64_t bits[2];
                std::memcpy(bits, p.person.position.data(), sizeof bits);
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
        out.contacts = world.contacts();
        out.contact_events = world.contact_events();
        out.navigator = navigator.stats();
        out.replans = static_cast<int>(out.navigator.replans);
        out.plan_failures = static_cast<int>(out.navigator.plan_failures);
        out.dwa_no_trajectory = static_cast<int>(out.navigator.no_trajectory_ticks);
        out.end = out.reached_goal ? EpisodeEnd::goal : time_limit_reason(out, last_status);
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
