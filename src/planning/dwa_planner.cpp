#include "emonav/planning/dwa_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"

namespace emonav::planning {
namespace {

constexpr double kEps = 1e-9;

double move_toward(double value, double target, double step) {
    if (std::abs(target - value) <= step) return target;
    return value + (target > value ? step : -step);
}

int sign_of(double v) { return v > 1e-6 ? 1 : (v < -1e-6 ? -1 : 0); }

// The distance from zero to the closest value of [lo, hi].
double closest_to_zero(double lo, double hi) {
    if (lo <= 0.0 && hi >= 0.0) return 0.0;
    return std::min(std::abs(lo), std::abs(hi));
}

// The window [lo, hi] of one axis: current +- acc * period, clipped to [vmin, vmax]. When the current
// velocity lies outside the limits the velocity limits win: the window collapses onto the nearest limit.
void axis_window(double current, double acc, double period, double vmin, double vmax, double& lo, double& hi) {
    lo = std::max(vmin, current - acc * period);
    hi = std::min(vmax, current + acc * period);
    if (lo > hi) lo = hi = std::clamp(current, vmin, vmax);
}

costmap::CellWindow square_window(const costmap::Costmap2D& map, const costmap::Cell& centre, int half) {
    const int cx = static_cast<int>(centre.x), cy = static_cast<int>(centre.y);
    return map.clip({cx - half, cy - half, cx + half + 1, cy + half + 1});
}

double field_metres(std::int32_t units, double resolution) {
    return static_cast<double>(units) * resolution / detail::ChamferField::kUnitsPerCell;
}

}  // namespace

std::string_view to_string(DwaStatus status) {
    switch (status) {
        case DwaStatus::ok: return "ok";
        case DwaStatus::escaping: return "escaping";
        case DwaStatus::yielding: return "yielding";
        case DwaStatus::rotating_to_goal: return "rotating_to_goal";
        case DwaStatus::goal_reached: return "goal_reached";
        case DwaStatus::no_valid_trajectory: return "no_valid_trajectory";
        case DwaStatus::path_blocked: return "path_blocked";
        case DwaStatus::off_map: return "off_map";
        case DwaStatus::empty_path: return "empty_path";
    }
    return "unknown";
}

std::string_view to_string(DwaRejection rejection) {
    switch (rejection) {
        case DwaRejection::none: return "none";
        case DwaRejection::off_map: return "off_map";
        case DwaRejection::collision: return "collision";
        case DwaRejection::inscribed: return "inscribed";
        case DwaRejection::unreachable: return "unreachable";
        case DwaRejection::escape_failed: return "escape_failed";
        case DwaRejection::person: return "person";
    }
    return "unknown";
}

std::size_t dwa_velocity_samples(double lo, double hi, int n, double* out) {
    if (lo >= hi) {
        out[0] = lo;
        return 1;
    }
    const int count = std::max(2, n);
    const double step = (hi - lo) / static_cast<double>(count - 1);
    std::size_t k = 0;
    bool zero_done = !(lo < 0.0 && hi > 0.0);
    for (int i = 0; i < count; ++i) {
        const double v = i == count - 1 ? hi : lo + step * static_cast<double>(i);
        if (!zero_done && v >= 0.0) {
            if (v > 0.0) out[k++] = 0.0;
            zero_done = true;
        }
        out[k++] = std::abs(v) < 1e-12 ? 0.0 : v;
    }
    return k;
}

DwaPlanner::DwaPlanner() : DwaPlanner(DwaParams{}) {}

DwaPlanner::DwaPlanner(const DwaParams& params) : params_(params) {
    params_.validate();
    prepare_buffers();
}

void DwaPlanner::set_params(const DwaParams& params) {
    params.validate();
    params_ = params;
    prepare_buffers();
    reserved_resolution_ = 0.0;  // re-reserve the grids for the new parameters
    reset();
}

void DwaPlanner::reset() {
    for (int a = 0; a < 3; ++a) last_sign_[a] = lock_[a] = 0;
    xy_latched_ = false;
}

void DwaPlanner::prepare_buffers() {
    vx_values_.assign(static_cast<std::size_t>(params_.vx_samples) + 2, 0.0);
    vy_values_.assign(static_cast<std::size_t>(params_.vy_samples) + 2, 0.0);
    wz_values_.assign(static_cast<std::size_t>(params_.vth_samples) + 2, 0.0);
    const std::size_t max_samples = vx_values_.size() * vy_values_.size() * wz_values_.size();
    samples_.clear();
    samples_.reserve(max_samples);
    heap_.clear();
    heap_.reserve(max_samples);
    steps_ = std::max(1, static_cast<int>(std::ceil(params_.sim_time / params_.sim_granularity - 1e-9)));
    dt_ = params_.sim_time / steps_;
    own_result_.trajectory.poses.reserve(static_cast<std::size_t>(steps_) + 1);
    zones_.reserve(32);
    traj_x_.assign(static_cast<std::size_t>(steps_) + 1, 0.0);
    traj_y_.assign(static_cast<std::size_t>(steps_) + 1, 0.0);
    traj_yaw_.assign(static_cast<std::size_t>(steps_) + 1, 0.0);
}

void DwaPlanner::reserve_for(const costmap::Costmap2D& local) {
    // Upper bounds of the windows for this resolution, so that the grids never grow mid-run.
    const double res = local.resolution();
    const double top_speed =
        std::max(params_.max_vel_trans, std::hypot(std::max(params_.max_vel_x, -params_.min_vel_x),
                                                    std::max(params_.max_vel_y, -params_.min_vel_y)));
    const double reach = top_speed * params_.sim_time;
    const std::size_t half = static_cast<std::size_t>(
        std::max(std::ceil(params_.field_radius / res), std::ceil((reach + params_.forward_point_distance) / res) + 2));
    const std::size_t side = std::min<std::size_t>(5 * half + 1, std::max(local.size_x(), local.size_y()));
    const std::size_t cells = std::min(side * side, local.cell_count());
    path_field_.reserve(cells);
    goal_field_.reserve(cells);
    front_field_.reserve(cells);
    escape_field_.reserve(cells);
    const std::size_t clearance_side = std::min<std::size_t>(
        2 * static_cast<std::size_t>(std::ceil((reach + params_.footprint.circumscribed_radius()) / res) + 2) + 1,
        std::max(local.size_x(), local.size_y()));
    clearance_.reserve(std::min(clearance_side * clearance_side, local.cell_count()), clearance_side);
    reserved_resolution_ = res;
    reserved_cells_ = local.cell_count();
}

const DwaResult& DwaPlanner::compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local) {
    compute(state, global_path, local, own_result_);
    return own_result_;
}

