// `emonav plan`: load a map_server map, inflate it for a circular robot, plan with DijkstraPlanner and print
// the result (a human summary, or one JSON object with --json).
//
// Exit codes (exit_codes.hpp): 0 a path was found; 2 the planner returned another status (off the map, in
// an obstacle, no path; the status is still printed); 1 bad input (unreadable or malformed map, unparsable
// coordinates, invalid parameters, a bad command line), with the message on stderr.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "emonav/core/error.hpp"
#include "emonav/core/footprint.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/costmap/inflation.hpp"
#include "emonav/costmap/map_io.hpp"
#include "emonav/planning/dijkstra_planner.hpp"
#include "exit_codes.hpp"

namespace emonav::cli {
namespace {

struct PlanOptions {
    std::string map;
    std::string start;
    std::string goal;
    double robot_radius = core::kPepperRadius;  // [m] Pepper's base radius (emonav's Pepper footprint)
    double inflation_radius = 0.55;             // [m] costmap_2d InflationPlugin default
    double cost_scaling = 10.0;                 // [1/m] costmap_2d InflationPlugin cost_scaling_factor default
    double tolerance = 0.0;                     // [m] navfn default_tolerance
    bool astar = false;
    bool allow_unknown = true;
    bool json = false;
};

/// Parses "X,Y" or "X,Y,YAW" (metres, radians). Throws emonav::Error naming the option otherwise.
core::Pose2 parse_pose(const std::string& text, const char* option) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            throw field_error("plan", option, text, "expected X,Y or X,Y,YAW (numbers in metres / radians)");
        }
        while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
        if (used != item.size() || !std::isfinite(v))
            throw field_error("plan", option, text, "expected X,Y or X,Y,YAW (finite numbers)");
        values.push_back(v);
    }
    if (values.size() != 2 && values.size() != 3) throw field_error("plan", option, text, "expected X,Y or X,Y,YAW");
    return core::Pose2(values[0], values[1], values.size() == 3 ? values[2] : 0.0);
}

int run_plan(const PlanOptions& o) {
    require(std::isfinite(o.robot_radius) && o.robot_radius >= 0.0, "plan", "--robot-radius", o.robot_radius,
            "must be finite and >= 0");
    require(std::isfinite(o.inflation_radius) && o.inflation_radius >= o.robot_radius, "plan", "--inflation-radius",
            o.inflation_radius, "must be finite and >= --robot-radius");
    require(std::isfinite(o.cost_scaling) && o.cost_scaling >= 0.0, "plan", "--cost-scaling", o.cost_scaling,
            "must be finite and >= 0");
    const core::Pose2 start = parse_pose(o.start, "--start");
    const core::Pose2 goal = parse_pose(o.goal, "--goal");
    planning::DijkstraParams params;
    params.tolerance_m = o.tolerance;
    params.use_astar = o.astar;
    params.allow_unknown = o.allow_unknown;
    planning::DijkstraPlanner planner(params);  // validates

    costmap::Costmap2D map = costmap::load_map(o.map);
    costmap::InflationParams inflation;
    inflation.inflation_radius = o.inflation_radius;
    inflation.cost_scaling_factor = o.cost_scaling;
    costmap::inflate(map, inflation, o.robot_radius);  // the robot radius is the inscribed radius
    const planning::PlanResult result = planner.plan(map, start, goal);

    if (o.json) {
        nlohmann::json out;
        out["status"] = std::string(planning::to_string(result.status));
        out["length_m"] = result.length_m;
        out["cost"] = result.cost;
        out["expanded"] = result.expanded;
        out["time_ms"] = result.time_ms;
        nlohmann::json path = nlohmann::json::array();
        for (const auto& p : result.path.poses) path.push_back({p.x(), p.y()});
        out["path"] = std::move(path);
        std::cout << out.dump() << "\n";
    } else {
        std::printf("status: %s\n", std::string(planning::to_string(result.status)).c_str());
        std::printf("map: %s (%u x %u cells, %.3f m/cell), robot radius %.2f m, inflation radius %.2f m\n",
                    o.map.c_str(), map.size_x(), map.size_y(), map.resolution(), o.robot_radius, o.inflation_radius);
        if (result.status == planning::PlanStatus::ok) {
            std::printf("path: %zu poses, %.3f m, cost %.1f (path integral %.1f)\n", result.path.size(),
                        result.length_m, result.cost, result.path_cost);
            const auto& end = result.path.poses.back();
            std::printf("ends at (%.3f, %.3f)\n", end.x(), end.y());
        }
        std::printf("expanded %zu cells in %.2f ms\n", result.expanded, result.time_ms);
    }
    return result.status == planning::PlanStatus::ok ? kExitOk : kExitNegative;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<PlanOptions>();
    CLI::App* cmd =
        app.add_subcommand("plan", "plan a global path on a map_server map (exit 0 path, 2 no path, 1 error)");
    cmd->add_option("--map", options->map, "map_server YAML file")->required();
    cmd->add_option("--start", options->start, "start X,Y[,YAW] in the map frame [m, rad]")->required();
    cmd->add_option("--goal", options->goal, "goal X,Y[,YAW] in the map frame [m, rad]")->required();
    cmd->add_option("--robot-radius", options->robot_radius, "robot radius: inscribed cost within it [m]")
        ->capture_default_str();
    cmd->add_option("--inflation-radius", options->inflation_radius, "inflation radius [m]")->capture_default_str();
    cmd->add_option("--cost-scaling", options->cost_scaling, "inflation cost_scaling_factor [1/m]")
        ->capture_default_str();
    cmd->add_option("--tolerance", options->tolerance, "goal tolerance [m]")->capture_default_str();
    cmd->add_flag("--astar", options->astar, "A* instead of Dijkstra (same optimal cost)");
    cmd->add_flag("--no-unknown{false}", options->allow_unknown, "treat unknown cells as obstacles");
    cmd->add_flag("--json", options->json, "print one JSON object");
    cmd->callback([options, &exit_code] { exit_code = run_plan(*options); });
}

}  // namespace emonav::cli
