// Greedy label placement around anchors, avoiding markers and earlier labels.
#include "label_layout.hpp"

#include <algorithm>
#include <limits>

namespace emonav::report::detail {

double text_width(std::string_view text, double size) {
    std::size_t glyphs = 0;
    for (const char c : text)
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++glyphs;  // count UTF-8 lead bytes only
    return 0.6 * size * static_cast<double>(glyphs);
}

double LabelLayout::cost(const Box& b) const {
    double area = 0.0;
    for (const Box& o : blocked_) {
        const double w = std::min(b.x1, o.x1) - std::max(b.x0, o.x0);
        const double h = std::min(b.y1, o.y1) - std::max(b.y0, o.y0);
        if (w > 0.0 && h > 0.0) area += w * h;
    }
    const bool outside = b.x0 < area_.x0 || b.x1 > area_.x1 || b.y0 < area_.y0 || b.y1 > area_.y1;
    return area + (outside ? 1e6 : 0.0);
}

Box LabelLayout::place(double x, double y, double r, double width, double height) {
    static constexpr int kDirections[8][2] = {{1, -1}, {1, 1}, {-1, -1}, {-1, 1}, {0, -1}, {0, 1}, {1, 0}, {-1, 0}};
    Box best{x, y, x + width, y + height};
    double best_cost = std::numeric_limits<double>::infinity();
    for (const double distance : {r + 3.0, r + 16.0}) {
        for (const auto& d : kDirections) {
            const double cx = x + d[0] * distance, cy = y + d[1] * distance;
            const double x0 = d[0] > 0 ? cx : d[0] < 0 ? cx - width : cx - 0.5 * width;
            const double y0 = d[1] > 0 ? cy : d[1] < 0 ? cy - height : cy - 0.5 * height;
            const Box b{x0, y0, x0 + width, y0 + height};
            const double c = cost(b);
            if (c < best_cost) {
                best = b;
                best_cost = c;
            }
            if (c == 0.0) break;
        }
        if (best_cost == 0.0) break;
    }
    blocked_.push_back(best);
    return best;
}

}  // namespace emonav::report::detail