void DwaPlanner::brake(const DwaState& state, DwaStatus status, DwaResult& out) const {
    const double T = params_.control_period;
    const core::Twist2& v = state.velocity;
    out.status = status;
    out.cmd.vx = std::clamp(move_toward(v.vx, 0.0, params_.acc_lim_x * T), params_.min_vel_x, params_.max_vel_x);
    out.cmd.vy = std::clamp(move_toward(v.vy, 0.0, params_.acc_lim_y * T), params_.min_vel_y, params_.max_vel_y);
    out.cmd.wz = std::clamp(move_toward(v.wz, 0.0, params_.acc_lim_theta * T), -params_.max_vel_theta,
                            params_.max_vel_theta);
    // Keep the planar speed cap (the braked vector only shrinks, so this is a no-op unless the robot
    // was already above the cap).
    const double speed = out.cmd.speed();
    if (speed > params_.max_vel_trans) {
        out.cmd.vx *= params_.max_vel_trans / speed;
        out.cmd.vy *= params_.max_vel_trans / speed;
    }
}

bool DwaPlanner::footprint_collides(const costmap::Costmap2D& local, const core::Pose2& pose, float d2) const {
    if (d2 <= inscribed_d2_) return true;
    const core::Footprint& fp = params_.footprint;
    if (fp.shape() == core::Footprint::Shape::circle || d2 > circumscribed_d2_) return false;
    // Between the inscribed and circumscribed circles: test the obstacle cells under the polygon.
    const double r = fp.circumscribed_radius();
    const costmap::CellWindow box = local.window_of(pose.position - core::Vec2(r, r), pose.position + core::Vec2(r, r));
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (int my = box.min_y; my < box.max_y; ++my) {
        for (int mx = box.min_x; mx < box.max_x; ++mx) {
            const std::uint8_t v = local.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my));
            if (v != costmap::cost::lethal && !(params_.unknown_is_obstacle && v == costmap::cost::unknown)) continue;
            const core::Vec2 d = local.map_to_world(mx, my) - pose.position;
            if (fp.contains(core::Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y()))) return true;
        }
    }
    return false;
}

bool DwaPlanner::pose_bad(const costmap::Costmap2D& local, const core::Pose2& pose, bool& off_map, bool& collision,
                          float& clearance_d2, std::uint8_t& centre_cost) const {
    costmap::Cell cell;
    off_map = !local.world_to_map(pose.position, cell);
    collision = false;
    if (off_map) return true;
    centre_cost = local.cost(cell.x, cell.y);
    clearance_d2 = clearance_.at(static_cast<int>(cell.x), static_cast<int>(cell.y));
    collision = footprint_collides(local, pose, clearance_d2);
    return collision || centre_cost >= costmap::cost::inscribed;
}

DwaPlanner::PoseCheck DwaPlanner::check_pose(const costmap::Costmap2D& local, double x, double y, double yaw) const {
    PoseCheck c;
    // world_to_map, inlined: the same floor((w - origin) / resolution) cell.
    const double fx = std::floor((x - local.origin().x()) / local.resolution());
    const double fy = std::floor((y - local.origin().y()) / local.resolution());
    if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(local.size_x()) && fy < static_cast<double>(local.size_y()))) {
        c.off_map = true;
        return c;
    }
    c.mx = static_cast<int>(fx);
    c.my = static_cast<int>(fy);
    c.cost = local.data()[static_cast<std::size_t>(c.my) * local.size_x() + static_cast<std::size_t>(c.mx)];
    c.d2 = clearance_.at(c.mx, c.my);
    c.collision = c.d2 <= inscribed_d2_ ||
                  (c.d2 <= circumscribed_d2_ && footprint_collides(local, core::Pose2(x, y, yaw), c.d2));
    return c;
}

