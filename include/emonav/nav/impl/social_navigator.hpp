// Inline definitions of emonav/nav/social_navigator.hpp, which includes this file at its end: not for direct use.
// emonav::nav::SocialNavigator: one control tick as a pipeline of named stages.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/social_navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/nav/detail/costmap_stage.hpp"
#include "emonav/nav/detail/path_tracker.hpp"
#include "emonav/nav/detail/people_stage.hpp"
#include "emonav/nav/manners.hpp"
#include "emonav/nav/recovery_ladder.hpp"
#include "emonav/nav/safety_check.hpp"
#include "emonav/planning/dijkstra_planner.hpp"
#include "emonav/planning/dwa_planner.hpp"

namespace emonav::nav {

EMONAV_INLINE std::string_view to_string(NavStatus s) {
    switch (s) {
        case NavStatus::idle: return "idle";
        case NavStatus::navigating: return "navigating";
        case NavStatus::waiting: return "waiting";
        case NavStatus::backing_off: return "backing_off";
        case NavStatus::shrinking: return "shrinking";
        case NavStatus::blocked: return "blocked";
        case NavStatus::no_path: return "no_path";
        case NavStatus::sensor_timeout: return "sensor_timeout";
        case NavStatus::goal_reached: return "goal_reached";
    }
    return "idle";
}

namespace detail {

inline constexpr double kTurnInPlace = 0.5;       // [rad/s] the back-off rung's turn when nothing in particular blocks
inline constexpr double kBackoffInfluence = 2.5;  // [m] people within this push the back-off
inline constexpr double kBackoffLookahead = 1.0;  // [s] ... from where they will be this much later
inline constexpr double kNearBlocker = 0.5;  // [m] a person blocking the plan stops the robot within this of their zone
inline constexpr double kSpeedLimitLookahead = 0.5;  // [m] the slow-down applies along the path this far ahead
inline constexpr double kMinReplanInterval = 0.2;    // [s] between early replans (a blocked path, no local trajectory)
inline constexpr double kEscapeRadius = 0.5;  // [m] a plan may start this far from a robot standing on a blocked cell

// The params as the navigator uses them: the footprint copied into the nested structs, the DWA's goal
// tolerance inside the navigator's.
EMONAV_INLINE NavigatorParams normalised(NavigatorParams p) {
    p.validate();
    p.dwa.footprint = p.footprint.padded(p.footprint_padding);
    p.proxemics.robot_radius = p.footprint.circumscribed_radius();
    p.dwa.xy_goal_tolerance = std::min(p.dwa.xy_goal_tolerance, 0.5 * p.goal_tolerance);
    return p;
}

EMONAV_INLINE SafetyLimits safety_limits(const NavigatorParams& p) {
    SafetyLimits l;
    l.acc_x = p.dwa.acc_lim_x;
    l.acc_y = p.dwa.acc_lim_y;
    l.acc_theta = p.dwa.acc_lim_theta;
    l.control_period = p.dwa.control_period;
    l.max_speed = p.dwa.max_vel_trans;
    l.robot_radius = p.footprint.circumscribed_radius();
    l.person_distance = l.robot_radius + p.proxemics.body_radius + p.safety.person_margin;
    return l;
}

}  // namespace detail

struct SocialNavigator::Impl {
    NavigatorParams params;
    detail::PeopleStage people;
    detail::CostmapStage maps;
    planning::DijkstraPlanner planner;
    planning::DwaPlanner dwa;
    detail::PathTracker tracker;
    RecoveryLadder ladder;
    SafetyCheck safety;

    std::optional<core::Pose2> goal;
    NavigatorOutput out;
    NavigatorStats stats;
    planning::PlanResult plan, free_plan;
    planning::DwaResult dwa_result;
    planning::DwaTrajectory no_trajectory;

