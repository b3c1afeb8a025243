#pragma once
/// \file
/// Parameters of the simulated bodies: Pepper's base, the pedestrians' social-force model and their legs.
/// Sources: the social-metrics-pepper reference, sections 4 (Pepper) and 5 (walking and crowds).

#include <cmath>
#include <cstdint>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/core/footprint.hpp"
#include "emonav/metrics/human_state.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::sim {

/// Pepper's holonomic base: limits applied to every (vx, vy, wz) command, and odometry noise.
struct PepperParams {
    double radius = core::kPepperRadius;  ///< [m] collision circle; the social-navigation evaluations' Pepper radius
    double mass = 28.0;                   ///< [kg] Pepper's mass (spec, URDF sum 28.68)
    double max_linear = 0.55;             ///< [m/s] |(vx, vy)| limit; qibullet MAX_LINEAR_VELOCITY, ALMotion max
    double max_angular = 2.0;             ///< [rad/s] |wz| limit; qibullet MAX_ANGULAR_VELOCITY
    double max_linear_acc = 0.55;         ///< [m/s^2] qibullet MAX_LINEAR_ACCELERATION
    double max_angular_acc = 3.0;         ///< [rad/s^2] qibullet MAX_ANGULAR_ACCELERATION
    /// [-] std of the relative error of each odometry increment in x/y; 0 = exact. Gazebo Pepper: 0.02.
    double odom_noise_xy = 0.0;
    /// [-] std of the relative error of each yaw increment; 0 = exact. Gazebo Pepper: 0.02645.
    double odom_noise_yaw = 0.0;

    void validate(std::string_view where = "PepperParams") const {
        auto pos = [&](double v, const char* f) { require(std::isfinite(v) && v > 0.0, where, f, v, "must be > 0"); };
        pos(radius, "radius");
        pos(mass, "mass");
        pos(max_linear, "max_linear");
        pos(max_angular, "max_angular");
        pos(max_linear_acc, "max_linear_acc");
        pos(max_angular_acc, "max_angular_acc");
        require(std::isfinite(odom_noise_xy) && odom_noise_xy >= 0.0, where, "odom_noise_xy", odom_noise_xy,
                "must be >= 0");
        require(std::isfinite(odom_noise_yaw) && odom_noise_yaw >= 0.0, where, "odom_noise_yaw", odom_noise_yaw,
                "must be >= 0");
    }
};

/// The social-force walker (Helbing & Molnar 1995 as PySocialForce configures it; reference section 5).
struct SocialForceParams {
    double tau = 0.5;                 ///< [s] relaxation time (pedsim, PySocialForce, socialforce)
    double max_speed_factor = 1.3;    ///< [-] max speed = factor * desired speed (socialforce, PySocialForce)
    double desired_factor = 1.0;      ///< [-] PySocialForce desired_force factor
    double ped_factor = 1.5;          ///< [-] PySocialForce ped_repulsive_force factor
    double ped_v0 = 2.1;              ///< [m^2/s^2] Helbing-Molnar V0_ab
    double ped_sigma = 0.3;           ///< [m] Helbing-Molnar sigma
    double ped_step = 0.4;            ///< [s] look-ahead of the elliptical potential (PySocialForce step_width)
    double fov_half_angle = 100.0;    ///< [deg] half field of view (PySocialForce fov_phi)
    double fov_factor = 0.5;          ///< [-] weight of forces from behind (out of view)
    double robot_factor = 1.0;        ///< [-] extra weight of the robot as a repelling agent
    double obstacle_factor = 10.0;    ///< [-] PySocialForce obstacle_force factor
    double obstacle_sigma = 0.2;      ///< [m] PySocialForce obstacle sigma
    double obstacle_threshold = 3.0;  ///< [m] obstacles farther than this exert no force
    double agent_radius = 0.35;       ///< [m] PySocialForce agent_radius, subtracted from obstacle distances
    double goal_radius = 0.3;         ///< [m] a waypoint counts as reached within this distance (HuNav 0.3)

