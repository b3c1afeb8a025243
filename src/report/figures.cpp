// Paper figures as SVG: paths over the costmap with zones (Fig. 2) and SII over time (Fig. 3).
#include "emonav/report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/report/palette.hpp"
#include "emonav/report/svg.hpp"
#include "label_layout.hpp"

namespace emonav::report {
namespace {

const char* const kPalette[] = {palette::black,  palette::blue,           palette::vermillion, palette::bluish_green,
                                palette::orange, palette::reddish_purple, palette::sky_blue};

std::string palette_colour(std::size_t i) { return kPalette[i % (sizeof kPalette / sizeof kPalette[0])]; }

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` ticks over `span`.
double tick_step(double span, int target) {
    const double raw = span / std::max(1, target);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

std::string tick_label(double v, double step) {
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    return svg_number(v, std::max(0, decimals));
}

/// World -> pixel mapping with a y flip; equal scale when `equal` is set.
struct Frame {
    double x0, x1, y0, y1;   // world box
    double left, top, w, h;  // plot area [px]
    double sx, sy;
    double px(double x) const { return left + (x - x0) * sx; }
    double py(double y) const { return top + h - (y - y0) * sy; }
};

/// The plot area inside `st` leaving `right_px` extra room on the right (threshold labels).
Frame make_frame(double x0, double x1, double y0, double y1, const FigureStyle& st, bool equal, double right_px = 0.0) {
    Frame f{x0,
            x1,
            y0,
            y1,
            st.margin_px,
            st.margin_px * 0.75,
            st.width_px - 1.75 * st.margin_px - right_px,
            st.height_px - 1.75 * st.margin_px,
            1.0,
            1.0};
    f.sx = f.w / (x1 - x0);
    f.sy = f.h / (y1 - y0);
    if (equal) {
        const double s = std::min(f.sx, f.sy);
        f.sx = f.sy = s;
        f.w = (x1 - x0) * s;
        f.h = (y1 - y0) * s;
    }
    return f;
}

constexpr double kAxisBand = 46.0;  // [px] below the plot: tick labels and the axis label

void draw_axes(SvgDocument& svg, const Frame& f, const std::string& xlabel, const std::string& ylabel) {
    const SvgStyle axis{"none", "black", 1.0, "", 1.0};
    const SvgStyle grid{"none", "#dddddd", 0.5, "", 1.0};
    svg.open_group("axes");
    svg.rect(f.left, f.top, f.w, f.h, axis);
    const double xs = tick_step(f.x1 - f.x0, 8), ys = tick_step(f.y1 - f.y0, 6);
    for (double x = std::ceil(f.x0 / xs - 1e-9) * xs; x <= f.x1 + 1e-9 * xs; x += xs) {
        svg.line(f.px(x), f.top + f.h, f.px(x), f.top + f.h + 5.0, axis);
        svg.text(f.px(x), f.top + f.h + 18.0, tick_label(x, xs), 11.0, "middle");
    }
    for (double y = std::ceil(f.y0 / ys - 1e-9) * ys; y <= f.y1 + 1e-9 * ys; y += ys) {
        svg.line(f.left - 5.0, f.py(y), f.left, f.py(y), axis);
        svg.line(f.left, f.py(y), f.left + f.w, f.py(y), grid);
        svg.text(f.left - 8.0, f.py(y) + 4.0, tick_label(y, ys), 11.0, "end");
    }
    svg.text(f.left + 0.5 * f.w, f.top + f.h + 38.0, xlabel, 13.0, "middle");
    svg.text(14.0, f.top + 0.5 * f.h - 8.0, ylabel, 13.0, "start");
    svg.close_group();
}

struct LegendEntry {
    enum Kind { line, dashed, dashed_circle, filled_circle, dot, square, cross, dashdot, dotted_circle } kind;
    std::string colour;
    std::string label;
};

/// Where the legend's entries go: rows below the plot, as many entries per row as fit in `width`.
struct LegendLayout {
    struct Slot {
        double x, y;  // [px] the entry's top-left corner
    };
    std::vector<Slot> slots;
    double height = 0.0;  // [px]
};

constexpr double kLegendRow = 18.0, kLegendFont = 11.0;

double legend_entry_width(const LegendEntry& e) { return 32.0 + detail::text_width(e.label, kLegendFont) + 14.0; }

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, double left, double top, double width) {
    LegendLayout out;
    double x = left, y = top;
    for (const LegendEntry& e : entries) {
        const double w = legend_entry_width(e);
        if (x > left && x + w > left + width) {
            x = left;
            y += kLegendRow;
        }
        out.slots.push_back({x, y});
        x += w;
    }
    out.height = entries.empty() ? 0.0 : y - top + kLegendRow + 6.0;
    return out;
}

void draw_legend(SvgDocument& svg, const std::vector<LegendEntry>& entries, const LegendLayout& layout) {
    if (entries.empty()) return;
    svg.open_group("legend");
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const LegendEntry& e = entries[i];
        const double cx = layout.slots[i].x + 14.0, cy = layout.slots[i].y + 0.5 * kLegendRow;
        switch (e.kind) {
            case LegendEntry::line: svg.line(cx - 10, cy, cx + 10, cy, SvgStyle{"none", e.colour, 2.0, "", 1.0}); break;
            case LegendEntry::dashed:
                svg.line(cx - 10, cy, cx + 10, cy, SvgStyle{"none", e.colour, 1.5, "6,4", 1.0});
                break;
            case LegendEntry::dashdot:
                svg.line(cx - 10, cy, cx + 10, cy, SvgStyle{"none", e.colour, 1.5, "8,3,2,3", 1.0});
                break;
            case LegendEntry::dashed_circle:
                svg.circle(cx, cy, 6.0, SvgStyle{"none", e.colour, 1.5, "4,3", 1.0});
                break;
            case LegendEntry::dotted_circle:
                svg.circle(cx, cy, 6.0, SvgStyle{"none", e.colour, 1.2, "1.5,2", 1.0});
                break;
            case LegendEntry::filled_circle:
                svg.circle(cx, cy, 6.0, SvgStyle{e.colour, "none", 1.0, "", 0.2});
                svg.circle(cx, cy, 6.0, SvgStyle{"none", e.colour, 1.5, "", 1.0});
                break;
            case LegendEntry::dot: svg.circle(cx, cy, 3.5, SvgStyle{e.colour, "none", 1.0, "", 1.0}); break;
            case LegendEntry::square: svg.rect(cx - 5, cy - 5, 10, 10, SvgStyle{e.colour, "none", 1.0, "", 1.0}); break;
            case LegendEntry::cross:
                svg.line(cx - 5, cy - 5, cx + 5, cy + 5, SvgStyle{"none", e.colour, 2.5, "", 1.0});
                svg.line(cx - 5, cy + 5, cx + 5, cy - 5, SvgStyle{"none", e.colour, 2.5, "", 1.0});
                break;
        }
        svg.text(layout.slots[i].x + 30.0, cy + 4.0, e.label, kLegendFont);
    }
    svg.close_group();
}

void draw_costmap(SvgDocument& svg, const Frame& f, const costmap::Costmap2D& map) {
    // Buckets: 0 free (not drawn), 1 low (1..126), 2 high (127..252), 3 inscribed/lethal, 4 unknown.
    auto bucket = [](std::uint8_t c) {
        if (c == costmap::cost::free_space) return 0;
        if (c == costmap::cost::unknown) return 4;
        if (c >= costmap::cost::inscribed) return 3;
        return c < 127 ? 1 : 2;
    };
    const char* fills[] = {"", "#e4e4e4", "#b0b0b0", "#303030", "#f2f2f8"};
    const double res = map.resolution();
    svg.open_group("costmap");
    for (unsigned my = 0; my < map.size_y(); ++my) {
        unsigned mx = 0;
        while (mx < map.size_x()) {
            const int b = bucket(map.cost(mx, my));
            unsigned end = mx + 1;
            while (end < map.size_x() && bucket(map.cost(end, my)) == b) ++end;
            if (b != 0) {
                const double wx = map.origin().x() + mx * res, wy = map.origin().y() + my * res;
                svg.rect(f.px(wx), f.py(wy + res), (end - mx) * res * f.sx, res * f.sy,
                         SvgStyle{fills[b], "none", 1.0, "", 1.0});
            }
            mx = end;
        }
    }
    svg.close_group();
}

void check_point(const core::Vec2& p, const char* what) {
    require(p.allFinite(), "paths_figure_svg", what, p.transpose(), "must be finite");
}

}  // namespace

void FigureStyle::validate() const {
    require(std::isfinite(width_px) && width_px > 0.0, "FigureStyle", "width_px", width_px, "must be finite and > 0");
    require(std::isfinite(height_px) && height_px > 0.0, "FigureStyle", "height_px", height_px,
            "must be finite and > 0");
    require(std::isfinite(margin_px) && margin_px >= 0.0 && 2.0 * margin_px < std::min(width_px, height_px),
            "FigureStyle", "margin_px", margin_px, "must be >= 0 and leave room for the plot");
}

namespace {

/// The world box the paths figure shows: the costmap, every path, zone, encounter, start and goal.
struct Extent {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    void grow(const core::Vec2& p, double r) {
        x0 = std::min(x0, p.x() - r);
        x1 = std::max(x1, p.x() + r);
        y0 = std::min(y0, p.y() - r);
        y1 = std::max(y1, p.y() + r);
    }
};

Extent paths_extent(const PathsFigureInput& in) {
    Extent e;
    if (in.costmap && in.costmap->cell_count() > 0) {
        e.grow(in.costmap->origin(), 0.0);
        e.grow(in.costmap->origin() + core::Vec2(in.costmap->size_x_m(), in.costmap->size_y_m()), 0.0);
    }
    for (const FigurePath& p : in.paths)
        for (const core::Vec2& q : p.points) {
            check_point(q, "path point");
            e.grow(q, 0.0);
        }
    for (const FigurePerson& p : in.people) {
        check_point(p.position, "person position");
        require(std::isfinite(p.true_radius) && p.true_radius >= 0.0, "paths_figure_svg", "true_radius", p.true_radius,
                "must be finite and >= 0");
        require(std::isfinite(p.planned_radius), "paths_figure_svg", "planned_radius", p.planned_radius,
                "must be finite");
        e.grow(p.position, std::max(p.true_radius, p.planned_radius));
        if (p.has_encounter) {
            check_point(p.encounter_robot, "encounter_robot");
            require(std::isfinite(p.encounter_t), "paths_figure_svg", "encounter_t", p.encounter_t, "must be finite");
            e.grow(p.encounter_robot, in.robot_radius);
        }
    }
    require(std::isfinite(in.robot_radius) && in.robot_radius > 0.0, "paths_figure_svg", "robot_radius",
            in.robot_radius, "must be finite and > 0");
    if (in.has_start) {
        check_point(in.start, "start");
        e.grow(in.start, 0.2);
    }
    if (in.has_goal) {
        check_point(in.goal, "goal");
        e.grow(in.goal, 0.2);
    }
    if (!(e.x1 > e.x0)) {
        e.x0 = (std::isfinite(e.x0) ? e.x0 : 0.0) - 0.5;
        e.x1 = e.x0 + 1.0;
    }
    if (!(e.y1 > e.y0)) {
        e.y0 = (std::isfinite(e.y0) ? e.y0 : 0.0) - 0.5;
        e.y1 = e.y0 + 1.0;
    }
    return e;
}

std::string person_colour(const FigurePerson& p) { return p.colour.empty() ? palette::grey : p.colour; }

void draw_zones(SvgDocument& svg, const Frame& f, const std::vector<FigurePerson>& people) {
    svg.open_group("zones");
    for (const FigurePerson& p : people) {
        const std::string c = person_colour(p);
        const double x = f.px(p.position.x()), y = f.py(p.position.y());
        if (p.true_radius > 0.0) {
            svg.circle(x, y, p.true_radius * f.sx, SvgStyle{c, "none", 1.0, "", 0.16});
            svg.circle(x, y, p.true_radius * f.sx, SvgStyle{"none", c, 1.5, "", 1.0});
        }
        if (p.planned_radius > 0.0)
            svg.circle(x, y, p.planned_radius * f.sx, SvgStyle{"none", palette::planned_zone, 1.5, "6,4", 1.0});
    }
    svg.close_group();
}

void draw_paths(SvgDocument& svg, const Frame& f, const std::vector<FigurePath>& paths) {
    svg.open_group("paths");
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const FigurePath& p = paths[i];
        const std::string colour = p.colour.empty() ? palette_colour(i) : p.colour;
        std::vector<core::Vec2> px;
        px.reserve(p.points.size());
        for (const core::Vec2& q : p.points) px.emplace_back(f.px(q.x()), f.py(q.y()));
        svg.polyline(px, SvgStyle{"none", colour, 2.0, "", 1.0});
    }
    svg.close_group();
}

/// The people's dots and encounters, their markers blocked in `layout`.
void draw_people(SvgDocument& svg, const Frame& f, const PathsFigureInput& in, detail::LabelLayout& layout) {
    svg.open_group("people");
    for (const FigurePerson& p : in.people) {
        const double x = f.px(p.position.x()), y = f.py(p.position.y());
        if (p.has_encounter) {
            const double rx = f.px(p.encounter_robot.x()), ry = f.py(p.encounter_robot.y()), r = in.robot_radius * f.sx;
            svg.line(rx, ry, x, y, SvgStyle{"none", palette::robot, 1.0, "1.5,2.5", 1.0});
            svg.circle(rx, ry, r, SvgStyle{"none", palette::robot, 1.2, "1.5,2", 1.0});
            layout.block({rx - r, ry - r, rx + r, ry + r});
        }
        svg.circle(x, y, 4.0, SvgStyle{person_colour(p), "none", 1.0, "", 1.0});
        layout.block({x - 4.0, y - 4.0, x + 4.0, y + 4.0});
    }
    svg.close_group();
}

/// Person labels and encounter times, each where it overlaps no marker and no other label.
void draw_labels(SvgDocument& svg, const Frame& f, const PathsFigureInput& in, detail::LabelLayout& layout) {
    constexpr double font = 11.0, height = 13.0;
    svg.open_group("labels");
    for (const FigurePerson& p : in.people) {
        if (!p.label.empty()) {
            const detail::Box b = layout.place(f.px(p.position.x()), f.py(p.position.y()), 4.0,
                                               detail::text_width(p.label, font), height);
            svg.text(b.x0, b.y1 - 3.0, p.label, font);
        }
        if (p.has_encounter) {
            const std::string t = svg_number(p.encounter_t, 1) + " s";
            const detail::Box b = layout.place(f.px(p.encounter_robot.x()), f.py(p.encounter_robot.y()),
                                               in.robot_radius * f.sx, detail::text_width(t, font), height);
            svg.text(b.x0, b.y1 - 3.0, t, font);
        }
    }
    svg.close_group();
}

}  // namespace

std::string paths_figure_svg(const PathsFigureInput& in, const FigureStyle& style) {
    style.validate();
    const Extent e = paths_extent(in);
    const double pad = 0.03 * std::max(e.x1 - e.x0, e.y1 - e.y0);
    const Frame f = make_frame(e.x0 - pad, e.x1 + pad, e.y0 - pad, e.y1 + pad, style, true);

    std::vector<LegendEntry> legend;
    const bool any_encounter =
        std::any_of(in.people.begin(), in.people.end(), [](const FigurePerson& p) { return p.has_encounter; });
    const bool any_planned =
        std::any_of(in.people.begin(), in.people.end(), [](const FigurePerson& p) { return p.planned_radius > 0.0; });

    // The legend's entries, in drawing order (paths first, then people and markers).
    for (std::size_t i = 0; i < in.paths.size(); ++i) {
        const FigurePath& p = in.paths[i];
        legend.push_back({LegendEntry::line, p.colour.empty() ? palette_colour(i) : p.colour,
                          p.label.empty() ? "path " + std::to_string(i + 1) : p.label});
    }
    if (!in.people.empty()) {
        std::vector<std::string> colours;
        for (const FigurePerson& p : in.people)
            if (std::find(colours.begin(), colours.end(), person_colour(p)) == colours.end())
                colours.push_back(person_colour(p));
        legend.push_back({LegendEntry::filled_circle, colours.size() == 1 ? colours.front() : palette::grey,
                          colours.size() == 1 ? "true personal zone" : "true personal zone (colour: emotion)"});
        if (any_planned)
            legend.push_back({LegendEntry::dashed_circle, palette::planned_zone, "zone used by the robot"});
        if (any_encounter)
            legend.push_back({LegendEntry::dotted_circle, palette::robot, "robot at the closest approach"});
    }
    if (in.has_start) legend.push_back({LegendEntry::square, palette::start, "start"});
    if (in.has_goal) legend.push_back({LegendEntry::cross, palette::goal, "goal"});
    const double legend_top = f.top + f.h + kAxisBand;
    const LegendLayout legend_layout =
        layout_legend(legend, f.left, legend_top, style.width_px - 1.75 * style.margin_px);
    const double height = legend_top + legend_layout.height + 4.0;

    SvgDocument svg(style.width_px, height);
    svg.rect(0, 0, style.width_px, height, SvgStyle{"white", "none", 1.0, "", 1.0});
    if (!in.title.empty()) svg.text(style.width_px / 2.0, 20.0, in.title, 15.0, "middle");
    if (in.costmap && in.costmap->cell_count() > 0) draw_costmap(svg, f, *in.costmap);
    draw_zones(svg, f, in.people);
    draw_paths(svg, f, in.paths);
    detail::LabelLayout layout({f.left, f.top, f.left + f.w, f.top + f.h});
    draw_people(svg, f, in, layout);
    if (in.has_start) {
        const double sx = f.px(in.start.x()), sy = f.py(in.start.y());
        svg.rect(sx - 6.0, sy - 6.0, 12.0, 12.0, SvgStyle{palette::start, "none", 1.0, "", 1.0});
        layout.block({sx - 6.0, sy - 6.0, sx + 6.0, sy + 6.0});
    }
    if (in.has_goal) {
        const double gx = f.px(in.goal.x()), gy = f.py(in.goal.y());
        svg.line(gx - 7, gy - 7, gx + 7, gy + 7, SvgStyle{"none", palette::goal, 3.0, "", 1.0});
        svg.line(gx - 7, gy + 7, gx + 7, gy - 7, SvgStyle{"none", palette::goal, 3.0, "", 1.0});
        layout.block({gx - 7.0, gy - 7.0, gx + 7.0, gy + 7.0});
    }
    draw_labels(svg, f, in, layout);
    draw_axes(svg, f, "x [m]", "y [m]");
    draw_legend(svg, legend, legend_layout);
    return svg.str();
}

std::string sii_figure_svg(const std::vector<SiiCurve>& curves, double comfort_threshold, double safety_threshold,
                           const std::string& title, const FigureStyle& style) {
    style.validate();
    require(std::isfinite(comfort_threshold) && comfort_threshold >= 0.0 && comfort_threshold <= 1.0, "sii_figure_svg",
            "comfort_threshold", comfort_threshold, "must lie in [0, 1]");
    require(std::isfinite(safety_threshold) && safety_threshold >= 0.0 && safety_threshold <= 1.0, "sii_figure_svg",
            "safety_threshold", safety_threshold, "must lie in [0, 1]");
    double t0 = INFINITY, t1 = -INFINITY;
    for (const SiiCurve& c : curves) {
        require(c.t.size() == c.sii.size(), "sii_figure_svg", "curve " + c.label + " sizes", c.t.size(),
                "t and sii must have the same length");
        for (std::size_t i = 0; i < c.t.size(); ++i) {
            require(std::isfinite(c.t[i]), "sii_figure_svg", "t", c.t[i], "must be finite");
            require(std::isfinite(c.sii[i]), "sii_figure_svg", "sii", c.sii[i], "must be finite");
            t0 = std::min(t0, c.t[i]);
            t1 = std::max(t1, c.t[i]);
        }
    }
    if (!(t1 > t0)) {
        t0 = std::isfinite(t0) ? t0 : 0.0;
        t1 = t0 + 1.0;
    }
    const std::string comfort_label = "comfort " + svg_number(comfort_threshold, 3);
    const std::string safety_label = "safety " + svg_number(safety_threshold, 3);
    const double right =
        8.0 + detail::text_width(comfort_label.size() > safety_label.size() ? comfort_label : safety_label, 10.0);
    const Frame f = make_frame(t0, t1, 0.0, 1.0, style, false, right);

    std::vector<LegendEntry> legend;
    legend.push_back({LegendEntry::dashed, palette::comfort, "comfort threshold " + svg_number(comfort_threshold, 3)});
    legend.push_back({LegendEntry::dashdot, palette::safety, "safety threshold " + svg_number(safety_threshold, 3)});
    for (std::size_t i = 0; i < curves.size(); ++i)
        legend.push_back({LegendEntry::line, curves[i].colour.empty() ? palette_colour(i) : curves[i].colour,
                          curves[i].label.empty() ? "SII " + std::to_string(i + 1) : curves[i].label});
    const double legend_top = f.top + f.h + kAxisBand;
    const LegendLayout legend_layout =
        layout_legend(legend, f.left, legend_top, style.width_px - 1.75 * style.margin_px);
    const double height = legend_top + legend_layout.height + 4.0;

    SvgDocument svg(style.width_px, height);
    svg.rect(0, 0, style.width_px, height, SvgStyle{"white", "none", 1.0, "", 1.0});
    if (!title.empty()) svg.text(style.width_px / 2.0, 20.0, title, 15.0, "middle");
    svg.open_group("thresholds");
    // Labelled in the right margin, outside the data; nudged apart when the thresholds are close.
    const double cy = f.py(comfort_threshold), sy = f.py(safety_threshold);
    const double gap = 12.0, mid = 0.5 * (cy + sy);
    const double cly = std::abs(cy - sy) >= gap ? cy : (cy >= sy ? mid + 0.5 * gap : mid - 0.5 * gap);
    const double sly = std::abs(cy - sy) >= gap ? sy : (cy >= sy ? mid - 0.5 * gap : mid + 0.5 * gap);
    svg.line(f.left, cy, f.left + f.w, cy, SvgStyle{"none", palette::comfort, 1.5, "6,4", 1.0});
    svg.text(f.left + f.w + 4.0, cly + 3.5, comfort_label, 10.0, "start", palette::comfort);
    svg.line(f.left, sy, f.left + f.w, sy, SvgStyle{"none", palette::safety, 1.5, "8,3,2,3", 1.0});
    svg.text(f.left + f.w + 4.0, sly + 3.5, safety_label, 10.0, "start", palette::safety);
    svg.close_group();
    svg.open_group("curves");
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const SiiCurve& c = curves[i];
        const std::string colour = c.colour.empty() ? palette_colour(i) : c.colour;
        std::vector<core::Vec2> px;
        px.reserve(c.t.size());
        for (std::size_t k = 0; k < c.t.size(); ++k)
            px.emplace_back(f.px(c.t[k]), f.py(std::clamp(c.sii[k], 0.0, 1.0)));
        svg.polyline(px, SvgStyle{"none", colour, 2.0, "", 1.0});
    }
    svg.close_group();
    draw_axes(svg, f, "time [s]", "SII");
    draw_legend(svg, legend, legend_layout);
    return svg.str();
}

std::string sii_figure_svg(const std::vector<metrics::SiiSample>& series, double comfort_threshold,
                           double safety_threshold, const std::string& title, const FigureStyle& style) {
    SiiCurve a{"SII, true personal distance", {}, {}, palette::black};
    SiiCurve b{"SII, fixed d_c", {}, {}, palette::sky_blue};
    for (const metrics::SiiSample& s : series) {
        a.t.push_back(s.t);
        a.sii.push_back(s.sii_true);
        b.t.push_back(s.t);
        b.sii.push_back(s.sii_fixed);
    }
    return sii_figure_svg({a, b}, comfort_threshold, safety_threshold, title, style);
}

void write_text_file(const std::string& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw field_error(path, "file", path, "cannot open for writing");
    out << content;
    out.flush();
    if (!out) throw field_error(path, "file", path, "write failed");
}

}  // namespace emonav::report