DwaPlanner::Rollout DwaPlanner::rollout(const core::Pose2& start, const core::Twist2& twist,
                                        const costmap::Costmap2D& local) {
    // One step of the constant twist in the body frame (core::integrate, exact arc), composed steps_
    // times; the heading turns by a precomputed rotation instead of a sin/cos per step.
    const core::Pose2 delta = core::integrate(core::Pose2(), twist, dt_);
    const double cd = std::cos(delta.yaw), sd = std::sin(delta.yaw);
    double x = start.x(), y = start.y(), yaw = start.yaw;
    double c = std::cos(yaw), s = std::sin(yaw);
    for (int k = 0; k <= steps_; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        traj_x_[i] = x;
        traj_y_[i] = y;
        traj_yaw_[i] = yaw;
        x += c * delta.x() - s * delta.y();
        y += s * delta.x() + c * delta.y();
        const double c2 = c * cd - s * sd;
        s = s * cd + c * sd;
        c = c2;
        yaw += delta.yaw;
    }
    Rollout r;
    if (escape_mode_) check_grid_escaping(local, r);
    else check_grid(local, r);
    if (r.rejection == DwaRejection::none && !zones_.empty()) check_people(r);
    return r;
}

void DwaPlanner::check_grid(const costmap::Costmap2D& local, Rollout& r) const {
    // Admissibility and the highest cost do not depend on the order: check from the end, where an
    // obstacle ahead is met first, so that rejected samples cost a few poses only.
    for (int k = steps_; k >= 0; --k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const PoseCheck p = check_pose(local, traj_x_[i], traj_y_[i], traj_yaw_[i]);
        if (p.off_map || p.collision || p.cost >= costmap::cost::inscribed) {
            r.rejection = p.off_map ? DwaRejection::off_map
                                    : (p.collision ? DwaRejection::collision : DwaRejection::inscribed);
            return;
        }
        r.max_cost = std::max(r.max_cost, static_cast<double>(p.cost));
    }
}

void DwaPlanner::check_grid_escaping(const costmap::Costmap2D& local, Rollout& r) const {
    // Escape mode, in time order: leave the zone and stay out, never heading deeper in.
    bool exited = false;
    float previous_d2 = 0.0f;
    std::int32_t start_depth = 0, previous_depth = 0, least_depth = 0;
    for (int k = 0; k <= steps_; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const PoseCheck p = check_pose(local, traj_x_[i], traj_y_[i], traj_yaw_[i]);
        if (p.off_map) {
            r.rejection = DwaRejection::off_map;
            return;
        }
        const bool bad = p.collision || p.cost >= costmap::cost::inscribed;
        if (exited) {
            if (bad) {
                r.rejection = DwaRejection::escape_failed;
                return;
            }
            r.max_cost = std::max(r.max_cost, static_cast<double>(p.cost));
        } else if (!bad) {
            exited = true;
            r.escape_time = k * dt_;
            r.max_cost = static_cast<double>(p.cost);
        } else {
            if (p.collision && k > 0 && p.d2 < previous_d2) {
                r.rejection = DwaRejection::collision;  // moving deeper into an obstacle while escaping
                return;
            }
            const std::int32_t depth = escape_field_.at(p.mx, p.my);
            // Heading deeper in fails; one cell of slack absorbs the chamfer metric's anisotropy along
            // a straight line through the grid.
            if (k == 0) start_depth = least_depth = depth;
            if (depth == detail::ChamferField::kUnreachable || depth > least_depth + detail::ChamferField::kUnitsPerCell) {
                r.rejection = DwaRejection::escape_failed;
                return;
            }
            least_depth = std::min(least_depth, depth);
            previous_depth = depth;
        }
        previous_d2 = p.d2;
    }
    if (!exited) {
        // Still inside at the horizon: admissible when it got closer to the way out; the time to leave is
        // the horizon plus the remaining distance at the top speed (a lower bound).
        if (previous_depth >= start_depth) {
            r.rejection = DwaRejection::escape_failed;
            return;
        }
        r.escape_time = params_.sim_time + field_metres(previous_depth, local.resolution()) / params_.max_vel_trans;
    }
}

void DwaPlanner::check_people(Rollout& r) const {
    // In time order, every zone at the time of each pose.
    const double inv2s2 = 1.0 / (2.0 * params_.people_cost_distance * params_.people_cost_distance);
    double least_gap = std::numeric_limits<double>::infinity();
    const core::Vec2 start(traj_x_[0], traj_y_[0]);
    for (int k = 0; k <= steps_; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const double t = k * dt_;
        const core::Vec2 p(traj_x_[i], traj_y_[i]);
        for (std::size_t z = 0; z < zones_.size(); ++z) {
            const MovingZone& zone = *zones_[z].zone;
            const double d = zone.spine_distance(p, t);
            const double gap = d - zone.radius_at(t);
            if (zones_[z].inside || (soft_walkers_ && zone.velocity.squaredNorm() > 0.0)) {
                // Inside from the start (or yielding to a walker): never within the contact radius of the
                // person's centre, and the depth inside the zone is scored. Inside from the start, also never
                // deeper than standing at the start would be at the same time: the person may come closer,
                // the robot may not move towards them (a robot too fast to keep to that brakes instead).
                if ((p - zone.centre_at(t)).norm() < zone.contact_radius) {
                    r.rejection = DwaRejection::person;
                    r.zone = z;
                    return;
                }
                if (zones_[z].inside && gap < 0.0 && d < zone.spine_distance(start, t) - params_.zone_tolerance) {
                    r.rejection = DwaRejection::person;
                    r.zone = z;
                    return;
                }
                if (gap < 0.0) r.people_intrusion -= gap * dt_;
            } else {
                if (gap < -params_.zone_tolerance) {
                    r.rejection = DwaRejection::person;
                    r.zone = z;
                    return;
                }
                least_gap = std::min(least_gap, gap);
            }
        }
    }
    if (std::isfinite(least_gap)) {
        const double g = std::max(0.0, least_gap);
        r.people = std::exp(-g * g * inv2s2);
    }
}

