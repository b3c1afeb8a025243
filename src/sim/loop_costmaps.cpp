// The loop's global and local costmaps on the library's layered costmaps.
#include "loop_costmaps.hpp"

#include <algorithm>

#include "emonav/costmap/cost_values.hpp"

namespace emonav::sim::detail {

namespace {

costmap::ObservationSource laser_source(const RunnerParams& params) {
    costmap::ObservationSource s = costmap::laser_source();
    s.obstacle_range = params.obstacle_range;
    s.raytrace_range = params.obstacle_range + 0.5;
    return s;
}

costmap::InflationParams inflation(const RunnerParams& params, const Scenario& sc) {
    costmap::InflationParams p;
    p.inflation_radius = std::max(params.inflation_radius, sc.pepper.radius);
    p.cost_scaling_factor = params.cost_scaling_factor;
    return p;
}

costmap::NavigationCostmap global_costmap(const RunnerParams& params, const Scenario& sc, const costmap::Costmap2D& map) {
    costmap::GlobalCostmapParams p;
    p.footprint = core::Footprint::circle(sc.pepper.radius);
    p.obstacle_layer.sources = {laser_source(params)};
    p.obstacle_layer.track_unknown_space = false;  // the simulated world is fully known
    p.inflation = inflation(params, sc);
    p.track_unknown_space = false;
    return costmap::make_global_costmap(map, p);
}

costmap::NavigationCostmap local_costmap(const RunnerParams& params, const Scenario& sc, const costmap::Costmap2D& map,
                                         const std::shared_ptr<costmap::SocialLayer>& social) {
    costmap::LocalCostmapParams p;
    p.size_m = params.local_size;
    p.footprint = core::Footprint::circle(sc.pepper.radius);
    p.obstacle_layer.sources = {laser_source(params)};
    p.obstacle_layer.track_unknown_space = false;
    p.inflation = inflation(params, sc);
    p.extra_layers = {social};
    return costmap::make_local_costmap(map, p);
}

}  // namespace

CostmapStage::CostmapStage(const RunnerParams& params, const Scenario& scenario, const costmap::Costmap2D& static_map)
    : social_in_plan_(params.social_in_global_plan),
      social_local_(std::make_shared<costmap::SocialLayer>(params.social)),
      global_(global_costmap(params, scenario, static_map)),
      local_(local_costmap(params, scenario, static_map, social_local_)),
      social_plan_(params.social),
      plan_map_(global_.costmap()) {
    social_plan_.match_size(plan_map_);
}

void CostmapStage::set_people(const std::vector<proxemics::Person>& people, const proxemics::ProxemicsPolicy& policy,
                              double t) {
    social_local_->set_people(people, policy, t);
    if (social_in_plan_) social_plan_.set_people(people, policy, t);
}

void CostmapStage::update_local(const core::LaserScan& scan, const core::Pose2& sensor, const core::Pose2& robot, double t) {
    local_.add_scan(scan, sensor);
    local_.update(robot, t);
}

void CostmapStage::update_global(const core::LaserScan& scan, const core::Pose2& sensor, const core::Pose2& robot,
                                 double t) {
    global_.add_scan(scan, sensor);
    global_.update(robot, t);
    if (!social_in_plan_) return;
    const costmap::Costmap2D& g = global_.costmap();
    std::copy(g.data(), g.data() + g.cell_count(), plan_map_.data());
    costmap::WorldBounds bounds;
    social_plan_.update_bounds({robot, t}, bounds);
    if (!bounds.empty())
        social_plan_.update_costs(
            plan_map_, plan_map_.window_of(core::Vec2(bounds.min_x, bounds.min_y), core::Vec2(bounds.max_x, bounds.max_y)));
}

bool CostmapStage::blocked(const core::Vec2& p) const {
    // This tick's people first (the local grid may be one update old), then the grids' obstacles.
    if (social_local_->cost_at(p) >= costmap::cost::inscribed) return true;
    costmap::Cell c;
    if (local().world_to_map(p, c)) return local().cost(c.x, c.y) >= costmap::cost::inscribed;
    return global().world_to_map(p, c) && global().cost(c.x, c.y) >= costmap::cost::inscribed;
}

}  // namespace emonav::sim::detail