    bool started = false;
    double last_time = 0.0;
    double last_scan_time = -std::numeric_limits<double>::infinity();
    double next_local = -std::numeric_limits<double>::infinity();
    double next_replan = -std::numeric_limits<double>::infinity();
    double last_plan = -std::numeric_limits<double>::infinity();
    bool replan_requested = false;
    bool plan_blocked_by_people = false;
    bool no_path = false;
    double stall_distance = std::numeric_limits<double>::infinity();  // [m] the least goal distance since progress
    double stall_since = 0.0;
    std::vector<int> blockers;  // ids of the people who block the way this tick

    Impl(const costmap::Costmap2D& static_map, const NavigatorParams& p, std::optional<perception::RandomForest> forest)
        : params(detail::normalised(p)),
          people(params, std::move(forest)),
          maps(params, static_map),
          planner(params.dijkstra),
          dwa(params.dwa),
          ladder(params.recovery),
          safety(params.safety, detail::safety_limits(params)) {
        safety.set_static_map(&maps.static_map());
        blockers.reserve(64);
        no_trajectory.poses.clear();
        out.plan = &tracker.path();
        out.trajectory = &no_trajectory;
        out.people = &people.people();
        out.predictions = &people.zones();
    }

    // ------------------------------------------------------------------ the tick
    const NavigatorOutput& tick(const NavigatorInput& in) {
        validate(in);
        const double dt = started ? in.time - last_time : 0.0;
        started = true;
        last_time = in.time;
        ++stats.ticks;
        out.replanned = out.safety_cut = false;
        out.speed_limit = std::numeric_limits<double>::infinity();
        out.trajectory = &no_trajectory;

        perceive(in);
        update_local_costmap(in);
        core::Twist2 cmd = decide(in, dt);
        cmd = guard(in, cmd);
        out.cmd = cmd;
        account(dt);
        return out;
    }

    void validate(const NavigatorInput& in) const {
        require(std::isfinite(in.time), "NavigatorInput", "time", in.time, "must be finite");
        require(!started || in.time >= last_time, "NavigatorInput", "time", in.time,
                "is earlier than the last tick's time");
        in.robot_pose.validate("NavigatorInput.robot_pose");
        in.velocity.validate("NavigatorInput.velocity");
        in.sensor_pose.validate("NavigatorInput.sensor_pose");
        if (in.scan) in.scan->validate("NavigatorInput.scan");
        if (in.people)
            for (const proxemics::Person& p : *in.people) p.validate("NavigatorInput.people[i]");
    }

    // Who is around, what they feel, the zones kept and their predicted motion.
    void perceive(const NavigatorInput& in) {
        people.update(in.time, in.scan, in.sensor_pose, in.people);
        if (in.scan) last_scan_time = in.time;
    }

    void update_local_costmap(const NavigatorInput& in) {
        maps.set_people(people.standing(), people.standing_radii(), in.time);
        if (in.time + 1e-9 >= next_local) {
            next_local = in.time + params.local_update_period;
            maps.update_local(in.scan, people.person_beams(), in.sensor_pose, in.robot_pose, in.time);
        }
    }

    // The planner's command, or the recovery ladder's.
    core::Twist2 decide(const NavigatorInput& in, double dt) {
        if (!goal) {
            out.status = NavStatus::idle;
            return brake(in.velocity);
        }
        if ((goal->position - in.robot_pose.position).norm() <= params.goal_tolerance) {
            out.status = NavStatus::goal_reached;
            return brake(in.velocity);
        }
        // A stale scan stops the robot when the people come from it (the detector), and once scans have
        // been given at all: the obstacle layers then rely on them.
        const bool needs_scan = (!in.people && people.has_detector()) || std::isfinite(last_scan_time);
        if (needs_scan && in.time - last_scan_time > params.scan_timeout) {
            out.status = NavStatus::sensor_timeout;
            return brake(in.velocity);
        }
        plan_if_due(in);
        if (no_path) {
            out.status = NavStatus::no_path;
            ladder.update(in.time, false, false, false);
            return brake(in.velocity);
        }
        const core::Twist2 planned = follow_plan(in);
        update_stall(in);
        return climb_ladder(in, planned, dt);
    }