void DwaPlanner::fill_trajectory(const core::Pose2& start, const core::Twist2& twist, DwaTrajectory& out) const {
    out.twist = twist;
    out.dt = dt_;
    out.poses.clear();
    const core::Pose2 delta = core::integrate(core::Pose2(), twist, dt_);
    core::Pose2 pose = start;
    for (int k = 0; k <= steps_; ++k) {
        out.poses.push_back(pose);
        pose = pose.compose(delta);
    }
}

void DwaPlanner::update_oscillation(const core::Pose2& pose, const core::Twist2& cmd) {
    if (lock_[0] != 0 || lock_[1] != 0 || lock_[2] != 0) {
        if ((pose.position - lock_pose_.position).norm() > params_.oscillation_reset_dist ||
            std::abs(core::angle_diff(pose.yaw, lock_pose_.yaw)) > params_.oscillation_reset_angle) {
            lock_[0] = lock_[1] = lock_[2] = 0;
        }
    }
    const double values[3] = {cmd.vx, cmd.vy, cmd.wz};
    const bool slow_x = std::abs(cmd.vx) <= params_.oscillation_x_only_threshold;
    for (int a = 0; a < 3; ++a) {
        const int s = sign_of(values[a]);
        if (s == 0) continue;
        if (last_sign_[a] != 0 && s != last_sign_[a] && (a == 0 || slow_x)) {
            lock_[a] = s;
            lock_pose_ = pose;
        }
        last_sign_[a] = s;
    }
}

bool DwaPlanner::goal_mode(const DwaState& state, const core::Pose2& goal, const costmap::Costmap2D& local,
                           DwaResult& out) {
    const double T = params_.control_period;
    const core::Twist2& v = state.velocity;
    const double err = core::angle_diff(goal.yaw, state.pose.yaw);
    core::Twist2 cmd;
    cmd.vx = std::clamp(move_toward(v.vx, 0.0, params_.acc_lim_x * T), params_.min_vel_x, params_.max_vel_x);
    cmd.vy = std::clamp(move_toward(v.vy, 0.0, params_.acc_lim_y * T), params_.min_vel_y, params_.max_vel_y);
    double target = 0.0;
    if (std::abs(err) > params_.yaw_goal_tolerance) {
        // The fastest turn that can still stop on the goal heading, and no overshoot within one period.
        const double mag = std::min({params_.max_vel_theta, std::sqrt(2.0 * params_.acc_lim_theta * std::abs(err)),
                                     std::abs(err) / T});
        target = err > 0.0 ? mag : -mag;
    }
    cmd.wz = std::clamp(move_toward(v.wz, target, params_.acc_lim_theta * T), -params_.max_vel_theta,
                        params_.max_vel_theta);
    const double speed = cmd.speed();
    if (speed > params_.max_vel_trans) {
        cmd.vx *= params_.max_vel_trans / speed;
        cmd.vy *= params_.max_vel_trans / speed;
    }
    // The turn to the goal heading must not swing the footprint into an obstacle (a circle cannot):
    // sweep the remaining turn in 0.05 rad steps, plus the pose one period ahead.
    bool off = false, collision_now = false, collision = false;
    float d2 = 0.0f;
    std::uint8_t cost = 0;
    pose_bad(local, state.pose, off, collision_now, d2, cost);
    if (!collision_now) {
        const core::Pose2 next = core::integrate(state.pose, cmd, T);
        pose_bad(local, next, off, collision, d2, cost);
        if (params_.footprint.shape() == core::Footprint::Shape::polygon && !collision && !off) {
            const int steps = static_cast<int>(std::ceil(std::abs(err) / 0.05));
            for (int k = 1; k <= steps && !collision; ++k) {
                const core::Pose2 turned(next.position, state.pose.yaw + err * static_cast<double>(k) / steps);
                bool o = false;
                pose_bad(local, turned, o, collision, d2, cost);
            }
        }
        if (off || collision) {
            brake(state, DwaStatus::no_valid_trajectory, out);
            return true;
        }
    }
    out.cmd = cmd;
    const bool stopped = cmd.vx == 0.0 && cmd.vy == 0.0 && cmd.wz == 0.0;
    out.status = (std::abs(err) <= params_.yaw_goal_tolerance && stopped) ? DwaStatus::goal_reached
                                                                          : DwaStatus::rotating_to_goal;
    return true;
}

void DwaPlanner::compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                         DwaResult& out) {
    compute(state, global_path, local, no_zones_, out);
}

