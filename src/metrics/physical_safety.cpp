// Robot-person clearance with FCL (GJK/EPA via libccd) and the analytic closed forms.
#include "emonav/metrics/physical_safety.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>

namespace emonav::metrics {

void RobotBodyParams::validate() const {
    const char* w = "RobotBodyParams";
    require(std::isfinite(radius) && radius > 0.0, w, "radius", radius, "must be finite and > 0");
    require(std::isfinite(length) && length > 0.0, w, "length", length, "must be finite and > 0");
    require(std::isfinite(width) && width > 0.0, w, "width", width, "must be finite and > 0");
    require(std::isfinite(height) && height > 0.0, w, "height", height, "must be finite and > 0");
}

struct ClearanceChecker::Impl {
    RobotBodyParams params;
    ClearanceBackend backend = ClearanceBackend::fcl;
    fcl::Cylinderd robot_cylinder;
    fcl::Boxd robot_box;
    fcl::Cylinderd person;
    fcl::DistanceRequestd distance_request;
    fcl::CollisionRequestd collision_request;

    explicit Impl(const RobotBodyParams& p)
        : params(p), robot_cylinder(p.radius, p.height), robot_box(p.length, p.width, p.height), person(0.3, p.height) {
        robot_cylinder.computeLocalAABB();
        robot_box.computeLocalAABB();
        person.computeLocalAABB();
        // Only called when the solids are apart (collide() decides overlap first): unsigned distance with
        // FCL's own GJK, which is exact here where libccd's GJK distance was measured up to 0.31 m off for
        // a box several metres away.
        distance_request.enable_signed_distance = false;
        distance_request.gjk_solver_type = fcl::GST_INDEP;
        collision_request.num_max_contacts = 1;
        collision_request.enable_contact = true;
        collision_request.gjk_solver_type = fcl::GST_LIBCCD;
    }
};

ClearanceChecker::ClearanceChecker(const RobotBodyParams& robot, ClearanceBackend backend) {
    robot.validate();
    impl_ = std::make_unique<Impl>(robot);
    impl_->backend = backend;
}
ClearanceChecker::~ClearanceChecker() = default;
ClearanceChecker::ClearanceChecker(ClearanceChecker&&) noexcept = default;
ClearanceChecker& ClearanceChecker::operator=(ClearanceChecker&&) noexcept = default;

const RobotBodyParams& ClearanceChecker::robot() const { return impl_->params; }
ClearanceBackend ClearanceChecker::backend() const { return impl_->backend; }

Clearance ClearanceChecker::query(const core::Pose2& robot, const core::Vec2& person, double body_radius) {
    robot.validate("ClearanceChecker robot pose");
    require(person.allFinite(), "ClearanceChecker", "person position", person.transpose(), "must be finite");
    require(std::isfinite(body_radius) && body_radius > 0.0, "ClearanceChecker", "body_radius", body_radius,
            "must be finite and > 0");
    Impl& m = *impl_;
    if (m.backend == ClearanceBackend::analytic) return analytic_clearance(m.params, robot, person, body_radius);
    if (m.person.radius != body_radius) {
        m.person.radius = body_radius;
        m.person.computeLocalAABB();
    }
    // Both solids stand on the same plane with the same height: centres at z = height / 2.
    const double zc = 0.5 * m.params.height;
    fcl::Transform3d tf_robot = fcl::Transform3d::Identity();
    tf_robot.translation() = fcl::Vector3d(robot.x(), robot.y(), zc);
    tf_robot.linear() = Eigen::AngleAxisd(robot.yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
    fcl::Transform3d tf_person = fcl::Transform3d::Identity();
    tf_person.translation() = fcl::Vector3d(person.x(), person.y(), zc);
    const fcl::CollisionGeometryd* robot_geom = m.params.shape == RobotShape::cylinder
                                                    ? static_cast<const fcl::CollisionGeometryd*>(&m.robot_cylinder)
                                                    : static_cast<const fcl::CollisionGeometryd*>(&m.robot_box);

    fcl::CollisionResultd collision_result;
    fcl::collide(robot_geom, tf_robot, &m.person, tf_person, m.collision_request, collision_result);
    Clearance out;
    if (collision_result.isCollision()) {
        // FCL decides the overlap; its depth comes from libccd's EPA, which is exact for two cylinders but
        // approximate for the box (measured up to 0.31 m too deep at the centre). Both solids are primitives,
        // so the depth reported is the exact minimum translation distance of the pair (the closed form).
        const Clearance exact = analytic_clearance(m.params, robot, person, body_radius);
        out.distance = std::min(exact.distance, 0.0);
        out.collision = true;
        return out;
    }
    fcl::DistanceResultd distance_result;
    const double d = fcl::distance(robot_geom, tf_robot, &m.person, tf_person, m.distance_request, distance_result);
    // Grazing contact that collide() did not flag: FCL then reports <= 0 (or -1); it is touching, distance 0.
    out.distance = std::max(d, 0.0);
    out.collision = out.distance <= 0.0;
    return out;
}

double cylinder_cylinder_distance(const core::Vec2& c1, double r1, const core::Vec2& c2, double r2) {
    require(c1.allFinite() && c2.allFinite(), "cylinder_cylinder_distance", "centre", (c1 - c2).transpose(),
            "must be finite");
    require(std::isfinite(r1) && r1 > 0.0, "cylinder_cylinder_distance", "r1", r1, "must be finite and > 0");
    require(std::isfinite(r2) && r2 > 0.0, "cylinder_cylinder_distance", "r2", r2, "must be finite and > 0");
    return (c1 - c2).norm() - r1 - r2;
}

double box_disc_distance(const core::Pose2& box_pose, double length, double width, const core::Vec2& centre,
                         double radius) {
    box_pose.validate("box_disc_distance box pose");
    require(centre.allFinite(), "box_disc_distance", "centre", centre.transpose(), "must be finite");
    require(std::isfinite(length) && length > 0.0, "box_disc_distance", "length", length, "must be finite and > 0");
    require(std::isfinite(width) && width > 0.0, "box_disc_distance", "width", width, "must be finite and > 0");
    require(std::isfinite(radius) && radius > 0.0, "box_disc_distance", "radius", radius, "must be finite and > 0");
    const core::Vec2 p = box_pose.to_local(centre);
    const double hx = 0.5 * length, hy = 0.5 * width;
    const double qx = std::abs(p.x()) - hx, qy = std::abs(p.y()) - hy;
    // Signed distance of a point to the rectangle: outside part plus inside part.
    const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
    const double inside = std::min(std::max(qx, qy), 0.0);
    return outside + inside - radius;
}

Clearance analytic_clearance(const RobotBodyParams& params, const core::Pose2& robot, const core::Vec2& person,
                             double body_radius) {
    params.validate();
    robot.validate("analytic_clearance robot pose");
    Clearance c;
    c.distance = params.shape == RobotShape::cylinder
                     ? cylinder_cylinder_distance(robot.position, params.radius, person, body_radius)
                     : box_disc_distance(robot, params.length, params.width, person, body_radius);
    c.collision = c.distance <= 0.0;
    return c;
}

}  // namespace emonav::metrics