    // ------------------------------------------------------------------ global planning
    void plan_if_due(const NavigatorInput& in) {
        const bool ahead_blocked =
            !tracker.has_path() || tracker.ahead_blocked(in.robot_pose, params.block_check_distance,
                                                         [this](const core::Vec2& p) { return maps.blocked(p); });
        // Early replans (something blocks the path ahead, or the local planner found no way) wait at least
        // kMinReplanInterval; a path known to cross people's zones (plan_blocked_by_people) is not news.
        const bool resting = out.status == NavStatus::blocked || out.status == NavStatus::no_path;
        const bool early = !resting && in.time + 1e-9 >= last_plan + detail::kMinReplanInterval &&
                           ((ahead_blocked && !plan_blocked_by_people) || replan_requested);
        if (!(in.time + 1e-9 >= next_replan || early)) return;
        const bool forced = early || ahead_blocked || plan_blocked_by_people;
        replan_requested = false;
        last_plan = in.time;
        next_replan = in.time + (resting ? params.recovery.blocked_retry_period : params.replan_period);
        const core::Vec2 travel = goal->position - in.robot_pose.position;
        maps.update_global(in.scan, people.person_beams(), in.sensor_pose, in.robot_pose, in.time, people.people(),
                           params.dwa.max_vel_trans, travel);
        plan_from(maps.plan_map(), in.robot_pose, plan);
        ++stats.replans;
        out.replanned = true;
        plan_blocked_by_people = false;
        no_path = false;
        if (plan.status == planning::PlanStatus::ok) {
            if (!keep_current_path(in.robot_pose.position, forced)) tracker.set_path(plan.path, *goal);
        } else {
            ++stats.plan_failures;
            // Without people: is it the people or the map?
            plan_from(maps.global(), in.robot_pose, free_plan);
            if (free_plan.status == planning::PlanStatus::ok) {
                plan_blocked_by_people = true;
                tracker.set_path(free_plan.path, *goal);
            } else {
                no_path = true;
                tracker.clear();
            }
        }
        restore_passed_zones(in.robot_pose.position);
    }