void DwaPlanner::compute(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                         const std::vector<MovingZone>& zones, DwaResult& out) {
    validate_inputs(state, global_path, local, zones);  // nothing is changed before this
    begin_result(state, out);
    if (global_path.empty()) {
        brake(state, DwaStatus::empty_path, out);
        return;
    }
    costmap::Cell robot_cell;
    if (!local.world_to_map(state.pose.position, robot_cell)) {
        brake(state, DwaStatus::off_map, out);
        return;
    }
    const double res = local.resolution();
    const core::Footprint& fp = params_.footprint;
    if (res != reserved_resolution_ || local.cell_count() != reserved_cells_) reserve_for(local);
    inscribed_d2_ = static_cast<float>(std::pow(fp.inscribed_radius() / res + 1e-9, 2));
    circumscribed_d2_ = static_cast<float>(std::pow(fp.circumscribed_radius() / res + 1e-9, 2));

    const core::Pose2& goal = global_path.poses.back();
    if (latch_goal(state.pose.position, goal)) {
        out.local_goal = out.carrot = goal.position;
        // Clearance around the robot for the in-place turn (one period of braking motion at most).
        const int half = static_cast<int>(std::ceil((fp.circumscribed_radius() +
                                                     state.velocity.speed() * params_.control_period) / res)) + 2;
        clearance_.compute(local, square_window(local, robot_cell, half), params_.unknown_is_obstacle);
        goal_mode(state, goal, local, out);
        return;
    }
    const double goal_dist = (goal.position - state.pose.position).norm();
    const double fastest = sample_window(state, goal_dist, out);
    if (samples_.empty()) {
        brake(state, DwaStatus::no_valid_trajectory, out);
        return;
    }
    if (!prepare_fields(state, robot_cell, fastest, global_path, local, out)) {
        brake(state, DwaStatus::path_blocked, out);
        return;
    }
    select_zones(state, zones, fastest);
    out.zones_considered = zones_.size();
    score_end_points(state, goal_dist, local, out);
    soft_walkers_ = false;
    fill_heap();
    std::int64_t best = select_by_rollout(state, local, out);
    const bool walkers = std::any_of(zones_.begin(), zones_.end(), [](const ActiveZone& z) {
        return z.zone->velocity.squaredNorm() > 0.0;
    });
    if (best < 0 && out.person_rejections > 0 && walkers) {
        // Caught by a walker: the least intrusive way out of their path.
        soft_walkers_ = true;
        fill_heap();
        best = select_by_rollout(state, local, out);
    }
    if (best < 0) {
        brake(state, DwaStatus::no_valid_trajectory, out);
        return;
    }
    finish(state, static_cast<std::size_t>(best), samples_[static_cast<std::size_t>(best)].scores.total, out);
}

void DwaPlanner::validate_inputs(const DwaState& state, const Path& global_path, const costmap::Costmap2D& local,
                                 const std::vector<MovingZone>& zones) const {
    state.pose.validate("DwaState.pose");
    state.velocity.validate("DwaState.velocity");
    require(!(state.speed_limit <= 0.0) && !std::isnan(state.speed_limit), "DwaState", "speed_limit",
            state.speed_limit, "must be > 0 (infinity: no limit)");
    require(state.speed_limit_axis.allFinite(), "DwaState", "speed_limit_axis", state.speed_limit_axis.transpose(),
            "must be finite");
    for (std::size_t i = 0; i < global_path.poses.size(); ++i) {
        if (!global_path.poses[i].is_finite())
            throw field_error("Path", "poses[" + std::to_string(i) + "]",
                              global_path.poses[i].position.transpose(), "must be finite (x, y and yaw)");
    }
    for (const MovingZone& z : zones) z.validate("DwaPlanner::compute: zone");
    require(local.cell_count() > 0, "DwaPlanner::compute", "local.cell_count()", local.cell_count(),
            "the local costmap is empty");
}

void DwaPlanner::begin_result(const DwaState& state, DwaResult& out) {
    out.trajectory.poses.clear();
    out.chosen = DwaCandidate{};
    out.best_rejected = DwaCandidate{};
    out.samples = out.rolled_out = out.rejected = out.person_rejections = out.zones_considered = 0;
    out.blocking_zone_id = -1;
    out.window = {};
    out.closest_path_index = 0;
    out.local_goal = out.carrot = state.pose.position;
}

bool DwaPlanner::latch_goal(const core::Vec2& robot, const core::Pose2& goal) {
    // ROS latch_xy_goal_tolerance: once inside the xy tolerance, stay in goal mode (until the goal moves).
    if (xy_latched_ && (goal.position - latched_goal_).norm() > params_.xy_goal_tolerance) xy_latched_ = false;
    if ((goal.position - robot).norm() <= params_.xy_goal_tolerance) {
        xy_latched_ = true;
        latched_goal_ = goal.position;
    }
    return xy_latched_;
}

