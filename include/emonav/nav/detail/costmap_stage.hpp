#pragma once
// The navigator's costmaps (internal): the paper's global costmap (static + obstacle + inflation over the
// whole map) and local costmap (a rolling window with the same three layers plus the social layer, standing
// people only), and the map the global planner plans on: the global costmap with the standing people's
// zones and the walkers' predicted lanes.

#include <memory>
#include <vector>

#include "emonav/costmap/navigation_costmaps.hpp"
#include "emonav/costmap/social_layer.hpp"
#include "emonav/nav/navigator_params.hpp"
#include "emonav/nav/navigator_types.hpp"

namespace emonav::nav::detail {

/// Both costmaps. Each update adds the latest scan only (costmap_2d's observation buffer with
/// observation_keep_time 0); obstacle marks persist until a later beam ray-traces through them. One thread.
class CostmapStage {
public:
    /// `params` must outlive the stage. Throws emonav::Error on invalid layer parameters or an empty map.
    CostmapStage(const NavigatorParams& params, const costmap::Costmap2D& static_map);

    /// Hands this tick's standing people and their zone radii to the local social layer (cheap).
    void set_people(const std::vector<proxemics::Person>& standing, const std::vector<double>& radii, double t);
    /// Updates the local costmap from `scan` (null: no new observation) at the robot's pose; beams flagged in
    /// `person_beams` (one per beam, or empty) clear without marking.
    void update_local(const core::LaserScan* scan, const std::vector<std::uint8_t>& person_beams,
                      const core::Pose2& sensor, const core::Pose2& robot, double t);
    /// Updates the global costmap from `scan` (null: none; `person_beams` as for update_local), then builds the plan
    /// map from it: the standing people's zones (a zone the robot stands in is drawn only up to the robot, so that the
    /// plan can leave it) and the walkers' lanes (robot_speed: the robot's top speed, for their arrival times; travel:
    /// its direction to the goal, for the keep-side rule).
    void update_global(const core::LaserScan* scan, const std::vector<std::uint8_t>& person_beams,
                       const core::Pose2& sensor, const core::Pose2& robot, double t,
                       const std::vector<PlannedPerson>& people, double robot_speed, const core::Vec2& travel);

    /// The map the stage was built on, as given (no obstacles or inflation).
    const costmap::Costmap2D& static_map() const { return static_map_; }
    const costmap::Costmap2D& global() const { return global_.costmap(); }
    const costmap::Costmap2D& plan_map() const { return social_in_plan_ ? plan_map_ : global_.costmap(); }
    const costmap::Costmap2D& local() const { return local_.costmap(); }
    /// Whether the robot's centre may not stand at `p`: inside a standing person's zone of this tick, on a
    /// cell at or above INSCRIBED of the local costmap, or of the global one outside the local window.
    bool blocked(const core::Vec2& p) const;

private:
    const NavigatorParams& params_;
    bool social_in_plan_;
    costmap::Costmap2D static_map_;
    std::shared_ptr<costmap::SocialLayer> social_local_;  // owned with local_ (its last layer)
    costmap::NavigationCostmap global_;
    costmap::NavigationCostmap local_;
    costmap::SocialLayer social_plan_;
    costmap::Costmap2D plan_map_;
    std::vector<proxemics::Person> plan_people_;  // scratch: standing people drawn in the plan map
    std::vector<double> plan_radii_;
};

}  // namespace emonav::nav::detail

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/nav/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/nav/impl/costmap_stage.hpp"
#endif
