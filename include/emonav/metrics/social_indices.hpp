#pragma once
/// \file
/// Truong and Ngo's comfort indices: the Social Individual Index (SII), the Social Group Index (SGI) and
/// the Relative Motion Index (RMI). Formulas as in the Cardiff social_nav_metrics / sfm_diff_drive
/// evaluators (see docs/metrics.md for the derivations and thresholds).
/// All functions are pure, allocation-free and thread-safe.

#include <cstddef>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/metrics/human_state.hpp"

namespace emonav::metrics {

/// Thresholds and the fixed comparison distance of the SII.
struct SiiParams {
    double comfort_threshold = 0.14;  ///< T_c [-], psychological comfort: SII below it = outside d_c (Truong & Ngo)
    double safety_threshold = 0.54;   ///< T_p [-], physical safety: keep SII below it (Truong & Ngo)
    double fixed_personal_distance = 1.2;  ///< d_c [m] of the fixed variant (Cardiff evaluator, Hall personal edge)

    /// Throws emonav::Error naming "SiiParams" and the field unless 0 < comfort_threshold <
    /// safety_threshold < 1 and fixed_personal_distance is finite and > 0.
    void validate() const;
};

/// The Gaussian of one person: exp(-d^2 / (2 sigma^2)) with sigma = d_c / 2, i.e. exp(-2 d^2 / d_c^2).
/// `distance` is the robot-person centre distance [m] (>= 0; 0 gives exactly 1), `personal_distance` d_c
/// [m] > 0. Throws emonav::Error when either is NaN/infinite or d_c <= 0 or distance < 0.
double sii_gaussian(double distance, double personal_distance);

/// The distance [m] at which one person's SII equals `threshold` in (0, 1):
/// d = (d_c / 2) sqrt(-2 ln T) (0.9915 d_c for 0.14, 0.5551 d_c for 0.54). Throws emonav::Error otherwise.
double sii_threshold_distance(double threshold, double personal_distance);

/// SII with each person's TRUE personal distance: max over `people` of sii_gaussian(|robot - p_i|, d_c,i).
/// 0 when there are no people. Throws emonav::Error (naming the person index) on a non-finite robot
/// position or an invalid HumanState.
double sii_true(const core::Vec2& robot, const HumanState* people, std::size_t count);
/// \overload
inline double sii_true(const core::Vec2& robot, const std::vector<HumanState>& people) {
    return sii_true(robot, people.data(), people.size());
}

/// SII with one fixed d_c for everybody (Truong and Ngo's 1.2 m by default, see SiiParams). Same contract
/// as sii_true.
double sii_fixed(const core::Vec2& robot, const HumanState* people, std::size_t count, double personal_distance);
/// \overload
inline double sii_fixed(const core::Vec2& robot, const std::vector<HumanState>& people,
                        double personal_distance = 1.2) {
    return sii_fixed(robot, people.data(), people.size(), personal_distance);
}

/// SII over any person type with a caller-supplied true personal distance: `personal_distance_of(person)`
/// returns d_c [m] (for instance a proxemics policy's radius, or a PersonalDistanceTable lookup), and
/// `position_of(person)` the centre. Throws emonav::Error like sii_true.
template <typename PersonRange, typename RadiusOf>
double sii_with(const core::Vec2& robot, const PersonRange& people, RadiusOf&& personal_distance_of) {
    double best = 0.0;
    for (const auto& p : people) {
        const double v = sii_gaussian((p.position - robot).norm(), personal_distance_of(p));
        if (v > best) best = v;
    }
    return best;
}

/// A circle fitted to points [m].
struct CircleFit {
    core::Vec2 centre = core::Vec2::Zero();  ///< [m]
    double radius = 0.0;                     ///< [m]
};

/// Taubin's algebraic circle fit (G. Taubin, IEEE PAMI 13(11), 1991; Newton iteration on the
/// characteristic polynomial as in N. Chernov's CircleFitByTaubin). Special cases: 1 point gives radius 0;
/// 2 points give their midpoint and half their distance; (nearly) collinear 3+ points, whose circle would
/// be at infinity, fall back to the centroid and the largest distance from it. Throws emonav::Error when
/// `count` is 0 or a point is not finite.
CircleFit fit_circle_taubin(const core::Vec2* points, std::size_t count);
/// \overload
inline CircleFit fit_circle_taubin(const std::vector<core::Vec2>& points) {
    return fit_circle_taubin(points.data(), points.size());
}

/// Parameters of the SGI (after the social_navigation_monitor package's sgi_calculator).
struct SgiParams {
    double sigma_scale = 0.5;  ///< sigma_g = sigma_scale * max(group radius, min_radius) [-]
    double min_radius = 0.1;   ///< [m] floor of the group radius in sigma_g
    /// Throws emonav::Error naming "SgiParams" unless both are finite and > 0.
    void validate() const;
};

/// SGI of one group: exp(-h^2 / (2 sigma_g^2)) with h the robot's distance to the Taubin circle centre of
/// the members and sigma_g = sigma_scale * max(radius, min_radius). Throws emonav::Error for fewer than 2
/// members, non-finite input or invalid params.
double sgi_group(const core::Vec2& robot, const core::Vec2* members, std::size_t count, const SgiParams& params = {});

/// SGI over groups: the max of sgi_group; 0 for no groups.
double sgi(const core::Vec2& robot, const std::vector<std::vector<core::Vec2>>& groups, const SgiParams& params = {});

/// Parameters of the RMI.
struct RmiParams {
    double min_distance = 0.1;  ///< [m] floor of d so that a person at the robot gives a finite RMI
                                ///< (the MIN_DISTANCE of social_navigation_monitor's SII calculator)
    double threshold = 2.2;     ///< T_m [1/m], the SVEA measurement node's value (paper value unverified)
    /// Throws emonav::Error naming "RmiParams" unless both are finite and > 0.
    void validate() const;
};

/// RMI = max over people of (2 + v_r cos(beta) + v_h cos(alpha)) / max(d, min_distance), where
/// v_r cos(beta) is the robot velocity projected on the robot->person direction and v_h cos(alpha) the
/// person's velocity projected on the person->robot direction (approach speeds; a holonomic robot's
/// heading of motion is its velocity direction). At d = 0 both projections are taken as 0. `robot_velocity`
/// in the map frame [m/s]. 0 for no people. Throws emonav::Error on non-finite input.
double rmi(const core::Vec2& robot, const core::Vec2& robot_velocity, const HumanState* people, std::size_t count,
           const RmiParams& params = {});
/// \overload
inline double rmi(const core::Vec2& robot, const core::Vec2& robot_velocity, const std::vector<HumanState>& people,
                  const RmiParams& params = {}) {
    return rmi(robot, robot_velocity, people.data(), people.size(), params);
}

}  // namespace emonav::metrics

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/metrics/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/metrics/impl/social_indices.hpp"
#endif