double DwaPlanner::sample_window(const DwaState& state, double goal_dist, DwaResult& out) {
    const double T = params_.control_period;
    const core::Twist2& v = state.velocity;
    double lo_x, hi_x, lo_y, hi_y, lo_w, hi_w;
    axis_window(v.vx, params_.acc_lim_x, T, params_.min_vel_x, params_.max_vel_x, lo_x, hi_x);
    axis_window(v.vy, params_.acc_lim_y, T, params_.min_vel_y, params_.max_vel_y, lo_y, hi_y);
    axis_window(v.wz, params_.acc_lim_theta, T, -params_.max_vel_theta, params_.max_vel_theta, lo_w, hi_w);
    const double slowest = std::hypot(closest_to_zero(lo_x, hi_x), closest_to_zero(lo_y, hi_y));
    const bool along_axis = state.speed_limit_axis.squaredNorm() > 0.0;
    double cap = along_axis ? params_.max_vel_trans : std::min(params_.max_vel_trans, state.speed_limit);
    if (params_.slow_down_near_goal)
        cap = std::min(cap, std::sqrt(2.0 * std::min(params_.acc_lim_x, params_.acc_lim_y) * goal_dist));
    // Never cap below the slowest planar speed the window can reach (the window would be empty).
    cap = std::max(cap, slowest) + kEps;
    // The cap along an axis, in the body frame: |v . axis| <= axis_cap.
    const core::Vec2 axis = along_axis ? core::Vec2(state.pose.rotation().inverse() * state.speed_limit_axis.normalized())
                                       : core::Vec2::Zero();
    double axis_cap = 0.0;
    if (along_axis) {
        // The least |v . axis| over the window's box: 0 when the box straddles the line v . axis = 0, else
        // at a corner. The cap never goes below it.
        const double corners[4] = {lo_x * axis.x() + lo_y * axis.y(), lo_x * axis.x() + hi_y * axis.y(),
                                   hi_x * axis.x() + lo_y * axis.y(), hi_x * axis.x() + hi_y * axis.y()};
        const double lo = *std::min_element(corners, corners + 4), hi = *std::max_element(corners, corners + 4);
        const double least = (lo <= 0.0 && hi >= 0.0) ? 0.0 : std::min(std::abs(lo), std::abs(hi));
        axis_cap = std::max(state.speed_limit, least) + kEps;
    }

    const std::size_t nx = dwa_velocity_samples(lo_x, hi_x, params_.vx_samples, vx_values_.data());
    const std::size_t ny = dwa_velocity_samples(lo_y, hi_y, params_.vy_samples, vy_values_.data());
    const std::size_t nw = dwa_velocity_samples(lo_w, hi_w, params_.vth_samples, wz_values_.data());
    samples_.clear();
    double fastest = 0.0;
    for (std::size_t ix = 0; ix < nx; ++ix) {
        for (std::size_t iy = 0; iy < ny; ++iy) {
            const double speed = std::hypot(vx_values_[ix], vy_values_[iy]);
            if (speed > cap) continue;
            if (along_axis && std::abs(vx_values_[ix] * axis.x() + vy_values_[iy] * axis.y()) > axis_cap) continue;
            for (std::size_t iw = 0; iw < nw; ++iw) {
                if (speed + kEps < params_.min_vel_trans && std::abs(wz_values_[iw]) + kEps < params_.min_vel_theta)
                    continue;
                Sample s;
                s.twist = {vx_values_[ix], vy_values_[iy], wz_values_[iw]};
                samples_.push_back(s);
                fastest = std::max(fastest, speed);
            }
        }
    }
    out.samples = samples_.size();
    return fastest;
}

std::size_t DwaPlanner::closest_path_index(const Path& global_path, const core::Vec2& robot) const {
    std::size_t closest = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < global_path.poses.size(); ++i) {
        const double d2 = (global_path.poses[i].position - robot).squaredNorm();
        if (d2 < best_d2) {
            best_d2 = d2;
            closest = i;
        }
    }
    return closest;
}

DwaPlanner::PathWalk DwaPlanner::seed_path_field(const Path& global_path, std::size_t closest,
                                                 const costmap::Cell& robot_cell, int field_half,
                                                 const costmap::CellWindow& window, const costmap::Costmap2D& local) {
    // Walks the path from the closest pose in steps of half a cell until it first leaves `window`, seeding
    // the path field with its free cells; the local goal is the last free one. When the path leaves the
    // window inside a blocked stretch (e.g. through a person's zone that extends past the window), the walk
    // goes on to the first free path point after it (`beyond`), at most 2 field_half cells from the robot
    // (which bounds a grown window to 5 field_half + 1 cells a side).
    PathWalk walk;
    bool left_window = false, last_free = true, gave_up = false;
    const auto visit = [&](const core::Vec2& p) {
        long mx, my;
        local.world_to_map_unbounded(p, mx, my);
        if (left_window) {
            if (std::abs(mx - static_cast<long>(robot_cell.x)) > 2L * field_half ||
                std::abs(my - static_cast<long>(robot_cell.y)) > 2L * field_half) {
                gave_up = true;
                return;
            }
            if (local.in_bounds(mx, my) &&
                local.cost(static_cast<unsigned>(mx), static_cast<unsigned>(my)) < costmap::cost::inscribed) {
                walk.have_beyond = true;
                walk.beyond = p;
            }
            return;
        }
        if (!window.contains(static_cast<int>(mx), static_cast<int>(my))) {
            left_window = true;
            walk.blocked_exit = !last_free;
            return;
        }
        last_free = path_field_.add_seed(static_cast<int>(mx), static_cast<int>(my));
        if (last_free) {
            walk.have_local_goal = true;
            walk.local_goal = p;
        }
    };
    const auto done = [&] { return walk.have_beyond || gave_up || (left_window && !walk.blocked_exit); };
    const double step = 0.5 * local.resolution();
    const auto& poses = global_path.poses;
    visit(poses[closest].position);
    for (std::size_t i = closest; i + 1 < poses.size() && !done(); ++i) {
        const core::Vec2& a = poses[i].position;
        const core::Vec2& b = poses[i + 1].position;
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int k = 1; k <= pieces && !done(); ++k) visit(a + (b - a) * (static_cast<double>(k) / pieces));
    }
    return walk;
}

core::Vec2 DwaPlanner::carrot_point(const Path& global_path, std::size_t closest, double distance) {
    const auto& poses = global_path.poses;
    core::Vec2 carrot = poses[closest].position;
    double remaining = distance;
    for (std::size_t i = closest; i + 1 < poses.size(); ++i) {
        const core::Vec2& a = poses[i].position;
        const core::Vec2& b = poses[i + 1].position;
        const double len = (b - a).norm();
        if (len >= remaining) return a + (b - a) * (len > 0.0 ? remaining / len : 0.0);
        remaining -= len;
        carrot = b;
    }
    return carrot;
}

