#pragma once
/// \file
/// Physical safety: the minimum surface distance between the robot's base and a person's body, and a
/// collision flag. The seed paper's criterion: the robot-human distance is smaller than the sum of the
/// areas they occupy. Computed with FCL (in the compiled part only; no FCL type appears here), with
/// analytic closed forms alongside for checks and for callers who do not want FCL.

#include <memory>

#include "emonav/core/error.hpp"
#include "emonav/core/footprint.hpp"
#include "emonav/core/geometry.hpp"

namespace emonav::metrics {

/// The robot base's shape for clearance.
enum class RobotShape { cylinder, box };

/// How surface distances are computed: FCL's GJK/EPA (the reference; FCL's narrowphase allocates a few
/// small objects per query internally), or the exact closed forms for these primitive shapes (no allocation).
enum class ClearanceBackend { fcl, analytic };

/// Geometry of the robot base for physical safety.
struct RobotBodyParams {
    RobotShape shape = RobotShape::cylinder;  ///< cylinder (default) or box
    double radius = core::kPepperRadius;      ///< [m] cylinder radius: Pepper's robot radius in social-navigation
                                              ///< evaluations (Cardiff social_nav_metrics config robot_radius 0.3)
    double length = 0.425;  ///< [m] box depth along the robot's x: Pepper spec-sheet footprint (unverified)
    double width = 0.48;    ///< [m] box width along the robot's y: Pepper spec-sheet footprint (unverified)
    double height = 1.20;   ///< [m] extrusion height of the solids (Pepper is 1.20 m tall); people use the
                            ///< same height and base plane, so distances are purely horizontal
    /// Throws emonav::Error naming "RobotBodyParams" and the field unless all sizes are finite and > 0.
    void validate() const;
};

/// Result of one robot-person clearance query.
struct Clearance {
    double distance = 0.0;   ///< minimum surface distance [m]; negative = penetration depth (overlap)
    bool collision = false;  ///< true when the solids overlap or touch (distance <= 0)
};

/// Surface distance between a robot base and person bodies (upright cylinders) in the plane, using FCL's
/// GJK/EPA (libccd) or the analytic closed forms (see ClearanceBackend). Owns its FCL geometries (pimpl);
/// emonav allocates nothing per query, but FCL's narrowphase itself allocates about 4-5 small blocks per
/// query (measured with FCL 0.7; the analytic backend allocates none). Not thread-safe (the person cylinder
/// is reused); use one instance per thread. Movable, not copyable.
class ClearanceChecker {
public:
    /// Throws emonav::Error when `robot` is invalid.
    explicit ClearanceChecker(const RobotBodyParams& robot = {}, ClearanceBackend backend = ClearanceBackend::fcl);
    ~ClearanceChecker();
    ClearanceChecker(ClearanceChecker&&) noexcept;
    ClearanceChecker& operator=(ClearanceChecker&&) noexcept;
    ClearanceChecker(const ClearanceChecker&) = delete;
    ClearanceChecker& operator=(const ClearanceChecker&) = delete;

    /// Clearance between the robot at `robot` (map frame; the box turns with yaw) and a person's body, a
    /// cylinder of `body_radius` [m] > 0 centred at `person` [m]. FCL decides overlap and computes positive
    /// distances; on overlap the distance is minus the exact penetration depth of the primitive pair (closed
    /// form, since libccd's EPA depth is approximate for boxes). Throws emonav::Error on non-finite input or a
    /// non-positive radius.
    Clearance query(const core::Pose2& robot, const core::Vec2& person, double body_radius);

    const RobotBodyParams& robot() const;
    ClearanceBackend backend() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Surface distance between two upright cylinders (discs in the plane) [m]: |c1 - c2| - r1 - r2
/// (negative = overlap depth). The analytic check of ClearanceChecker for a cylindrical robot.
double cylinder_cylinder_distance(const core::Vec2& c1, double r1, const core::Vec2& c2, double r2);

/// Signed surface distance between an oriented box (centre and yaw from `box_pose`, `length` along its x,
/// `width` along its y) and a disc (`centre`, `radius`) [m]; negative = overlap depth. Exact (closest point
/// on the rectangle; inside, minus the distance to the nearest side).
double box_disc_distance(const core::Pose2& box_pose, double length, double width, const core::Vec2& centre,
                         double radius);

/// The analytic clearance for `robot` shaped as `params` (dispatches to the two functions above).
Clearance analytic_clearance(const RobotBodyParams& params, const core::Pose2& robot, const core::Vec2& person,
                             double body_radius);

}  // namespace emonav::metrics
