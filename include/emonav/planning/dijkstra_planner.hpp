#pragma once
/// \file
/// The global planner: an exact Dijkstra (or A*) search over the 8-connected graph of a costmap's
/// traversable cells, with navfn's cost model, followed by cost-bounded any-angle smoothing.
///
/// Cost model (navfn, navigation: navfn/src/navfn.cpp `setCostmap`): a traversable cell with costmap value v
/// has the traversal cost c(v) = neutral_cost + cost_factor * v per cell of length (navfn truncates this to an
/// integer; emonav keeps the exact real value). Traversable unknown cells (255, with allow_unknown) cost
/// `unknown_cost` per cell (navfn: 253). Lethal (254) and inscribed (253) cells are never traversable.
/// The cost of a path is the line integral of c along it, with c constant over each cell. On the graph,
/// an edge between the centres of neighbouring cells a and b has exactly that integral:
/// len * (c(a) + c(b)) / 2 with len = 1 (orthogonal) or sqrt(2) (diagonal) in cells. Costs are thus in
/// navfn's potential units (cost per cell times cells; 50 per free cell travelled with the defaults).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "emonav/core/detail/large_page_allocator.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/planning/path.hpp"

namespace emonav::planning {

/// The outcome of a global plan. Only `ok` carries a path.
enum class PlanStatus {
    ok,                 ///< a path was found (to the goal, or to the nearest reachable cell within tolerance)
    start_off_map,      ///< the start position lies outside the costmap
    goal_off_map,       ///< the goal position lies outside the costmap
    start_in_obstacle,  ///< the start cell is not traversable (lethal, inscribed, or unknown when not allowed)
    goal_in_obstacle,   ///< the goal cell is not traversable and no traversable cell within tolerance is reachable
    no_path,            ///< the goal is traversable but unreachable, and no cell within tolerance is reachable
    invalid_input,      ///< the costmap has no cells
};

/// A stable lower-case name of `status` ("ok", "no_path", ...), as used by the CLI's JSON output.
std::string_view to_string(PlanStatus status);

/// Parameters of DijkstraPlanner. Every field has a default from navfn / Nav2 or, when emonav's own, says so.
struct DijkstraParams {
    /// Cost of travelling one cell through free space [cost/cell]. navfn COST_NEUTRAL = 50.
    double neutral_cost = 50.0;
    /// Weight of the costmap value in the traversal cost [cost/cell per costmap unit]. navfn COST_FACTOR = 0.8.
    double cost_factor = 0.8;
    /// Whether unknown cells (255) are traversable. navfn / Nav2 allow_unknown = true.
    bool allow_unknown = true;
    /// Traversal cost of an unknown cell when allowed [cost/cell]. navfn maps NO_INFORMATION to 253.
    double unknown_cost = 253.0;
    /// Goal tolerance [m]: when the goal cell is not reachable, plan to the reachable traversable cell whose
    /// centre is nearest to the goal and at most this far from it. ROS 1 navfn default_tolerance = 0.0
    /// (Nav2 uses 0.5). navfn searches a square window; emonav uses a disc.
    double tolerance_m = 0.0;
    /// A* with the admissible, consistent octile heuristic (octile distance times the cheapest cell cost):
    /// returns the same optimal cost as Dijkstra while expanding far fewer cells (about 10x fewer corner to
    /// corner on the navfn benchmark grid). Nav2 use_astar = false.
    bool use_astar = false;
    /// Whether a diagonal move may pass between two non-traversable orthogonal neighbours' corners. emonav's
    /// choice: false (a diagonal move needs both orthogonal neighbours traversable), so that no path ever
    /// touches a non-traversable cell, not even at a corner.
    bool allow_corner_cutting = false;
    /// Any-angle smoothing of the optimal cell path by line of sight (emonav's own; true). A shortcut is taken
    /// only when its straight segment crosses traversable cells only and its cost integral is at most
    /// (1 + smoothing_cost_tolerance) times the cost of the cell path it replaces.
    bool smooth_path = true;
    /// Relative cost increase a shortcut may cause [1]. emonav default 0: smoothing never increases the cost.
    double smoothing_cost_tolerance = 0.0;
    /// Maximum spacing of the output poses along the path [cells]; 0 keeps only the corner vertices.
    /// emonav default 1 cell (a dense path for a local planner to follow).
    double pose_spacing_cells = 1.0;