bool DwaPlanner::prepare_fields(const DwaState& state, const costmap::Cell& robot_cell, double fastest,
                                const Path& global_path, const costmap::Costmap2D& local, DwaResult& out) {
    // Clearance around everything the samples can reach, and escape mode when the robot starts in a
    // high-cost cell.
    const double res = local.resolution();
    const double reach = fastest * params_.sim_time;
    const int clearance_half = static_cast<int>(std::ceil((reach + params_.footprint.circumscribed_radius()) / res)) + 2;
    const int field_half = std::max(static_cast<int>(std::ceil(params_.field_radius / res)),
                                    static_cast<int>(std::ceil((reach + params_.forward_point_distance) / res)) + 2);
    clearance_.compute(local, square_window(local, robot_cell, clearance_half), params_.unknown_is_obstacle);
    const costmap::CellWindow base_window = square_window(local, robot_cell, field_half);
    {
        bool off = false, collision = false;
        float d2 = 0.0f;
        std::uint8_t cost = 0;
        escape_mode_ = pose_bad(local, state.pose, off, collision, d2, cost);
    }
    // In escape mode the critics' fields run through the zone (only obstacles block them), so that
    // samples ending inside it still get path and goal scores; the escape critic rules there.
    const std::uint8_t block_from = escape_mode_ ? costmap::cost::lethal : costmap::cost::inscribed;

    // The path field from the path's free cells; the window grows to take in the free path beyond a
    // blocked stretch, so that the goal field leads around the obstacle instead of into its near end.
    const std::size_t closest = closest_path_index(global_path, state.pose.position);
    out.closest_path_index = closest;
    costmap::CellWindow field_window = base_window;
    path_field_.reset(local, field_window, block_from);
    PathWalk walk = seed_path_field(global_path, closest, robot_cell, field_half, field_window, local);
    if (walk.blocked_exit && walk.have_beyond) {
        costmap::Cell far_cell;
        local.world_to_map(walk.beyond, far_cell);
        const costmap::CellWindow far = square_window(local, far_cell, field_half / 2);
        field_window = local.clip({std::min(base_window.min_x, far.min_x), std::min(base_window.min_y, far.min_y),
                                   std::max(base_window.max_x, far.max_x), std::max(base_window.max_y, far.max_y)});
        path_field_.reset(local, field_window, block_from);
        walk = seed_path_field(global_path, closest, robot_cell, field_half, field_window, local);
    }
    goal_field_.reset(local, field_window, block_from);
    out.window = field_window;
    out.carrot = carrot_point(global_path, closest, params_.carrot_distance);
    if (!walk.have_local_goal) {
        out.local_goal = state.pose.position;
        return false;
    }
    out.local_goal = walk.local_goal;

    // The goal field from the local goal; the heading critic's target is the local goal pushed
    // forward_point_distance further along the robot-to-goal direction (ROS goal_front), so that the forward
    // point reaches it exactly when the robot reaches the goal facing it; the goal itself when that point is
    // blocked or off the window.
    long mx, my;
    local.world_to_map_unbounded(walk.local_goal, mx, my);
    goal_field_.add_seed(static_cast<int>(mx), static_cast<int>(my));
    front_field_.reset(local, field_window, block_from);
    const core::Vec2 to_goal = walk.local_goal - state.pose.position;
    const double len = to_goal.norm();
    const core::Vec2 front =
        len > 1e-9 ? core::Vec2(walk.local_goal + to_goal * (params_.forward_point_distance / len)) : walk.local_goal;
    long fx, fy;
    local.world_to_map_unbounded(front, fx, fy);
    if (!front_field_.add_seed(static_cast<int>(fx), static_cast<int>(fy)))
        front_field_.add_seed(static_cast<int>(mx), static_cast<int>(my));
    path_field_.propagate();
    goal_field_.propagate();
    front_field_.propagate();
    if (escape_mode_) {
        // Distance to the nearest cell below 253 (the way out), through anything but obstacles.
        escape_field_.reset(local, field_window, costmap::cost::lethal);
        for (int y = field_window.min_y; y < field_window.max_y; ++y)
            for (int x = field_window.min_x; x < field_window.max_x; ++x)
                if (local.cost(static_cast<unsigned>(x), static_cast<unsigned>(y)) < costmap::cost::inscribed)
                    escape_field_.add_seed(x, y);
        escape_field_.propagate();
    }
    return true;
}

void DwaPlanner::select_zones(const DwaState& state, const std::vector<MovingZone>& zones, double fastest) {
    // A zone matters when the robot (within fastest * sim_time) and the zone's spine over the horizon can
    // come within the zone's largest radius of each other.
    zones_.clear();
    const double horizon = params_.sim_time;
    const double robot_reach = fastest * horizon;
    for (const MovingZone& z : zones) {
        const double person_reach = z.velocity.norm() * (horizon + z.front_time);
        const double d = (z.position - state.pose.position).norm();
        if (d > robot_reach + person_reach + z.radius_at(horizon) + params_.zone_tolerance) continue;
        ActiveZone a;
        a.zone = &z;
        a.inside = z.gap(state.pose.position, 0.0) < -params_.zone_tolerance;
        zones_.push_back(a);
    }
}

