#pragma once
// The loop's costmaps (internal to emonav::sim): the paper's global costmap (static + obstacle +
// inflation over the whole map) and local costmap (a rolling window with the same three layers plus the
// social layer), built with costmap::make_global_costmap / make_local_costmap, and the map the global
// planner plans on.

#include <memory>
#include <vector>

#include "emonav/costmap/navigation_costmaps.hpp"
#include "emonav/costmap/social_layer.hpp"
#include "emonav/proxemics/policy.hpp"
#include "emonav/sim/runner.hpp"

namespace emonav::sim::detail {

/// Both costmaps of one episode. Each update adds the latest scan only (costmap_2d's observation buffer
/// with observation_keep_time 0); as in costmap_2d, obstacle marks persist until a later beam ray-traces
/// through them. One thread per instance.
class CostmapStage {
public:
    /// Throws emonav::Error on invalid layer parameters.
    CostmapStage(const RunnerParams& params, const Scenario& scenario, const costmap::Costmap2D& static_map);

    /// Hands this tick's people (map frame) to the social layers; cheap, called every tick so that
    /// blocked() sees them at once.
    void set_people(const std::vector<proxemics::Person>& people, const proxemics::ProxemicsPolicy& policy, double t);
    /// Updates the local costmap from `scan` taken at `sensor` with the robot at `robot`.
    void update_local(const core::LaserScan& scan, const core::Pose2& sensor, const core::Pose2& robot, double t);
    /// Updates the global costmap from `scan` and, with social_in_global_plan, draws the people on a copy
    /// of it (plan_map()).
    void update_global(const core::LaserScan& scan, const core::Pose2& sensor, const core::Pose2& robot, double t);

    /// Static + obstacle + inflation over the whole map (as of the last update_global).
    const costmap::Costmap2D& global() const { return global_.costmap(); }
    /// What the global planner plans on: global() + the social layer with social_in_global_plan, else global().
    const costmap::Costmap2D& plan_map() const { return social_in_plan_ ? plan_map_ : global_.costmap(); }
    /// The rolling 4-layer local costmap (as of the last update_local).
    const costmap::Costmap2D& local() const { return local_.costmap(); }
    /// Whether the robot's centre may not stand at `p`: inside a personal zone of this tick's people, or on
    /// a cell at or above INSCRIBED (an obstacle or its inscribed inflation) of the local costmap, or of the
    /// global one outside the local window.
    bool blocked(const core::Vec2& p) const;

private:
    bool social_in_plan_;
    std::shared_ptr<costmap::SocialLayer> social_local_;  // owned with local_ (its last layer)
    costmap::NavigationCostmap global_;
    costmap::NavigationCostmap local_;
    costmap::SocialLayer social_plan_;
    costmap::Costmap2D plan_map_;
};

}  // namespace emonav::sim::detail
