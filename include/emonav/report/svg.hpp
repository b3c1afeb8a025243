#pragma once
/// \file
/// A minimal SVG 1.1 writer with no dependencies: shapes and text appended in drawing order, numbers
/// written with fixed precision so that output is byte-for-byte deterministic.

#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"

namespace emonav::report {

/// Paint of one element. Colours are any SVG colour text ("#1f77b4", "none", "black").
struct SvgStyle {
    std::string fill = "none";
    std::string stroke = "none";
    double stroke_width = 1.0;  ///< [px]
    std::string dash;           ///< stroke-dasharray, e.g. "6,4"; empty = solid
    double opacity = 1.0;       ///< [0, 1]
};

/// An SVG document in pixel coordinates (origin top-left, y down). Not thread-safe.
class SvgDocument {
public:
    /// A `width` x `height` px canvas. Throws emonav::Error unless both are finite and > 0.
    SvgDocument(double width, double height);

    void rect(double x, double y, double w, double h, const SvgStyle& style);
    void line(double x1, double y1, double x2, double y2, const SvgStyle& style);
    void circle(double cx, double cy, double r, const SvgStyle& style);
    /// An open polyline through `points` [px]; nothing for fewer than 2 points.
    void polyline(const std::vector<core::Vec2>& points, const SvgStyle& style);
    /// A closed polygon through `points` [px]; nothing for fewer than 3 points.
    void polygon(const std::vector<core::Vec2>& points, const SvgStyle& style);
    /// Text at (x, y) [px]; `anchor` is start | middle | end; `size` [px]. The text is XML-escaped.
    void text(double x, double y, std::string_view content, double size = 12.0, std::string_view anchor = "start",
              std::string_view fill = "black");
    /// Opens a group with an optional id (escaped); every open_group needs a close_group.
    void open_group(std::string_view id = "");
    void close_group();
    /// An XML comment (escaped so that it cannot contain "--").
    void comment(std::string_view content);

    /// The complete document (closes nothing for you: throws emonav::Error when groups are left open).
    std::string str() const;

    double width() const { return width_; }
    double height() const { return height_; }

private:
    std::string style_attributes(const SvgStyle& s) const;
    double width_, height_;
    int open_groups_ = 0;
    std::string body_;
};

/// `text` with &, <, >, " and ' replaced by XML entities.
std::string xml_escape(std::string_view text);

/// A number with `decimals` digits after the point, "-0" normalised to "0" (deterministic output).
std::string svg_number(double value, int decimals = 2);

}  // namespace emonav::report