    /// Throws emonav::Error naming the field and value when a field is not finite or out of range:
    /// neutral_cost > 0, cost_factor >= 0, unknown_cost > 0, tolerance_m >= 0, smoothing_cost_tolerance >= 0,
    /// pose_spacing_cells >= 0.
    void validate() const;
};

/// The result of DijkstraPlanner::plan. Caller-owned; reusing one object across plans reuses the path storage.
struct PlanResult {
    PlanStatus status = PlanStatus::no_path;
    /// World-frame poses [m, rad] from the start position to the goal position (or to the centre of the cell
    /// chosen within tolerance). Yaw follows the direction of travel; the last pose takes the goal's yaw.
    /// Empty unless status == ok.
    Path path;
    /// Length of `path` [m].
    double length_m = 0.0;
    /// The optimum of the search: the minimum cost of an 8-connected cell path from the start cell's centre
    /// to the end cell's centre [cost units, see file comment], summed in double precision along the cell path
    /// found. Equal to a textbook Dijkstra over the same graph up to floating-point rounding (tested to 1e-9
    /// relative; never below it by more than 1e-12 relative).
    double cost = 0.0;
    /// The cost integral along the returned (smoothed) path, from the start position to its end [cost units].
    /// At most `cost` plus the two end pieces inside the start and goal cells (with smoothing_cost_tolerance 0).
    double path_cost = 0.0;
    /// The cell where the path ends (the goal cell, or the one chosen within tolerance).
    costmap::Cell end_cell{};
    /// Cells expanded (taken from the queue and relaxed) by the search; in A* mode a cell improved after its
    /// expansion counts again.
    std::size_t expanded = 0;
    /// Wall time of the whole plan() call [ms].
    double time_ms = 0.0;
};

/// An exact global planner on a costmap (see the file comment for the cost model).
///
/// Dijkstra runs from the start cell with a bucket queue of width equal to the smallest edge cost
/// (Dinitz's bucket rule): every cell taken from the current bucket already has its final, exact potential,
/// so no heap is needed and no cell is ever dropped; the buckets grow with the wavefront (no fixed-size
/// buffers, no cycle limit). The search stops when the goal is expanded. A* mode uses the same bucket queue
/// keyed by g + h (octile heuristic times the cheapest cell cost), label-correcting inside a bucket, and stops
/// once no queued cell can still improve the goal, so it returns the same optimal cost.
///
/// All scratch buffers (potentials, the padded cost grid, queues, path buffers) live in the planner and are
/// reused: after the first plan on a map of a given size, plan(costmap, start, goal, result) allocates only
/// when a queue or the path needs more room than any earlier plan. Not thread-safe: use one planner per thread.
class DijkstraPlanner {
public:
    /// Throws emonav::Error when `params` are invalid (see DijkstraParams::validate).
    explicit DijkstraPlanner(const DijkstraParams& params = {});

    const DijkstraParams& params() const { return params_; }
    /// Replaces the parameters. Throws emonav::Error (and keeps the old ones) when `params` are invalid.
    void set_params(const DijkstraParams& params);

    /// Plans from `start` to `goal` (world frame, map `costmap`'s frame) into `result` (overwritten).
    /// Throws emonav::Error when a pose is not finite (NaN or infinite x, y or yaw); every other outcome is
    /// a status value.
    void plan(const costmap::Costmap2D& costmap, const core::Pose2& start, const core::Pose2& goal, PlanResult& result);
    /// As above, returning a new result.
    PlanResult plan(const costmap::Costmap2D& costmap, const core::Pose2& start, const core::Pose2& goal);

    /// The potential (cost from the start cell's centre) of cell (mx, my) after the last plan; +infinity when
    /// the cell was not reached, is off the last plan's map, or no plan has run. Cells expanded before the
    /// search stopped hold their exact optimum; cells only reached hold an upper bound.
    double potential(unsigned mx, unsigned my) const;

    /// The cost integral [cost units] of the polyline `from` -> path.poses[first] -> ... -> the last pose over
    /// `costmap` with this planner's cost model (as PlanResult::path_cost), or +infinity when the polyline
    /// crosses a non-traversable cell or leaves the map, or `first` is past the end. For comparing a path
    /// kept from an earlier plan with a new one. Does not allocate.
    double path_cost(const costmap::Costmap2D& costmap, const core::Vec2& from, const Path& path,
                     std::size_t first = 0) const;

