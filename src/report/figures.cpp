// Paper figures as SVG: paths over the costmap with zones (Fig. 2) and SII over time (Fig. 3).
#include "emonav/report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/costmap/cost_values.hpp"
#include "emonav/report/svg.hpp"

namespace emonav::report {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b"};

std::string palette(std::size_t i) { return kPalette[i % (sizeof kPalette / sizeof kPalette[0])]; }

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
    double x0, x1, y0, y1;       // world box
    double left, top, w, h;      // plot area [px]
    double sx, sy;
    double px(double x) const { return left + (x - x0) * sx; }
    double py(double y) const { return top + h - (y - y0) * sy; }
};

Frame make_frame(double x0, double x1, double y0, double y1, const FigureStyle& st, bool equal) {
    Frame f{x0, x1, y0, y1, st.margin_px, st.margin_px * 0.75, st.width_px - 1.75 * st.margin_px,
            st.height_px - 1.75 * st.margin_px, 1.0, 1.0};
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
    enum Kind { line, dashed, dashed_circle, solid_circle, dot, square, cross, dashdot } kind;
    std::string colour;
    std::string label;
};

void draw_legend(SvgDocument& svg, const Frame& f, const std::vector<LegendEntry>& entries) {
    if (entries.empty()) return;
    std::size_t longest = 0;
    for (const auto& e : entries) longest = std::max(longest, e.label.size());
    const double w = 40.0 + 6.5 * static_cast<double>(longest), row = 18.0;
    const double h = 8.0 + row * static_cast<double>(entries.size());
    const double x = f.left + f.w - w - 8.0, y = f.top + 8.0;
    svg.open_group("legend");
    svg.rect(x, y, w, h, SvgStyle{"white", "#888888", 0.8, "", 0.9});
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const LegendEntry& e = entries[i];
        const double cy = y + 4.0 + row * (static_cast<double>(i) + 0.5);
        const double cx = x + 16.0;
        switch (e.kind) {
            case LegendEntry::line: svg.line(cx - 10, cy, cx + 10, cy, SvgStyle{"none", e.colour, 2.0, "", 1.0}); break;
            case LegendEntry::dashed:
                svg.line(cx - 10, cy, cx + 10, cy, SvgStyle{"none", e.colour, 1.5, "6,4", 1.0});
                break;
            case LegendEntry::dashdot:
                svg.line(cx - 10, cy, cx + 10, cy, SvgStyle{"none", e.colour, 1.5, "8,3,2,3", 1.0});
                break;
            case LegendEntry::dashed_circle: svg.circle(cx, cy, 6.0, SvgStyle{"none", e.colour, 1.5, "4,3", 1.0}); break;
            case LegendEntry::solid_circle: svg.circle(cx, cy, 6.0, SvgStyle{"none", e.colour, 1.5, "", 1.0}); break;
            case LegendEntry::dot: svg.circle(cx, cy, 3.5, SvgStyle{e.colour, "none", 1.0, "", 1.0}); break;
            case LegendEntry::square: svg.rect(cx - 5, cy - 5, 10, 10, SvgStyle{e.colour, "none", 1.0, "", 1.0}); break;
            case LegendEntry::cross:
                svg.line(cx - 5, cy - 5, cx + 5, cy + 5, SvgStyle{"none", e.colour, 2.5, "", 1.0});
                svg.line(cx - 5, cy + 5, cx + 5, cy - 5, SvgStyle{"none", e.colour, 2.5, "", 1.0});
                break;
        }
        svg.text(x + 32.0, cy + 4.0, e.label, 11.0);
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

std::string paths_figure_svg(const PathsFigureInput& in, const FigureStyle& style) {
    style.validate();
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    auto grow = [&](const core::Vec2& p, double r) {
        x0 = std::min(x0, p.x() - r);
        x1 = std::max(x1, p.x() + r);
        y0 = std::min(y0, p.y() - r);
        y1 = std::max(y1, p.y() + r);
    };
    if (in.costmap && in.costmap->cell_count() > 0) {
        grow(in.costmap->origin(), 0.0);
        grow(in.costmap->origin() + core::Vec2(in.costmap->size_x_m(), in.costmap->size_y_m()), 0.0);
    }
    for (const FigurePath& p : in.paths)
        for (const core::Vec2& q : p.points) {
            check_point(q, "path point");
            grow(q, 0.0);
        }
    for (const FigurePerson& p : in.people) {
        check_point(p.position, "person position");
        require(std::isfinite(p.true_radius) && p.true_radius >= 0.0, "paths_figure_svg", "true_radius", p.true_radius,
                "must be finite and >= 0");
        require(std::isfinite(p.planned_radius), "paths_figure_svg", "planned_radius", p.planned_radius,
                "must be finite");
        grow(p.position, std::max(p.true_radius, p.planned_radius));
    }
    if (in.has_start) {
        check_point(in.start, "start");
        grow(in.start, 0.2);
    }
    if (in.has_goal) {
        check_point(in.goal, "goal");
        grow(in.goal, 0.2);
    }
    if (!(x1 > x0)) { x0 = (std::isfinite(x0) ? x0 : 0.0) - 0.5; x1 = x0 + 1.0; }
    if (!(y1 > y0)) { y0 = (std::isfinite(y0) ? y0 : 0.0) - 0.5; y1 = y0 + 1.0; }
    const double pad = 0.03 * std::max(x1 - x0, y1 - y0);
    const Frame f = make_frame(x0 - pad, x1 + pad, y0 - pad, y1 + pad, style, true);

    SvgDocument svg(style.width_px, style.height_px);
    svg.rect(0, 0, style.width_px, style.height_px, SvgStyle{"white", "none", 1.0, "", 1.0});
    if (!in.title.empty()) svg.text(style.width_px / 2.0, 20.0, in.title, 15.0, "middle");
    if (in.costmap && in.costmap->cell_count() > 0) draw_costmap(svg, f, *in.costmap);
    std::vector<LegendEntry> legend;

    svg.open_group("people");
    for (const FigurePerson& p : in.people) {
        if (p.true_radius > 0.0)
            svg.circle(f.px(p.position.x()), f.py(p.position.y()), p.true_radius * f.sx,
                       SvgStyle{"#ff7f0e", "#ff7f0e", 1.5, "", 0.25});
        if (p.planned_radius > 0.0)
            svg.circle(f.px(p.position.x()), f.py(p.position.y()), p.planned_radius * f.sx,
                       SvgStyle{"none", "#444444", 1.5, "6,4", 1.0});
        svg.circle(f.px(p.position.x()), f.py(p.position.y()), 4.0, SvgStyle{"black", "none", 1.0, "", 1.0});
        if (!p.label.empty()) svg.text(f.px(p.position.x()) + 6.0, f.py(p.position.y()) - 6.0, p.label, 11.0);
    }
    svg.close_group();
    if (!in.people.empty()) {
        legend.push_back({LegendEntry::dot, "black", "person"});
        legend.push_back({LegendEntry::solid_circle, "#ff7f0e", "true personal zone"});
        bool any_planned = false;
        for (const FigurePerson& p : in.people) any_planned = any_planned || p.planned_radius > 0.0;
        if (any_planned) legend.push_back({LegendEntry::dashed_circle, "#444444", "zone used by the robot"});
    }

    svg.open_group("paths");
    for (std::size_t i = 0; i < in.paths.size(); ++i) {
        const FigurePath& p = in.paths[i];
        const std::string colour = p.colour.empty() ? palette(i) : p.colour;
        std::vector<core::Vec2> px;
        px.reserve(p.points.size());
        for (const core::Vec2& q : p.points) px.emplace_back(f.px(q.x()), f.py(q.y()));
        svg.polyline(px, SvgStyle{"none", colour, 2.0, "", 1.0});
        legend.push_back({LegendEntry::line, colour, p.label.empty() ? "path " + std::to_string(i + 1) : p.label});
    }
    svg.close_group();

    if (in.has_start) {
        svg.rect(f.px(in.start.x()) - 6.0, f.py(in.start.y()) - 6.0, 12.0, 12.0, SvgStyle{"#2ca02c", "none", 1.0, "", 1.0});
        legend.push_back({LegendEntry::square, "#2ca02c", "start"});
    }
    if (in.has_goal) {
        const double gx = f.px(in.goal.x()), gy = f.py(in.goal.y());
        svg.line(gx - 7, gy - 7, gx + 7, gy + 7, SvgStyle{"none", "#d62728", 3.0, "", 1.0});
        svg.line(gx - 7, gy + 7, gx + 7, gy - 7, SvgStyle{"none", "#d62728", 3.0, "", 1.0});
        legend.push_back({LegendEntry::cross, "#d62728", "goal"});
    }
    draw_axes(svg, f, "x [m]", "y [m]");
    draw_legend(svg, f, legend);
    return svg.str();
}

std::string sii_figure_svg(const std::vector<SiiCurve>& curves, double comfort_threshold, double safety_threshold,
                           const std::string& title, const FigureStyle& style) {
    style.validate();
    require(std::isfinite(comfort_threshold) && comfort_threshold >= 0.0 && comfort_threshold <= 1.0,
            "sii_figure_svg", "comfort_threshold", comfort_threshold, "must lie in [0, 1]");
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
    if (!(t1 > t0)) { t0 = std::isfinite(t0) ? t0 : 0.0; t1 = t0 + 1.0; }
    const Frame f = make_frame(t0, t1, 0.0, 1.0, style, false);
    SvgDocument svg(style.width_px, style.height_px);
    svg.rect(0, 0, style.width_px, style.height_px, SvgStyle{"white", "none", 1.0, "", 1.0});
    if (!title.empty()) svg.text(style.width_px / 2.0, 20.0, title, 15.0, "middle");
    std::vector<LegendEntry> legend;
    svg.open_group("thresholds");
    svg.line(f.left, f.py(comfort_threshold), f.left + f.w, f.py(comfort_threshold),
             SvgStyle{"none", "#2ca02c", 1.5, "6,4", 1.0});
    svg.text(f.left + 4.0, f.py(comfort_threshold) - 4.0, "comfort " + svg_number(comfort_threshold, 3), 10.0, "start",
             "#2ca02c");
    svg.line(f.left, f.py(safety_threshold), f.left + f.w, f.py(safety_threshold),
             SvgStyle{"none", "#d62728", 1.5, "8,3,2,3", 1.0});
    svg.text(f.left + 4.0, f.py(safety_threshold) - 4.0, "safety " + svg_number(safety_threshold, 3), 10.0, "start",
             "#d62728");
    svg.close_group();
    legend.push_back({LegendEntry::dashed, "#2ca02c", "comfort threshold " + svg_number(comfort_threshold, 3)});
    legend.push_back({LegendEntry::dashdot, "#d62728", "safety threshold " + svg_number(safety_threshold, 3)});
    svg.open_group("curves");
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const SiiCurve& c = curves[i];
        const std::string colour = c.colour.empty() ? palette(i) : c.colour;
        std::vector<core::Vec2> px;
        px.reserve(c.t.size());
        for (std::size_t k = 0; k < c.t.size(); ++k)
            px.emplace_back(f.px(c.t[k]), f.py(std::clamp(c.sii[k], 0.0, 1.0)));
        svg.polyline(px, SvgStyle{"none", colour, 2.0, "", 1.0});
        legend.push_back({LegendEntry::line, colour, c.label.empty() ? "SII " + std::to_string(i + 1) : c.label});
    }
    svg.close_group();
    draw_axes(svg, f, "time [s]", "SII");
    draw_legend(svg, f, legend);
    return svg.str();
}

std::string sii_figure_svg(const std::vector<metrics::SiiSample>& series, double comfort_threshold,
                           double safety_threshold, const std::string& title, const FigureStyle& style) {
    SiiCurve a{"SII, true personal distance", {}, {}, "#1f77b4"};
    SiiCurve b{"SII, fixed d_c", {}, {}, "#9467bd"};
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
