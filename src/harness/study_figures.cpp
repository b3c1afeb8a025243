// The study's two figures: violation rate by emotion and condition, path-length distributions.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "emonav/report/svg.hpp"
#include "emonav_harness/study_analysis.hpp"

namespace emonav::sim {

namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};

std::string colour(std::size_t i) { return kPalette[i % (sizeof kPalette / sizeof kPalette[0])]; }

// Wilson score interval of a proportion p over n trials at z = 1.96.
std::pair<double, double> wilson(double p, int n) {
    if (n <= 0 || !std::isfinite(p)) return {0.0, 0.0};
    const double z = 1.959963984540054, nn = n;
    const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
    const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

// A plot area with a vertical value axis [lo, hi] and categorical groups along x.
struct Frame {
    double width = 760, height = 460, left = 64, right = 20, top = 64, bottom = 56;
    double lo = 0, hi = 1;
    double y(double v) const { return top + (height - top - bottom) * (1.0 - (v - lo) / (hi - lo)); }
    double plot_w() const { return width - left - right; }
};

// A tick step of 1, 2 or 5 x 10^k giving about `n` ticks over `span`.
double nice_step(double span, int n) {
    const double raw = span / n, p = std::pow(10.0, std::floor(std::log10(raw))), m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

void axes(report::SvgDocument& doc, const Frame& f, const std::string& title, const std::string& ylabel, int decimals) {
    using report::svg_number;
    report::SvgStyle axis;
    axis.stroke = "black";
    report::SvgStyle grid;
    grid.stroke = "#dddddd";
    doc.text(f.width / 2, 22, title, 14, "middle");
    const double step = nice_step(f.hi - f.lo, 5);
    for (double v = std::ceil(f.lo / step - 1e-9) * step; v <= f.hi + 1e-9; v += step) {
        doc.line(f.left, f.y(v), f.width - f.right, f.y(v), grid);
        doc.text(f.left - 6, f.y(v) + 4, svg_number(v, decimals), 11, "end");
    }
    doc.line(f.left, f.top, f.left, f.height - f.bottom, axis);
    doc.line(f.left, f.height - f.bottom, f.width - f.right, f.height - f.bottom, axis);
    doc.text(8, 44, ylabel, 12, "start");
}

void legend(report::SvgDocument& doc, const Frame& f, const std::vector<StudyCondition>& conditions) {
    double total = 0.0;
    for (const auto& c : conditions) total += 24 + 7.0 * static_cast<double>(c.label().size());
    double x = f.width - f.right - total;
    for (std::size_t c = 0; c < conditions.size(); ++c) {
        report::SvgStyle s;
        s.fill = colour(c);
        doc.rect(x, 35, 10, 10, s);
        doc.text(x + 14, 44, conditions[c].label(), 11);
        x += 24 + 7.0 * static_cast<double>(conditions[c].label().size());
    }
}

std::string group_name(const StudyGroup& g) {
    return g.emotion == proxemics::Emotion::unknown ? "all" : std::string(to_string(g.emotion));
}

double quantile(const std::vector<double>& sorted, double q) {
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const double frac = pos - static_cast<double>(i);
    return i + 1 < sorted.size() ? sorted[i] + frac * (sorted[i + 1] - sorted[i]) : sorted[i];
}

}  // namespace

std::string study_violation_figure_svg(const StudySummary& summary) {
    std::vector<const StudyGroup*> groups;
    for (const auto& g : summary.emotions) groups.push_back(&g);
    groups.push_back(&summary.overall);
    Frame f;
    double top = 0.0;
    for (const StudyGroup* g : groups)
        for (const auto& c : g->cells) top = std::max(top, wilson(c.violation_rate, c.episodes).second);
    f.hi = std::max(0.1, std::ceil(top * 10.0 - 1e-9) / 10.0);
    report::SvgDocument doc(f.width, f.height);
    axes(doc, f, "Zone violations (max SII with the true zone > 0.14), 95 % Wilson intervals", "violation rate", 1);
    legend(doc, f, summary.conditions);
    const double gw = f.plot_w() / std::max<std::size_t>(1, groups.size());
    const double nc = std::max<double>(1.0, static_cast<double>(summary.conditions.size()));
    const double bw = 0.8 * gw / nc;
    report::SvgStyle err;
    err.stroke = "black";
    err.stroke_width = 1.2;
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        const StudyGroup& g = *groups[gi];
        const double x0 = f.left + gi * gw + 0.1 * gw;
        doc.text(f.left + (gi + 0.5) * gw, f.height - f.bottom + 18,
                 group_name(g) + " (n=" + std::to_string(g.episodes) + ")", 12, "middle");
        for (std::size_t c = 0; c < g.cells.size(); ++c) {
            const StudyCell& cell = g.cells[c];
            if (cell.episodes == 0) continue;
            std::size_t ci = 0;
            while (ci < summary.conditions.size() && summary.conditions[ci].label() != cell.condition.label()) ++ci;
            report::SvgStyle s;
            s.fill = colour(ci);
            const double x = x0 + ci * bw;
            doc.rect(x + 1, f.y(cell.violation_rate), bw - 2, f.y(0.0) - f.y(cell.violation_rate), s);
            const auto [lo, hi] = wilson(cell.violation_rate, cell.episodes);
            const double xm = x + 0.5 * bw;
            doc.line(xm, f.y(lo), xm, f.y(hi), err);
            doc.line(xm - 3, f.y(lo), xm + 3, f.y(lo), err);
            doc.line(xm - 3, f.y(hi), xm + 3, f.y(hi), err);
        }
    }
    return doc.str();
}

