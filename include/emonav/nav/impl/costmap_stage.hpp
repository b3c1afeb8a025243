// Inline definitions of emonav/nav/detail/costmap_stage.hpp, which includes this file at its end: not for direct use.
// The navigator's global and local costmaps and the plan map.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/nav/detail/costmap_stage.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/costmap/cost_values.hpp"
#include "emonav/nav/walker_lanes.hpp"

namespace emonav::nav::detail {

EMONAV_INLINE costmap::NavigationCostmap local_costmap(const NavigatorParams& params, const costmap::Costmap2D& map,
                                                       const std::shared_ptr<costmap::SocialLayer>& social) {
    costmap::LocalCostmapParams p = local_costmap_params(params);
    p.extra_layers = {social};
    return costmap::make_local_costmap(map, p);
}

EMONAV_INLINE CostmapStage::CostmapStage(const NavigatorParams& params, const costmap::Costmap2D& static_map)
    : params_(params),
      social_in_plan_(params.social_in_global_plan),
      static_map_(static_map),
      social_local_(std::make_shared<costmap::SocialLayer>(params.social)),
      global_(costmap::make_global_costmap(static_map, global_costmap_params(params))),
      local_(local_costmap(params, static_map, social_local_)),
      social_plan_(params.social),
      plan_map_(global_.costmap()) {
    social_plan_.match_size(plan_map_);
    plan_people_.reserve(64);
    plan_radii_.reserve(64);
}

EMONAV_INLINE void CostmapStage::set_people(const std::vector<proxemics::Person>& standing,
                                            const std::vector<double>& radii, double t) {
    social_local_->set_people(standing, radii, t);
}

EMONAV_INLINE void CostmapStage::update_local(const core::LaserScan* scan,
                                              const std::vector<std::uint8_t>& person_beams, const core::Pose2& sensor,
                                              const core::Pose2& robot, double t) {
    if (scan) local_.add_scan(*scan, sensor, 0, person_beams);
    local_.update(robot, t);
}

EMONAV_INLINE void CostmapStage::update_global(const core::LaserScan* scan,
                                               const std::vector<std::uint8_t>& person_beams, const core::Pose2& sensor,
                                               const core::Pose2& robot, double t,
                                               const std::vector<PlannedPerson>& people, double robot_speed,
                                               const core::Vec2& travel) {
    if (scan) global_.add_scan(*scan, sensor, 0, person_beams);
    global_.update(robot, t);
    if (!social_in_plan_) return;
    const costmap::Costmap2D& g = global_.costmap();
    std::copy(g.data(), g.data() + g.cell_count(), plan_map_.data());

    // Standing people: their zones (the one the robot stands in only up to the robot, less one cell's
    // half-diagonal, so that its cell stays free and the plan leads out), with the Gaussian beyond.
    plan_people_.clear();
    plan_radii_.clear();
    const double cell_slack = 0.75 * g.resolution();
    for (const PlannedPerson& p : people) {
        if (p.walker) continue;
        const double d = (p.person.position - robot.position).norm();
        double r = p.effective_radius;
        if (d <= r + cell_slack) r = std::max(0.0, d - cell_slack);
        proxemics::Person still = p.person;
        still.velocity = core::Vec2::Zero();
        plan_people_.push_back(still);
        plan_radii_.push_back(r);
    }
    social_plan_.set_people(plan_people_, plan_radii_, t);
    costmap::WorldBounds bounds;
    social_plan_.update_bounds({robot, t}, bounds);
    if (!bounds.empty())
        social_plan_.update_costs(plan_map_, plan_map_.window_of(core::Vec2(bounds.min_x, bounds.min_y),
                                                                 core::Vec2(bounds.max_x, bounds.max_y)));

    // Walkers: their predicted lanes.
    for (const PlannedPerson& p : people) {
        if (!p.walker) continue;
        WalkerLane lane;
        lane.position = p.person.position;
        lane.velocity = p.person.velocity;
        lane.radius = p.effective_radius;
        draw_walker_lane(plan_map_, lane, robot.position, travel, robot_speed, params_.prediction, params_.manners);
    }
}

EMONAV_INLINE bool CostmapStage::blocked(const core::Vec2& p) const {
    // This tick's people first (the local grid may be one update old), then the grids' obstacles.
    if (social_local_->cost_at(p) >= costmap::cost::inscribed) return true;
    costmap::Cell c;
    if (local().world_to_map(p, c)) return local().cost(c.x, c.y) >= costmap::cost::inscribed;
    return global().world_to_map(p, c) && global().cost(c.x, c.y) >= costmap::cost::inscribed;
}

}  // namespace emonav::nav::detail