    // A plan from the robot to the goal on `map`. With the robot's centre on a cell the planner may not
    // start from (an obstacle mark or a zone came within the footprint), it plans from the nearest cell it
    // may start from within kEscapeRadius and reaches that cell first, as nav2's planners do with their
    // start tolerance: the local planner drives out (its escape mode), instead of no_path for good.
    void plan_from(const costmap::Costmap2D& map, const core::Pose2& robot, planning::PlanResult& result) {
        planner.plan(map, robot, *goal, result);
        if (result.status != planning::PlanStatus::start_in_obstacle) return;
        const core::Vec2 span(detail::kEscapeRadius, detail::kEscapeRadius);
        const costmap::CellWindow w = map.window_of(robot.position - span, robot.position + span);
        double best = detail::kEscapeRadius;
        std::optional<core::Vec2> exit;
        for (int my = w.min_y; my < w.max_y; ++my)
            for (int mx = w.min_x; mx < w.max_x; ++mx) {
                const std::uint8_t c = map.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my));
                const bool startable =
                    c < costmap::cost::inscribed || (c == costmap::cost::unknown && params.dijkstra.allow_unknown);
                if (!startable) continue;
                const core::Vec2 at = map.map_to_world(mx, my);
                const double d = (at - robot.position).norm();
                if (d < best) {
                    best = d;
                    exit = at;
                }
            }
        if (!exit) return;
        planner.plan(map, core::Pose2(*exit, robot.yaw), *goal, result);
        if (result.status == planning::PlanStatus::ok) {
            result.path.poses.insert(result.path.poses.begin(), robot);
            result.length_m += best;
        }
    }

    // Plan hysteresis: a periodic replan keeps the path being followed while it is traversable on the new
    // plan map and not much dearer than the new plan.
    bool keep_current_path(const core::Vec2& robot, bool forced) const {
        if (forced || !tracker.has_path() || params.plan_hysteresis <= 0.0) return false;
        const double kept = planner.path_cost(maps.plan_map(), robot, tracker.remaining());
        return kept <= (1.0 + params.plan_hysteresis) * plan.path_cost;
    }

    // A shrunk zone is restored once the robot is outside the person's full zone and its path no longer
    // enters it.
    void restore_passed_zones(const core::Vec2& robot) {
        for (std::size_t i = people.shrinks().size(); i-- > 0;) {
            const int id = people.shrinks()[i].id;
            const PlannedPerson* p = people.find(id);
            if (!p) continue;
            const double r = p->planned_radius;
            if ((p->person.position - robot).norm() > r && !tracker.passes_within(p->person.position, r))
                people.restore(id);
        }
    }

    // ------------------------------------------------------------------ local control
    core::Twist2 follow_plan(const NavigatorInput& in) {
        tracker.advance(in.robot_pose);
        if (!tracker.has_path()) {
            out.local_status = planning::DwaStatus::empty_path;
            return brake(in.velocity);
        }
        if (params.local_controller == LocalController::follower)
            return tracker.follow(in.robot_pose, goal->position, params.follower);
        planning::DwaState state{in.robot_pose, in.velocity};
        state.speed_limit_axis = tracker.direction_ahead(in.robot_pose.position, detail::kSpeedLimitLookahead);
        state.speed_limit = speed_limit_near_people(in.robot_pose.position, people.zones(), params.dwa.sim_time,
                                                    params.dwa.max_vel_trans, params.manners, state.speed_limit_axis);
        out.speed_limit = state.speed_limit;
        dwa.compute(state, tracker.remaining(), maps.local(), people.zones(), dwa_result);
        out.local_status = dwa_result.status;
        if (!dwa_result.trajectory.poses.empty()) out.trajectory = &dwa_result.trajectory;
        if (dwa_result.status == planning::DwaStatus::no_valid_trajectory ||
            dwa_result.status == planning::DwaStatus::path_blocked) {
            ++stats.no_trajectory_ticks;
            replan_requested = true;
        }
        return dwa_result.cmd;
    }

    // No progress towards the goal (its distance reduced by stall_progress below the least since the last
    // progress) for stall_time counts as stuck: moving about without getting closer is stuck too.
    void update_stall(const NavigatorInput& in) {
        const double d = (goal->position - in.robot_pose.position).norm();
        if (d < stall_distance - params.recovery.stall_progress) {
            stall_distance = d;
            stall_since = in.time;
        }
    }
    bool stalled(double t) const { return t - stall_since > params.recovery.stall_time; }
    void reset_stall(const NavigatorInput& in) {
        stall_distance = (goal->position - in.robot_pose.position).norm();
        stall_since = in.time;
    }

    // ------------------------------------------------------------------ the recovery ladder
    // The people who block the way this tick: on the path without people, inside their (effective) zone;
    // and the one the local planner found in the way.
    void find_blockers() {
        blockers.clear();
        if (plan_blocked_by_people) {
            for (const PlannedPerson& p : people.people())
                if (!p.walker && tracker.passes_within(p.person.position, p.effective_radius))
                    blockers.push_back(p.person.id);
        }
        const bool dwa_stuck = params.local_controller == LocalController::dwa &&
                               (dwa_result.status == planning::DwaStatus::no_valid_trajectory ||
                                dwa_result.status == planning::DwaStatus::path_blocked);
        if (dwa_stuck && dwa_result.blocking_zone_id >= 0 &&
            std::find(blockers.begin(), blockers.end(), dwa_result.blocking_zone_id) == blockers.end())
            blockers.push_back(dwa_result.blocking_zone_id);
    }

    core::Twist2 climb_ladder(const NavigatorInput& in, const core::Twist2& planned, double /*dt*/) {
        const bool dwa_stuck = params.local_controller == LocalController::dwa &&
                               (dwa_result.status == planning::DwaStatus::no_valid_trajectory ||
                                dwa_result.status == planning::DwaStatus::path_blocked);
        const bool stall = stalled(in.time);
        find_blockers();
        // People who block the plan stop the robot only once it is near them (until then it follows the
        // path without people towards them; a walker may yet step aside).
        bool people_block = false;
        if (plan_blocked_by_people)
            for (int id : blockers)
                if (const PlannedPerson* p = people.find(id);
                    p &&
                    (p->person.position - in.robot_pose.position).norm() - p->effective_radius < detail::kNearBlocker)
                    people_block = true;
        const bool stuck = dwa_stuck || people_block || stall;
        bool can_shrink = false, walkers_block = false;
        for (int id : blockers) {
            const PlannedPerson* p = people.find(id);
            if (!p) continue;
            if (p->walker) walkers_block = true;
            if (people.can_shrink(id)) can_shrink = true;
        }
        const Rung before = ladder.rung();
        const Rung rung = ladder.update(in.time, stuck, can_shrink, walkers_block);
        if (rung == Rung::wait && before != Rung::wait) ++stats.waits;
        if (rung == Rung::back_off && before != Rung::back_off) ++stats.backoffs;
        switch (rung) {
            case Rung::none: out.status = NavStatus::navigating; return planned;
            case Rung::wait: out.status = NavStatus::waiting; return safest(in);
            case Rung::back_off: out.status = NavStatus::backing_off; return back_off(in);
            case Rung::shrink:
                out.status = NavStatus::shrinking;
                if (ladder.shrink_due()) shrink_blockers();
                return planned;
            case Rung::blocked:
                out.status = NavStatus::blocked;
                if (stall && !dwa_stuck && !people_block) reset_stall(in);  // a way forward exists: try it again
                return brake(in.velocity);
        }
        return planned;
    }

    void shrink_blockers() {
        bool any = false;
        for (int id : blockers) {
            if (!people.shrink(id)) continue;
            ++stats.zone_shrink_steps;
            stats.max_zone_shrink_m = std::max(stats.max_zone_shrink_m, people.shrink_of(id));
            any = true;
        }
        if (any) {
            ladder.step_taken();
            next_replan = last_time;  // plan with the smaller zones at the next tick
        }
    }

    // Away from the people around, the blockers weighing most (a repulsion summed over everyone within
    // kBackoffInfluence, each by 1 / distance^2, where they will be in a second), turned into the scan's
    // field of view; turning in place when no one is near.
    core::Twist2 back_off(const NavigatorInput& in) const {
        const core::Vec2 robot = in.robot_pose.position;
        core::Vec2 push = core::Vec2::Zero();
        for (const planning::MovingZone& z : people.zones()) {
            const core::Vec2 d = robot - z.centre_at(detail::kBackoffLookahead);
            const double n = d.norm();
            if (n < 1e-6 || n > detail::kBackoffInfluence) continue;
            const bool blocker = std::find(blockers.begin(), blockers.end(), z.id) != blockers.end();
            push += (blocker ? 2.0 : 1.0) * d / (n * n * n);
        }
        core::Twist2 target;
        if (push.norm() > 1e-9) {
            // Away from them, but not into what the laser cannot see (a 270 degree scanner is blind behind).
            const core::Vec2 away = safety.nearest_visible(in.robot_pose.rotation().inverse() * push.normalized());
            const core::Vec2 body = away * params.recovery.backoff_speed;
            target.vx = std::clamp(body.x(), params.dwa.min_vel_x, params.dwa.max_vel_x);
            target.vy = std::clamp(body.y(), params.dwa.min_vel_y, params.dwa.max_vel_y);
        } else {
            target.wz = detail::kTurnInPlace;
        }
        return accelerate(in.velocity, target);
    }

    // ------------------------------------------------------------------ safety and bookkeeping
    core::Twist2 guard(const NavigatorInput& in, const core::Twist2& cmd) {
        safety.set_obstacles(in.scan, in.sensor_pose, in.robot_pose, maps.global(), &people.person_beams());
        const SafetyVerdict v = safety.filter(in.robot_pose, in.velocity, cmd, people.zones());
        if (v.cut) {
            ++stats.safety_cuts;
            out.safety_cut = true;
        }
        return v.cmd;
    }

    void account(double dt) {
        if (people.any_shrunk()) stats.zone_shrunk_time_s += dt;
        if (out.status == NavStatus::blocked) stats.blocked_time_s += dt;
        if (out.status == NavStatus::no_path) stats.no_path_time_s += dt;
    }

    // Standing still, or stepping out of a walker's way when that keeps more clearance (SafetyCheck).
    core::Twist2 safest(const NavigatorInput& in) {
        safety.set_obstacles(in.scan, in.sensor_pose, in.robot_pose, maps.global(), &people.person_beams());
        return safety.safest(in.robot_pose, in.velocity, people.zones()).cmd;
    }

    // One control period of braking at the acceleration limits.
    core::Twist2 brake(const core::Twist2& v) const { return accelerate(v, core::Twist2{}); }
    core::Twist2 accelerate(const core::Twist2& v, const core::Twist2& target) const {
        const double T = params.dwa.control_period;
        core::Twist2 c;
        c.vx = detail::toward(v.vx, target.vx, params.dwa.acc_lim_x * T);
        c.vy = detail::toward(v.vy, target.vy, params.dwa.acc_lim_y * T);
        c.wz = detail::toward(v.wz, target.wz, params.dwa.acc_lim_theta * T);
        return c;
    }

    void set_goal(const core::Pose2& g) {
        g.validate("SocialNavigator::set_goal: goal");
        goal = g;
        tracker.clear();
        dwa.reset();
        ladder.reset();
        no_path = plan_blocked_by_people = false;
        next_replan = last_plan = -std::numeric_limits<double>::infinity();
        stall_distance = std::numeric_limits<double>::infinity();
        stall_since = last_time;
        out.status = NavStatus::navigating;
    }
};