std::string study_path_figure_svg(const std::vector<StudyRow>& rows, const StudySummary& summary) {
    // Path lengths of goal-reaching rows per (group, condition); the last group is all emotions.
    std::vector<proxemics::Emotion> emotions;
    for (const auto& g : summary.emotions) emotions.push_back(g.emotion);
    const std::size_t ng = emotions.size() + 1, nc = summary.conditions.size();
    std::vector<std::vector<double>> data(ng * std::max<std::size_t>(1, nc));
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& r : rows) {
        if (!r.reached_goal) continue;
        std::size_t c = 0;
        while (c < nc && !(summary.conditions[c].kind == r.condition &&
                           (r.condition != StudyConditionKind::noisy || summary.conditions[c].accuracy == r.accuracy)))
            ++c;
        if (c == nc) continue;
        const std::size_t g =
            static_cast<std::size_t>(std::find(emotions.begin(), emotions.end(), r.emotion) - emotions.begin());
        const double detour = r.path_length_m - r.straight_m;
        if (g < emotions.size()) data[g * nc + c].push_back(detour);
        data[emotions.size() * nc + c].push_back(detour);
        lo = std::min(lo, detour);
        hi = std::max(hi, detour);
    }
    Frame f;
    if (!(hi >= lo)) lo = 0.0, hi = 1.0;
    const double step = nice_step(std::max(0.2, hi - lo), 5);
    f.lo = std::floor(lo / step) * step;
    f.hi = std::max(f.lo + step, std::ceil(hi / step) * step);
    report::SvgDocument doc(f.width, f.height);
    axes(doc, f,
         "Path length minus the straight start-goal line (goal-reaching episodes; box: quartiles, whiskers: min-max)",
         "path - straight line [m]", 1);
    legend(doc, f, summary.conditions);
    const double gw = f.plot_w() / static_cast<double>(ng);
    const double bw = 0.8 * gw / std::max<double>(1.0, static_cast<double>(nc));
    for (std::size_t g = 0; g < ng; ++g) {
        const std::string name = g < emotions.size() ? std::string(to_string(emotions[g])) : "all";
        doc.text(f.left + (g + 0.5) * gw, f.height - f.bottom + 18, name, 12, "middle");
        for (std::size_t c = 0; c < nc; ++c) {
            std::vector<double> v = data[g * nc + c];
            if (v.empty()) continue;
            std::sort(v.begin(), v.end());
            const double q1 = quantile(v, 0.25), med = quantile(v, 0.5), q3 = quantile(v, 0.75);
            const double x = f.left + g * gw + 0.1 * gw + c * bw, xm = x + 0.5 * bw;
            report::SvgStyle box;
            box.fill = colour(c);
            box.opacity = 0.6;
            box.stroke = colour(c);
            report::SvgStyle line;
            line.stroke = "black";
            doc.line(xm, f.y(v.front()), xm, f.y(q1), line);
            doc.line(xm, f.y(q3), xm, f.y(v.back()), line);
            doc.line(xm - 0.25 * bw, f.y(v.front()), xm + 0.25 * bw, f.y(v.front()), line);
            doc.line(xm - 0.25 * bw, f.y(v.back()), xm + 0.25 * bw, f.y(v.back()), line);
            doc.rect(x + 2, f.y(q3), bw - 4, std::max(0.5, f.y(q1) - f.y(q3)), box);
            report::SvgStyle m;
            m.stroke = "black";
            m.stroke_width = 2.0;
            doc.line(x + 2, f.y(med), x + bw - 2, f.y(med), m);
        }
    }
    return doc.str();
}

}  // namespace emonav::sim
