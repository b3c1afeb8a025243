#pragma once
/// \file
/// A person's zone as the local planner checks it in time: a personal zone that moves with the person's
/// predicted constant velocity, grows with the prediction's uncertainty, and is stretched ahead of a walker
/// so that the robot passes behind rather than in front. See docs/navigation.md ("Prediction").

#include <algorithm>
#include <cmath>
#include <string_view>

#include "emonav/core/error.hpp"
#include "emonav/core/geometry.hpp"

namespace emonav::planning {

/// One person over the local planner's horizon. At prediction time t >= 0 [s] the zone is every point
/// closer than radius_at(t) to the spine, the segment from position + velocity t (1 - speed_error) to
/// position + velocity (t (1 + speed_error) + front_time): where the person may be if their speed is off by
/// up to speed_error, stretched ahead by front_time. The robot's centre must stay outside it; when the robot
/// starts inside (a walker came close, or the zone was shrunk by the recovery ladder), it must at least stay
/// farther than contact_radius from the person's predicted centre.
struct MovingZone {
    int id = -1;                               ///< the person's track id (diagnostics only)
    core::Vec2 position = core::Vec2::Zero();  ///< [m] at t = 0, in the local costmap's frame
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s] predicted constant velocity
    double radius = 1.0;                       ///< [m] centre distance the robot keeps at t = 0 (> 0)
    double growth = 0.0;                       ///< [m/s] radius growth per second of prediction (>= 0)
    double speed_error = 0.0;                  ///< [1] relative error of the speed, in [0, 1)
    double front_time = 0.0;                   ///< [s] stretch of the zone ahead along the velocity (>= 0)
    double contact_radius = 0.5;               ///< [m] physical-safety distance (robot + body + margin), <= radius

    /// Zone radius at prediction time t [m].
    double radius_at(double t) const { return radius + growth * t; }
    /// The person's predicted centre at time t [m].
    core::Vec2 centre_at(double t) const { return position + velocity * t; }
    /// Distance from `p` to the zone's spine at time t [m] (to the predicted centre when the spine is a point).
    double spine_distance(const core::Vec2& p, double t) const {
        const core::Vec2 a = position + velocity * (t * (1.0 - speed_error));
        const core::Vec2 ab = velocity * (2.0 * speed_error * t + front_time);
        const double len2 = ab.squaredNorm();
        const core::Vec2 ap = p - a;
        if (len2 <= 0.0) return ap.norm();
        const double u = std::clamp(ap.dot(ab) / len2, 0.0, 1.0);
        return (ap - ab * u).norm();
    }
    /// Signed clearance of `p` to the zone at time t [m]: spine distance minus the radius (< 0 inside).
    double gap(const core::Vec2& p, double t) const { return spine_distance(p, t) - radius_at(t); }
    /// Throws emonav::Error naming `what` and the field when a value is not finite or out of range.
    void validate(std::string_view what = "MovingZone") const {
        require(position.allFinite(), what, "position", position.transpose(), "must be finite");
        require(velocity.allFinite(), what, "velocity", velocity.transpose(), "must be finite");
        require(std::isfinite(radius) && radius > 0.0, what, "radius", radius, "must be finite and > 0");
        require(std::isfinite(growth) && growth >= 0.0, what, "growth", growth, "must be finite and >= 0");
        require(std::isfinite(front_time) && front_time >= 0.0, what, "front_time", front_time,
                "must be finite and >= 0");
        require(std::isfinite(speed_error) && speed_error >= 0.0 && speed_error < 1.0, what, "speed_error", speed_error,
                "must lie in [0, 1)");
        require(std::isfinite(contact_radius) && contact_radius >= 0.0 && contact_radius <= radius, what,
                "contact_radius", contact_radius, "must be finite, >= 0 and <= radius");
    }
};

}  // namespace emonav::planning