EMONAV_INLINE SocialNavigator::SocialNavigator(const costmap::Costmap2D& static_map, const NavigatorParams& params,
                                               std::optional<perception::RandomForest> forest)
    : impl_(std::make_unique<Impl>(static_map, params, std::move(forest))) {}
EMONAV_INLINE SocialNavigator::~SocialNavigator() = default;
EMONAV_INLINE SocialNavigator::SocialNavigator(SocialNavigator&&) noexcept = default;
EMONAV_INLINE SocialNavigator& SocialNavigator::operator=(SocialNavigator&&) noexcept = default;

EMONAV_INLINE void SocialNavigator::set_emotion_source(std::unique_ptr<proxemics::EmotionSource> source) {
    impl_->people.set_emotion_source(std::move(source));
}
EMONAV_INLINE void SocialNavigator::set_goal(const core::Pose2& goal) { impl_->set_goal(goal); }
EMONAV_INLINE void SocialNavigator::cancel_goal() {
    impl_->goal.reset();
    impl_->tracker.clear();
    impl_->out.status = NavStatus::idle;
}
EMONAV_INLINE std::optional<core::Pose2> SocialNavigator::goal() const { return impl_->goal; }
EMONAV_INLINE const NavigatorOutput& SocialNavigator::tick(const NavigatorInput& input) { return impl_->tick(input); }
EMONAV_INLINE const NavigatorOutput& SocialNavigator::output() const { return impl_->out; }
EMONAV_INLINE const NavigatorStats& SocialNavigator::stats() const { return impl_->stats; }
EMONAV_INLINE const NavigatorParams& SocialNavigator::params() const { return impl_->params; }
EMONAV_INLINE const costmap::Costmap2D& SocialNavigator::global_costmap() const { return impl_->maps.global(); }
EMONAV_INLINE const costmap::Costmap2D& SocialNavigator::plan_map() const { return impl_->maps.plan_map(); }
EMONAV_INLINE const costmap::Costmap2D& SocialNavigator::local_costmap() const { return impl_->maps.local(); }
EMONAV_INLINE const planning::DwaResult& SocialNavigator::local_result() const { return impl_->dwa_result; }

}  // namespace emonav::nav