    void validate(std::string_view where = "SocialForceParams") const {
        auto nonneg = [&](double v, const char* f) {
            require(std::isfinite(v) && v >= 0.0, where, f, v, "must be >= 0");
        };
        require(std::isfinite(tau) && tau > 0.0, where, "tau", tau, "must be > 0");
        require(std::isfinite(max_speed_factor) && max_speed_factor >= 1.0, where, "max_speed_factor", max_speed_factor,
                "must be >= 1");
        nonneg(desired_factor, "desired_factor");
        nonneg(ped_factor, "ped_factor");
        nonneg(ped_v0, "ped_v0");
        require(std::isfinite(ped_sigma) && ped_sigma > 0.0, where, "ped_sigma", ped_sigma, "must be > 0");
        nonneg(ped_step, "ped_step");
        require(std::isfinite(fov_half_angle) && fov_half_angle > 0.0 && fov_half_angle <= 180.0, where,
                "fov_half_angle", fov_half_angle, "must be in (0, 180] deg");
        nonneg(fov_factor, "fov_factor");
        nonneg(robot_factor, "robot_factor");
        nonneg(obstacle_factor, "obstacle_factor");
        require(std::isfinite(obstacle_sigma) && obstacle_sigma > 0.0, where, "obstacle_sigma", obstacle_sigma,
                "must be > 0");
        nonneg(obstacle_threshold, "obstacle_threshold");
        nonneg(agent_radius, "agent_radius");
        require(std::isfinite(goal_radius) && goal_radius > 0.0, where, "goal_radius", goal_radius, "must be > 0");
    }
};

/// What the laser sees of a person at leg height.
enum class Clothing : std::uint8_t {
    none,   ///< two leg circles
    skirt,  ///< one circle around both legs (radius leg_separation / 2 + leg_radius + 0.03 m) about their midpoint
    coat,   ///< the convex hull of the two leg circles (a long coat bridging the legs)
};
/// "none" | "skirt" | "coat".
std::string_view to_string(Clothing c);
/// Parses "none" | "skirt" | "coat"; throws emonav::Error naming `where` otherwise.
Clothing parse_clothing(std::string_view text, std::string_view where = "clothing");

/// A pedestrian's body and legs. The defaults are for an adult; for_age() scales them.
struct LegParams {
    double body_radius =
        metrics::BodyRadiusTable{}.adult;  ///< [m] collision circle of the body (covers the standing legs)
    double mass = 70.0;                    ///< [kg]
    double leg_radius = 0.06;      ///< [m] leg circle the laser sees (reference 5: 0.05-0.07, engineering estimate)
    double leg_separation = 0.25;  ///< [m] standing leg-centre separation (reference 5: 0.2-0.3)
    double cadence = 1.9;          ///< [steps/s] (reference 5: about 1.9 steps/s, 0.7 m steps at 1.34 m/s)
    double desired_speed = 1.34;   ///< [m/s] default walking speed, pedsim's mean N(1.34, 0.26)
    /// [-] scale of the fore-aft leg swing (1 = step length speed / cadence); emonav 1, in [0, 3]
    double stride_scale = 1.0;
    Clothing clothing = Clothing::none;  ///< emonav default: bare legs

    /// Defaults for an age group: children have thinner, closer legs (r 0.045, 0.18 m) and walk at
    /// 1.1 m/s; elderly people walk at 0.9 m/s with 1.6 steps/s. Engineering estimates, not sourced.
    static LegParams for_age(proxemics::AgeGroup age) {
        LegParams p;
        if (age == proxemics::AgeGroup::child) {
            p.body_radius = metrics::BodyRadiusTable{}.child;
            p.mass = 30.0;
            p.leg_radius = 0.045;
            p.leg_separation = 0.18;
            p.cadence = 2.3;
            p.desired_speed = 1.1;
        } else if (age == proxemics::AgeGroup::elderly) {
            p.body_radius = metrics::BodyRadiusTable{}.elderly;
            p.cadence = 1.6;
            p.desired_speed = 0.9;
        }
        return p;
    }

    void validate(std::string_view where = "LegParams") const {
        auto pos = [&](double v, const char* f) { require(std::isfinite(v) && v > 0.0, where, f, v, "must be > 0"); };
        pos(body_radius, "body_radius");
        pos(mass, "mass");
        pos(leg_radius, "leg_radius");
        pos(leg_separation, "leg_separation");
        pos(cadence, "cadence");
        require(std::isfinite(desired_speed) && desired_speed >= 0.0, where, "desired_speed", desired_speed,
                "must be >= 0");
        require(leg_separation > 2.0 * leg_radius, where, "leg_separation", leg_separation,
                "legs must not overlap (> 2 leg_radius)");
        require(std::isfinite(stride_scale) && stride_scale >= 0.0 && stride_scale <= 3.0, where, "stride_scale",
                stride_scale, "must be in [0, 3]");
    }
};

}  // namespace emonav::sim
