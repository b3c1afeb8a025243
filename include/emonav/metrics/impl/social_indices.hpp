// Inline definitions of emonav/metrics/social_indices.hpp, which includes this file at its end: not for direct use.
// SII, SGI and RMI (Truong and Ngo); Taubin circle fit for group centres.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/metrics/social_indices.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace emonav::metrics {

EMONAV_INLINE void SiiParams::validate() const {
    const char* w = "SiiParams";
    require(std::isfinite(comfort_threshold) && comfort_threshold > 0.0 && comfort_threshold < 1.0, w,
            "comfort_threshold", comfort_threshold, "must lie in (0, 1)");
    require(std::isfinite(safety_threshold) && safety_threshold > 0.0 && safety_threshold < 1.0, w, "safety_threshold",
            safety_threshold, "must lie in (0, 1)");
    require(comfort_threshold < safety_threshold, w, "comfort_threshold", comfort_threshold,
            "must be below safety_threshold");
    require(std::isfinite(fixed_personal_distance) && fixed_personal_distance > 0.0, w, "fixed_personal_distance",
            fixed_personal_distance, "must be finite and > 0");
}

EMONAV_INLINE void SgiParams::validate() const {
    require(std::isfinite(sigma_scale) && sigma_scale > 0.0, "SgiParams", "sigma_scale", sigma_scale,
            "must be finite and > 0");
    require(std::isfinite(min_radius) && min_radius > 0.0, "SgiParams", "min_radius", min_radius,
            "must be finite and > 0");
}

EMONAV_INLINE void RmiParams::validate() const {
    require(std::isfinite(min_distance) && min_distance > 0.0, "RmiParams", "min_distance", min_distance,
            "must be finite and > 0");
    require(std::isfinite(threshold) && threshold > 0.0, "RmiParams", "threshold", threshold, "must be finite and > 0");
}

EMONAV_INLINE double sii_gaussian(double distance, double personal_distance) {
    require(std::isfinite(distance) && distance >= 0.0, "sii", "distance", distance, "must be finite and >= 0");
    require(std::isfinite(personal_distance) && personal_distance > 0.0, "sii", "personal_distance", personal_distance,
            "must be finite and > 0");
    const double q = distance / personal_distance;  // d_c > 0: no division by zero; d = 0 gives exp(0) = 1
    return std::exp(-2.0 * q * q);
}

EMONAV_INLINE double sii_threshold_distance(double threshold, double personal_distance) {
    require(std::isfinite(threshold) && threshold > 0.0 && threshold < 1.0, "sii_threshold_distance", "threshold",
            threshold, "must lie in (0, 1)");
    require(std::isfinite(personal_distance) && personal_distance > 0.0, "sii_threshold_distance", "personal_distance",
            personal_distance, "must be finite and > 0");
    return 0.5 * personal_distance * std::sqrt(-2.0 * std::log(threshold));
}

namespace detail {
EMONAV_INLINE void check_robot(const core::Vec2& robot, const char* where) {
    require(robot.allFinite(), where, "robot position", robot.transpose(), "must be finite");
}
EMONAV_INLINE void check_people(const HumanState* people, std::size_t count, const char* where) {
    require(count == 0 || people != nullptr, where, "people", "null", "null pointer with count > 0");
    for (std::size_t i = 0; i < count; ++i) {
        const HumanState& h = people[i];
        const bool ok = h.position.allFinite() && h.velocity.allFinite() && std::isfinite(h.personal_distance) &&
                        h.personal_distance > 0.0 && std::isfinite(h.body_radius) && h.body_radius > 0.0;
        if (!ok) h.validate(std::string(where) + " person[" + std::to_string(i) + "]");  // throws, naming the field
    }
}
}  // namespace detail

EMONAV_INLINE double sii_true(const core::Vec2& robot, const HumanState* people, std::size_t count) {
    detail::check_robot(robot, "sii_true");
    detail::check_people(people, count, "sii_true");
    double best = 0.0;
    for (std::size_t i = 0; i < count; ++i)
        best = std::max(best, sii_gaussian((people[i].position - robot).norm(), people[i].personal_distance));
    return best;
}

EMONAV_INLINE double sii_fixed(const core::Vec2& robot, const HumanState* people, std::size_t count,
                               double personal_distance) {
    detail::check_robot(robot, "sii_fixed");
    detail::check_people(people, count, "sii_fixed");
    require(std::isfinite(personal_distance) && personal_distance > 0.0, "sii_fixed", "personal_distance",
            personal_distance, "must be finite and > 0");
    double best = 0.0;
    for (std::size_t i = 0; i < count; ++i)
        best = std::max(best, sii_gaussian((people[i].position - robot).norm(), personal_distance));
    return best;
}

