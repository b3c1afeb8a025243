#pragma once
/// \file
/// A global path: poses in the map frame from start to goal.

#include <cstddef>
#include <vector>

#include "emonav/core/geometry.hpp"

namespace emonav::planning {

/// A sequence of poses in the map frame [m, rad], start first. Yaw follows the direction of travel
/// unless a planner documents otherwise.
struct Path {
    std::vector<core::Pose2> poses;

    bool empty() const { return poses.empty(); }
    std::size_t size() const { return poses.size(); }
    /// Sum of the straight segment lengths [m].
    double length() const {
        double total = 0.0;
        for (std::size_t i = 1; i < poses.size(); ++i) total += (poses[i].position - poses[i - 1].position).norm();
        return total;
    }
};

}  // namespace emonav::planning