void DwaPlanner::score_end_points(const DwaState& state, double goal_dist, const costmap::Costmap2D& local,
                                  DwaResult& out) {
    const double res = local.resolution();
    const DwaCriticWeights& w = params_.weights;
    const double align_scale = goal_dist <= params_.forward_point_distance ? 0.0 : 1.0;
    const double ox = local.origin().x(), oy = local.origin().y();
    const auto field_at = [&](const detail::ChamferField& f, const core::Vec2& p) {
        // The floor((w - origin) / resolution) cell; far-off points are simply outside the window.
        const double fx = std::floor((p.x() - ox) / res), fy = std::floor((p.y() - oy) / res);
        if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) return detail::ChamferField::kUnreachable;
        return f.at(static_cast<int>(fx), static_cast<int>(fy));
    };
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        Sample& s = samples_[i];
        s.scored = false;
        const core::Pose2 end = core::integrate(state.pose, s.twist, params_.sim_time);
        const std::int32_t pd = field_at(path_field_, end.position);
        const std::int32_t gd = field_at(goal_field_, end.position);
        if (pd == detail::ChamferField::kUnreachable || gd == detail::ChamferField::kUnreachable) {
            ++out.rejected;  // the end lies in a blocked or cut-off cell, or off the window
            continue;
        }
        const core::Vec2 forward =
            end.position + params_.forward_point_distance * core::Vec2(std::cos(end.yaw), std::sin(end.yaw));
        const std::int32_t pf = field_at(path_field_, forward);
        const std::int32_t gf = field_at(front_field_, forward);
        DwaCriticScores& c = s.scores;
        c.path_distance = field_metres(pd, res);
        c.goal_distance = field_metres(gd, res);
        c.path_alignment = pf == detail::ChamferField::kUnreachable ? c.path_distance + params_.forward_point_distance
                                                                    : field_metres(pf, res);
        c.goal_heading = gf == detail::ChamferField::kUnreachable ? c.goal_distance + params_.forward_point_distance
                                                                  : field_metres(gf, res);
        c.progress = (end.position - out.carrot).norm();
        const double values[3] = {s.twist.vx, s.twist.vy, s.twist.wz};
        c.oscillation = 0.0;
        for (int a = 0; a < 3; ++a)
            if (lock_[a] != 0 && sign_of(values[a]) == -lock_[a]) c.oscillation += 1.0;
        c.twirling = std::abs(s.twist.wz);
        c.obstacle = c.escape = c.people = c.people_intrusion = 0.0;
        c.total = w.path_distance * c.path_distance + align_scale * w.path_alignment * c.path_alignment +
                  w.goal_distance * c.goal_distance + w.goal_heading * c.goal_heading + w.progress * c.progress +
                  w.oscillation * c.oscillation + w.twirling * c.twirling;
        s.partial = static_cast<float>(c.total);
        s.partial_total = c.total;
        s.scored = true;
    }
}

void DwaPlanner::fill_heap() {
    heap_.clear();
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        Sample& s = samples_[i];
        if (!s.scored) continue;
        s.scores.total = s.partial_total;
        heap_.push_back({s.partial, static_cast<std::uint32_t>(i)});
    }
}

std::int64_t DwaPlanner::select_by_rollout(const DwaState& state, const costmap::Costmap2D& local, DwaResult& out) {
    // Forward simulation in order of partial score. The obstacle, escape and people terms are >= 0, so a
    // sample whose partial score is not below the best total cannot win: the loop stops there (ROS's early
    // exit, made tight by visiting the best partials first).
    const DwaCriticWeights& w = params_.weights;
    const auto worse = [](const HeapEntry& a, const HeapEntry& b) {
        if (a.partial != b.partial) return a.partial > b.partial;
        return a.index > b.index;  // deterministic ties: lower sample index first
    };
    std::make_heap(heap_.begin(), heap_.end(), worse);
    double best_total = std::numeric_limits<double>::infinity();
    std::int64_t best = -1;
    while (!heap_.empty()) {
        const std::uint32_t i = heap_.front().index;
        std::pop_heap(heap_.begin(), heap_.end(), worse);
        heap_.pop_back();
        Sample& s = samples_[i];
        if (s.scores.total >= best_total) break;
        ++out.rolled_out;
        const Rollout r = rollout(state.pose, s.twist, local);
        if (r.rejection != DwaRejection::none) {
            ++out.rejected;
            if (r.rejection == DwaRejection::person) {
                ++out.person_rejections;
                ++zones_[r.zone].rejections;
            }
            if (!out.best_rejected.present) {
                out.best_rejected.present = true;
                out.best_rejected.twist = s.twist;
                out.best_rejected.scores = s.scores;
                out.best_rejected.rejection = r.rejection;
            }
            continue;
        }
        const double total = s.scores.total + w.obstacle * r.max_cost + w.escape * r.escape_time +
                             w.people * r.people + w.people_intrusion * r.people_intrusion;
        if (total < best_total) {
            best_total = total;
            best = i;
            s.scores.obstacle = r.max_cost;
            s.scores.escape = r.escape_time;
            s.scores.people = r.people;
            s.scores.people_intrusion = r.people_intrusion;
        }
    }
    std::size_t most = 0;
    for (const ActiveZone& z : zones_)
        if (z.rejections > most) {
            most = z.rejections;
            out.blocking_zone_id = z.zone->id;
        }
    if (best >= 0) samples_[static_cast<std::size_t>(best)].scores.total = best_total;
    return best;
}

void DwaPlanner::finish(const DwaState& state, std::size_t best, double best_total, DwaResult& out) {
    Sample& chosen = samples_[best];
    chosen.scores.total = best_total;
    out.chosen.present = true;
    out.chosen.twist = chosen.twist;
    out.chosen.scores = chosen.scores;
    out.chosen.rejection = DwaRejection::none;
    out.cmd = chosen.twist;
    out.status = escape_mode_ ? DwaStatus::escaping : (soft_walkers_ ? DwaStatus::yielding : DwaStatus::ok);
    fill_trajectory(state.pose, chosen.twist, out.trajectory);
    update_oscillation(state.pose, chosen.twist);
}

}  // namespace emonav::planning