EMONAV_INLINE CircleFit fit_circle_taubin(const core::Vec2* points, std::size_t count) {
    require(count > 0 && points != nullptr, "fit_circle_taubin", "count", count, "needs at least one point");
    core::Vec2 mean = core::Vec2::Zero();
    for (std::size_t i = 0; i < count; ++i) {
        if (!points[i].allFinite())
            throw field_error("fit_circle_taubin", "point " + std::to_string(i), points[i].transpose(),
                              "must be finite");
        mean += points[i];
    }
    mean /= static_cast<double>(count);
    if (count == 1) return {points[0], 0.0};
    if (count == 2) return {0.5 * (points[0] + points[1]), 0.5 * (points[1] - points[0]).norm()};

    double spread = 0.0;
    for (std::size_t i = 0; i < count; ++i) spread = std::max(spread, (points[i] - mean).norm());
    if (spread == 0.0) return {mean, 0.0};

    // Moments about the centroid (Chernov's formulation of Taubin's fit).
    double mxx = 0, myy = 0, mxy = 0, mxz = 0, myz = 0, mzz = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const double xi = points[i].x() - mean.x(), yi = points[i].y() - mean.y();
        const double zi = xi * xi + yi * yi;
        mxy += xi * yi;
        mxx += xi * xi;
        myy += yi * yi;
        mxz += xi * zi;
        myz += yi * zi;
        mzz += zi * zi;
    }
    const double n = static_cast<double>(count);
    mxx /= n;
    myy /= n;
    mxy /= n;
    mxz /= n;
    myz /= n;
    mzz /= n;
    const double mz = mxx + myy;
    const double cov_xy = mxx * myy - mxy * mxy;
    const double var_z = mzz - mz * mz;
    const double a3 = 4.0 * mz;
    const double a2 = -3.0 * mz * mz - mzz;
    const double a1 = var_z * mz + 4.0 * cov_xy * mz - mxz * mxz - myz * myz;
    const double a0 = mxz * (mxz * myy - myz * mxy) + myz * (myz * mxx - mxz * mxy) - var_z * cov_xy;
    // Newton's method from x = 0 on the characteristic polynomial; it decreases |y| monotonically.
    double x = 0.0, y = a0;
    for (int iter = 0; iter < 100; ++iter) {
        const double dy = a1 + x * (2.0 * a2 + 3.0 * a3 * x);
        if (dy == 0.0) break;
        const double x_new = x - y / dy;
        if (x_new == x || !std::isfinite(x_new)) break;
        const double y_new = a0 + x_new * (a1 + x_new * (a2 + x_new * a3));
        if (std::abs(y_new) >= std::abs(y)) break;
        x = x_new;
        y = y_new;
    }
    const double det = x * x - x * mz + cov_xy;
    CircleFit fit;
    bool ok = det != 0.0;
    if (ok) {
        const double cx = (mxz * (myy - x) - myz * mxy) / det / 2.0;
        const double cy = (myz * (mxx - x) - mxz * mxy) / det / 2.0;
        fit.centre = core::Vec2(cx, cy) + mean;
        fit.radius = std::sqrt(cx * cx + cy * cy + mz);
        ok = std::isfinite(fit.radius) && fit.centre.allFinite() && fit.radius < 1e3 * spread;
    }
    if (!ok) {  // collinear: the circle is at infinity; use the centroid and the extent instead
        fit.centre = mean;
        fit.radius = spread;
    }
    return fit;
}

EMONAV_INLINE double sgi_group(const core::Vec2& robot, const core::Vec2* members, std::size_t count,
                               const SgiParams& params) {
    params.validate();
    detail::check_robot(robot, "sgi");
    require(count >= 2, "sgi", "group size", count, "a group needs at least 2 members");
    const CircleFit fit = fit_circle_taubin(members, count);
    const double sigma = params.sigma_scale * std::max(fit.radius, params.min_radius);
    const double h2 = (robot - fit.centre).squaredNorm();
    return std::exp(-h2 / (2.0 * sigma * sigma));
}

EMONAV_INLINE double sgi(const core::Vec2& robot, const std::vector<std::vector<core::Vec2>>& groups,
                         const SgiParams& params) {
    double best = 0.0;
    for (const auto& g : groups) best = std::max(best, sgi_group(robot, g.data(), g.size(), params));
    return best;
}

EMONAV_INLINE double rmi(const core::Vec2& robot, const core::Vec2& robot_velocity, const HumanState* people,
                         std::size_t count, const RmiParams& params) {
    params.validate();
    detail::check_robot(robot, "rmi");
    require(robot_velocity.allFinite(), "rmi", "robot velocity", robot_velocity.transpose(), "must be finite");
    detail::check_people(people, count, "rmi");
    double best = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const core::Vec2 rh = people[i].position - robot;
        const double d = rh.norm();
        double approach = 0.0;
        if (d > 0.0) {
            const core::Vec2 u = rh / d;
            approach = robot_velocity.dot(u) + people[i].velocity.dot(-u);
        }
        const double value = (2.0 + approach) / std::max(d, params.min_distance);
        best = (i == 0) ? value : std::max(best, value);
    }
    return best;
}

}  // namespace emonav::metrics
