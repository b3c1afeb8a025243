// Minimal deterministic SVG writer.
#include "emonav/report/svg.hpp"

#include <cmath>
#include <cstdio>

#include "emonav/core/error.hpp"

namespace emonav::report {

std::string xml_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string svg_number(double value, int decimals) {
    if (!std::isfinite(value)) throw field_error("svg", "number", value, "must be finite");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {  // trim trailing zeros: 1.50 -> 1.5, 2.00 -> 2
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {
    require(std::isfinite(width) && width > 0.0, "SvgDocument", "width", width, "must be finite and > 0");
    require(std::isfinite(height) && height > 0.0, "SvgDocument", "height", height, "must be finite and > 0");
}

std::string SvgDocument::style_attributes(const SvgStyle& s) const {
    std::string a = " fill=\"" + xml_escape(s.fill) + "\" stroke=\"" + xml_escape(s.stroke) + "\"";
    if (s.stroke != "none") a += " stroke-width=\"" + svg_number(s.stroke_width) + "\"";
    if (!s.dash.empty()) a += " stroke-dasharray=\"" + xml_escape(s.dash) + "\"";
    if (s.opacity < 1.0) a += " opacity=\"" + svg_number(s.opacity, 3) + "\"";
    return a;
}

void SvgDocument::rect(double x, double y, double w, double h, const SvgStyle& style) {
    body_ += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" + svg_number(w) + "\" height=\"" +
             svg_number(h) + "\"" + style_attributes(style) + "/>\n";
}

void SvgDocument::line(double x1, double y1, double x2, double y2, const SvgStyle& style) {
    body_ += "<line x1=\"" + svg_number(x1) + "\" y1=\"" + svg_number(y1) + "\" x2=\"" + svg_number(x2) + "\" y2=\"" +
             svg_number(y2) + "\"" + style_attributes(style) + "/>\n";
}

void SvgDocument::circle(double cx, double cy, double r, const SvgStyle& style) {
    body_ += "<circle cx=\"" + svg_number(cx) + "\" cy=\"" + svg_number(cy) + "\" r=\"" + svg_number(r) + "\"" +
             style_attributes(style) + "/>\n";
}

namespace {
std::string points_attribute(const std::vector<core::Vec2>& points) {
    std::string p;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i) p += ' ';
        p += svg_number(points[i].x()) + "," + svg_number(points[i].y());
    }
    return p;
}
}  // namespace

void SvgDocument::polyline(const std::vector<core::Vec2>& points, const SvgStyle& style) {
    if (points.size() < 2) return;
    body_ += "<polyline points=\"" + points_attribute(points) + "\"" + style_attributes(style) + "/>\n";
}

void SvgDocument::polygon(const std::vector<core::Vec2>& points, const SvgStyle& style) {
    if (points.size() < 3) return;
    body_ += "<polygon points=\"" + points_attribute(points) + "\"" + style_attributes(style) + "/>\n";
}

void SvgDocument::text(double x, double y, std::string_view content, double size, std::string_view anchor,
                       std::string_view fill) {
    body_ += "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" font-size=\"" + svg_number(size) +
             "\" font-family=\"sans-serif\" text-anchor=\"" + xml_escape(anchor) + "\" fill=\"" + xml_escape(fill) +
             "\">" + xml_escape(content) + "</text>\n";
}

void SvgDocument::open_group(std::string_view id) {
    body_ += id.empty() ? std::string("<g>\n") : "<g id=\"" + xml_escape(id) + "\">\n";
    ++open_groups_;
}

void SvgDocument::close_group() {
    require(open_groups_ > 0, "SvgDocument", "close_group", open_groups_, "no group is open");
    body_ += "</g>\n";
    --open_groups_;
}

void SvgDocument::comment(std::string_view content) {
    std::string c = xml_escape(content);
    for (std::size_t p; (p = c.find("--")) != std::string::npos;) c.replace(p, 2, "- -");
    body_ += "<!-- " + c + " -->\n";
}

std::string SvgDocument::str() const {
    require(open_groups_ == 0, "SvgDocument", "open groups", open_groups_, "close every group before str()");
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
           "width=\"" +
           svg_number(width_) + "\" height=\"" + svg_number(height_) + "\" viewBox=\"0 0 " + svg_number(width_) + " " +
           svg_number(height_) + "\">\n" + body_ + "</svg>\n";
}

}  // namespace emonav::report
