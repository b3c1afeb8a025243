#pragma once
// Label placement for the SVG figures: labels go beside their anchor where they overlap no marker and
// no other label (greedy, in the order placed). The replay page's script places its labels the same way.
#include <string_view>
#include <vector>

namespace emonav::report::detail {

/// An axis-aligned box in pixels (y down): [x0, x1] x [y0, y1].
struct Box {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// [px] the width of `text` at font `size` [px]: 0.6 em per character, a bound for DejaVu Sans (the
/// average Latin glyph is about 0.55 em), so estimated boxes hold the rendered text.
double text_width(std::string_view text, double size);

/// Places labels one by one: each takes the first of 16 candidate boxes (8 directions around its anchor,
/// at two distances) that overlaps no blocked box and lies inside the area, else the candidate with the
/// least overlap. Every placed label blocks the later ones.
class LabelLayout {
public:
    /// Labels must stay inside `area`.
    explicit LabelLayout(const Box& area) : area_(area) {}
    /// Marks `box` as taken (a marker, a legend, a placed label).
    void block(const Box& box) { blocked_.push_back(box); }
    /// The box of a `width` x `height` label beside the anchor (x, y) whose own marker has radius `r`
    /// [px]; the box is blocked from then on.
    Box place(double x, double y, double r, double width, double height);

private:
    double cost(const Box& b) const;
    Box area_;
    std::vector<Box> blocked_;
};

}  // namespace emonav::report::detail