    /// The traversal cost c [cost/cell] of a costmap value under the current parameters, or a negative
    /// value when the value is not traversable.
    double cell_cost(std::uint8_t value) const { return cost_lut_[value]; }

private:
    void rebuild_lut();
    void prepare_grid(const costmap::Costmap2D& costmap);
    bool search_dijkstra(std::size_t start, std::size_t goal, bool stop_at_goal);
    bool search_astar(std::size_t start, std::size_t goal);
    void extract_cell_path(std::size_t end);
    void build_path(const costmap::Costmap2D& costmap, const core::Pose2& start, const core::Pose2& goal,
                    const core::Vec2& end_point, PlanResult& result);

    /// Potentials are double precision: every expanded cell holds its exact optimum to rounding (1e-12).
    using Potential = double;
    struct BucketEntry {
        std::uint32_t key;   ///< 32-bit fold of the potential when pushed (stale entries no longer match;
                             ///< a rare false match only repeats an expansion, which is harmless)
        std::uint32_t cell;  ///< padded index
    };

    DijkstraParams params_;
    double cost_lut_[256] = {};       ///< c per costmap value, < 0 when not traversable
    double half_cost_lut_[256] = {};  ///< c / 2, < 0 when not traversable
    Potential half_f_[256] = {};      ///< c / 2 as used by the search, < 0 when not traversable
    double min_cell_cost_ = 50.0;
    double max_cell_cost_ = 50.0;

    // Per-map scratch, sized (size_x + 2) * (size_y + 2) with a non-traversable border.
    unsigned nx_ = 0, ny_ = 0;  ///< size of the last map [cells]
    std::size_t stride_ = 0;    ///< padded row length
    template <typename T>
    using LargeVector = std::vector<T, core::detail::LargePageAllocator<T>>;
    /// Both per-map grids in one block: the padded potentials (cells_ of them), then the padded copy of the
    /// costmap values (cells_ bytes, border lethal), rounded up to whole Potentials. One block puts the
    /// value grid on the potentials' huge pages: on its own, a 1000 x 1000 map's grid (0.96 MiB) is under
    /// the allocator's 1 MiB threshold, and its first touch cost 245 page faults (3-7 ms) in a first plan.
    LargeVector<Potential> scratch_;
    std::size_t cells_ = 0;  ///< padded cell count of the last map
    Potential* potential_data() { return scratch_.data(); }
    const Potential* potential_data() const { return scratch_.data(); }
    /// The grid's bytes, read and written as unsigned char (which may alias the block's doubles).
    std::uint8_t* grid_data() { return reinterpret_cast<std::uint8_t*>(scratch_.data() + cells_); }
    const std::uint8_t* grid_data() const { return reinterpret_cast<const std::uint8_t*>(scratch_.data() + cells_); }
    /// Dijkstra's ring of buckets: padded cell indices, one live entry per cell and bucket (see
    /// search_dijkstra).
    std::vector<std::vector<std::uint32_t>> dial_buckets_;
    std::vector<std::vector<BucketEntry>> buckets_;  ///< A*'s ring of buckets
    std::size_t goal_x_ = 0, goal_y_ = 0;            ///< A* target (padded coordinates)
    std::size_t expanded_ = 0;
    bool have_potentials_ = false;

    // Path scratch.
    std::vector<std::uint32_t> cell_path_;  ///< padded indices, start first
    std::vector<core::Vec2> points_;        ///< polyline vertices [m]
    std::vector<double> prefix_cost_;       ///< cost integral from the first vertex to each
    std::vector<core::Vec2> smooth_;        ///< smoothed vertices [m]
    std::vector<double> smooth_prefix_;
    std::vector<std::uint32_t> candidates_;  ///< padded cells within tolerance, nearest first
};

}  // namespace emonav::planning

// The definitions, inline unless EMONAV_COMPILED (emonav/core/inline.hpp): include/emonav/planning/impl/.
#if !defined(EMONAV_COMPILED)
#include "emonav/planning/impl/dijkstra_path.hpp"
#include "emonav/planning/impl/dijkstra_planner.hpp"
#endif
