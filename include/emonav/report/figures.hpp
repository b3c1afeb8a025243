#pragma once
/// \file
/// The paper's figures as SVG text: robot paths over the costmap with each person's true and planned
/// zones (Fig. 2), and the SII over time against its thresholds (Fig. 3). Inputs are plain data, so any
/// caller (the simulator, a user's log evaluation) can draw them. Output is deterministic.

#include <string>
#include <vector>

#include "emonav/core/footprint.hpp"
#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/metrics/episode.hpp"

namespace emonav::report {

/// Canvas size of a figure. The legend goes below the plot, never over the data: the canvas grows by its
/// rows. The paths figure, drawn at equal scale, also shrinks its height to the plot it needs.
struct FigureStyle {
    double width_px = 720.0;   ///< [px]
    double height_px = 540.0;  ///< [px] without the legend rows
    double margin_px = 56.0;   ///< [px] room for axes and labels around the plot
    /// Throws emonav::Error naming "FigureStyle" unless sizes are finite, > 0 and the margins leave room.
    void validate() const;
};

/// One path [m], map frame (the robot's, or a walker's). An empty colour takes the next palette colour.
struct FigurePath {
    std::string label;
    std::vector<core::Vec2> points;
    std::string colour;
};

/// One person: where the zones are drawn [m], TRUE zone radius [m] (filled circle, solid edge) and the
/// radius the robot planned with [m] (dashed circle; <= 0 draws none). For a walker, draw them at the moment
/// of closest approach and set the encounter, so the figure says when and where the robot passed.
struct FigurePerson {
    core::Vec2 position = core::Vec2::Zero();  ///< [m] a standing person's place, a walker's at the encounter
    double true_radius = 1.0;                  ///< [m]
    double planned_radius = 0.0;               ///< [m]
    std::string label;                         ///< placed beside the person where it overlaps nothing
    std::string colour;  ///< dot and zone colour; empty = grey (palette::emotion gives the emotion's)
    /// Draws the robot's footprint at `encounter_robot`, dotted, joined to the person, with "t s".
    bool has_encounter = false;
    core::Vec2 encounter_robot = core::Vec2::Zero();  ///< [m] the robot's position at the encounter
    double encounter_t = 0.0;                         ///< [s] the encounter's time
};

/// Everything the paths figure (paper Fig. 2) draws.
struct PathsFigureInput {
    std::string title;
    const costmap::Costmap2D* costmap = nullptr;  ///< optional background; not owned
    std::vector<FigurePath> paths;
    std::vector<FigurePerson> people;
    bool has_start = false;
    core::Vec2 start = core::Vec2::Zero();
    bool has_goal = false;
    core::Vec2 goal = core::Vec2::Zero();
    double robot_radius = core::kPepperRadius;  ///< [m] footprint drawn at encounters (Pepper, 0.30)
};

/// The paths figure: the costmap as run-length rectangles per row (lethal/inscribed dark, graded costs in
/// two grey levels, unknown pale; free space left white), paths as polylines, people as dots with their
/// true zone (filled) and planned zone (dashed), encounters (the robot's footprint at that time, dotted),
/// start (square) and goal (cross), labels placed where they overlap no marker and no other label, x/y
/// axes in metres at equal scale, and the legend below the plot. Throws emonav::Error on non-finite
/// coordinates, negative radii or an invalid style; an input with nothing to draw gives a 1 m x 1 m
/// empty plot.
std::string paths_figure_svg(const PathsFigureInput& input, const FigureStyle& style = {});

/// One SII curve: times [s] and values, same length.
struct SiiCurve {
    std::string label;
    std::vector<double> t;
    std::vector<double> sii;
    std::string colour;  ///< empty: palette
};

/// The SII-over-time figure (paper Fig. 3): curves on a 0..1 axis against time, horizontal threshold lines
/// at `comfort_threshold` (0.14, dashed) and `safety_threshold` (0.54, dash-dot) labelled in the right
/// margin, axes with ticks and labels, and the legend below the plot. Throws emonav::Error when a curve's lengths
/// differ or a value is not finite.
std::string sii_figure_svg(const std::vector<SiiCurve>& curves, double comfort_threshold = 0.14,
                           double safety_threshold = 0.54, const std::string& title = "SII over time",
                           const FigureStyle& style = {});

/// The SII figure of one recorded episode: the true-d_c curve and the fixed-d_c curve.
std::string sii_figure_svg(const std::vector<metrics::SiiSample>& series, double comfort_threshold = 0.14,
                           double safety_threshold = 0.54, const std::string& title = "SII over time",
                           const FigureStyle& style = {});

/// Writes `content` to `path`. Throws emonav::Error when the file cannot be written.
void write_text_file(const std::string& path, const std::string& content);

}  // namespace emonav::report
