#pragma once
/// \file
/// Planar geometry in SI units and REP-103 frames: x forward, y left, yaw counter-clockwise from +x,
/// angles in radians, distances in metres, velocities in m/s and rad/s.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string_view>

#include "emonav/core/error.hpp"

namespace emonav::core {

/// A point or vector in the plane [m].
using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle into (-pi, pi] [rad]. Non-finite input is returned unchanged (NaN stays NaN).
inline double normalize_angle(double angle) {
    if (!std::isfinite(angle)) return angle;
    double a = std::fmod(angle + kPi, 2.0 * kPi);
    if (a <= 0.0) a += 2.0 * kPi;
    return a - kPi;
}

/// The signed smallest rotation from `from` to `to`, in (-pi, pi] [rad].
inline double angle_diff(double to, double from) { return normalize_angle(to - from); }

/// Degrees to radians.
constexpr double deg_to_rad(double degrees) { return degrees * kPi / 180.0; }
/// Radians to degrees.
constexpr double rad_to_deg(double radians) { return radians * 180.0 / kPi; }

/// A pose in the plane: position [m] and heading yaw [rad], in some parent frame (usually `map`).
struct Pose2 {
    Vec2 position = Vec2::Zero();  ///< [m]
    double yaw = 0.0;              ///< [rad], counter-clockwise from the parent frame's +x

    Pose2() = default;
    Pose2(double x, double y, double yaw_rad) : position(x, y), yaw(yaw_rad) {}
    Pose2(const Vec2& p, double yaw_rad) : position(p), yaw(yaw_rad) {}

    double x() const { return position.x(); }
    double y() const { return position.y(); }

    /// The rotation by yaw.
    Eigen::Rotation2Dd rotation() const { return Eigen::Rotation2Dd(yaw); }

    /// Maps a point from this pose's frame into the parent frame.
    Vec2 to_parent(const Vec2& local) const { return position + rotation() * local; }
    /// Maps a point from the parent frame into this pose's frame.
    Vec2 to_local(const Vec2& parent) const { return rotation().inverse() * (parent - position); }

    /// The composition this * other (other expressed in this pose's frame); yaw normalised.
    Pose2 compose(const Pose2& other) const { return {to_parent(other.position), normalize_angle(yaw + other.yaw)}; }
    /// The inverse transform, so that p.compose(p.inverse()) is the identity.
    Pose2 inverse() const {
        const Vec2 p = rotation().inverse() * (-position);
        return {p, normalize_angle(-yaw)};
    }

    /// True when x, y and yaw are all finite.
    bool is_finite() const { return position.allFinite() && std::isfinite(yaw); }

    /// Throws emonav::Error naming `what` (e.g. "robot pose") when x, y or yaw is NaN or infinite.
    void validate(std::string_view what = "Pose2") const {
        require(std::isfinite(position.x()), what, "x", position.x(), "must be finite");
        require(std::isfinite(position.y()), what, "y", position.y(), "must be finite");
        require(std::isfinite(yaw), what, "yaw", yaw, "must be finite");
    }
};

/// A velocity in the body frame of a holonomic base: vx forward and vy left [m/s], wz yaw rate [rad/s].
struct Twist2 {
    double vx = 0.0;  ///< [m/s]
    double vy = 0.0;  ///< [m/s]
    double wz = 0.0;  ///< [rad/s]

    /// Planar speed hypot(vx, vy) [m/s].
    double speed() const { return std::hypot(vx, vy); }
    /// As an Eigen vector (vx, vy, wz).
    Eigen::Vector3d as_vector() const { return {vx, vy, wz}; }
    bool is_finite() const { return std::isfinite(vx) && std::isfinite(vy) && std::isfinite(wz); }
    /// Throws emonav::Error naming `what` when a component is not finite.
    void validate(std::string_view what = "Twist2") const {
        require(std::isfinite(vx), what, "vx", vx, "must be finite");
        require(std::isfinite(vy), what, "vy", vy, "must be finite");
        require(std::isfinite(wz), what, "wz", wz, "must be finite");
    }
};

/// Integrates a constant body-frame twist for `dt` seconds from `pose` (exact arc for wz != 0).
inline Pose2 integrate(const Pose2& pose, const Twist2& twist, double dt) {
    const double dyaw = twist.wz * dt;
    Vec2 local(twist.vx * dt, twist.vy * dt);
    if (std::abs(dyaw) > 1e-9) {
        // Body velocity is constant in the rotating frame: integrate R(w t) v over [0, dt].
        const double s = std::sin(dyaw) / dyaw;
        const double c = (1.0 - std::cos(dyaw)) / dyaw;
        local = Vec2(s * twist.vx * dt - c * twist.vy * dt, c * twist.vx * dt + s * twist.vy * dt);
    }
    return {pose.to_parent(local), normalize_angle(pose.yaw + dyaw)};
}

}  // namespace emonav::core
