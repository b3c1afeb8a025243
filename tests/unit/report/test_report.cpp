#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "emonav/report.hpp"

namespace r = emonav::report;
using emonav::core::Vec2;

namespace {
/// A tiny XML well-formedness check: balanced, properly nested tags, quoted attributes, no raw '<' or
/// stray '&' in text. Returns an empty string when well-formed, else what went wrong.
std::string xml_problem(const std::string& s) {
    std::vector<std::string> stack;
    std::size_t i = 0;
    int roots = 0;
    while (i < s.size()) {
        if (s[i] == '&') {
            const std::size_t semi = s.find(';', i);
            if (semi == std::string::npos) return "unterminated entity";
            const std::string ent = s.substr(i, semi - i + 1);
            if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
                return "bad entity " + ent;
            i = semi + 1;
            continue;
        }
        if (s[i] == '>') return "stray '>' at " + std::to_string(i);
        if (s[i] != '<') {
            ++i;
            continue;
        }
        if (s.compare(i, 4, "<!--") == 0) {
            const std::size_t e = s.find("-->", i + 4);
            if (e == std::string::npos) return "unterminated comment";
            if (s.substr(i + 4, e - i - 4).find("--") != std::string::npos) return "'--' inside a comment";
            i = e + 3;
            continue;
        }
        if (s.compare(i, 2, "<?") == 0) {
            const std::size_t e = s.find("?>", i);
            if (e == std::string::npos) return "unterminated declaration";
            i = e + 2;
            continue;
        }
        // A tag: scan to '>' outside quotes.
        std::size_t j = i + 1;
        char quote = 0;
        while (j < s.size() && (quote || s[j] != '>')) {
            if (quote && s[j] == quote) quote = 0;
            else if (!quote && (s[j] == '"' || s[j] == '\'')) quote = s[j];
            else if (!quote && s[j] == '<') return "'<' inside a tag";
            else if (quote && s[j] == '<') return "'<' inside an attribute";
            ++j;
        }
        if (j >= s.size()) return "unterminated tag";
        std::string tag = s.substr(i + 1, j - i - 1);
        const bool closing = !tag.empty() && tag[0] == '/';
        const bool self_closing = !tag.empty() && tag.back() == '/';
        std::string name = tag.substr(closing ? 1 : 0);
        name = name.substr(0, name.find_first_of(" \t\n/"));
        if (name.empty()) return "empty tag name";
        if (closing) {
            if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
            stack.pop_back();
        } else if (!self_closing) {
            if (stack.empty()) ++roots;
            stack.push_back(name);
        } else if (stack.empty()) {
            ++roots;
        }
        i = j + 1;
    }
    if (!stack.empty()) return "unclosed <" + stack.back() + ">";
    if (roots != 1) return "expected one root element, got " + std::to_string(roots);
    return "";
}

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

r::PathsFigureInput scene(emonav::costmap::Costmap2D& map) {
    map = emonav::costmap::Costmap2D(40, 30, 0.1, Vec2(-1.0, -1.5));
    map.fill(emonav::costmap::cost::free_space);
    for (unsigned x = 0; x < 40; ++x) map.set_cost(x, 0, emonav::costmap::cost::lethal);  // one wall row
    for (unsigned x = 10; x < 15; ++x) map.set_cost(x, 10, 200);                          // graded run
    map.set_cost(20, 20, emonav::costmap::cost::unknown);
    r::PathsFigureInput in;
    in.title = "Angry person <unknown> & neutral zone";
    in.costmap = &map;
    in.paths.push_back({"emotion known", {Vec2(-0.5, 0), Vec2(1, 0.5), Vec2(2.5, 0)}, ""});
    in.paths.push_back({"emotion unknown", {Vec2(-0.5, 0), Vec2(1, 0.2), Vec2(2.5, 0)}, ""});
    r::FigurePerson angry;
    angry.position = Vec2(1.0, -0.5);
    angry.true_radius = 1.5;
    angry.planned_radius = 1.0;
    angry.label = "angry";
    in.people.push_back(angry);
    in.has_start = true;
    in.start = Vec2(-0.5, 0.0);
    in.has_goal = true;
    in.goal = Vec2(2.5, 0.0);
    return in;
}
}  // namespace

TEST_CASE("The XML checker rejects malformed documents") {
    CHECK(xml_problem("<a><b/></a>").empty());
    CHECK_FALSE(xml_problem("<a><b></a>").empty());
    CHECK_FALSE(xml_problem("<a>x & y</a>").empty());
    CHECK_FALSE(xml_problem("<a x=\"1></a>").empty());
    CHECK_FALSE(xml_problem("<a></a><b/>").empty());
}

TEST_CASE("Paths figure is well formed and contains the expected elements") {
    emonav::costmap::Costmap2D map;
    const r::PathsFigureInput in = scene(map);
    const std::string svg = r::paths_figure_svg(in);
    INFO(svg.substr(0, 400));
    CHECK(xml_problem(svg).empty());
    CHECK(count(svg, "<polyline") == 2);
    CHECK(svg.find("stroke-dasharray=\"6,4\"") != std::string::npos);  // planned zone
    CHECK(svg.find("Angry person &lt;unknown&gt; &amp; neutral zone") != std::string::npos);
    CHECK(svg.find("emotion unknown") != std::string::npos);
    CHECK(svg.find(">x [m]<") != std::string::npos);
    CHECK(svg.find(">goal<") != std::string::npos);
    CHECK(svg.find(">start<") != std::string::npos);
    // Costmap: the lethal row is one run, the graded run one rect, the unknown cell one rect.
    const std::size_t costmap_begin = svg.find("<g id=\"costmap\">");
    const std::size_t costmap_end = svg.find("</g>", costmap_begin);
    CHECK(count(svg.substr(costmap_begin, costmap_end - costmap_begin), "<rect") == 3);
    CHECK(r::paths_figure_svg(in) == svg);  // deterministic
}

TEST_CASE("Paths figure handles empty input and rejects NaN") {
    const std::string svg = r::paths_figure_svg(r::PathsFigureInput{});
    CHECK(xml_problem(svg).empty());
    r::PathsFigureInput bad;
    bad.paths.push_back({"p", {Vec2(0, 0), Vec2(NAN, 1)}, ""});
    CHECK_THROWS_AS(r::paths_figure_svg(bad), emonav::Error);
    r::FigureStyle st;
    st.margin_px = 1000;
    CHECK_THROWS_AS(r::paths_figure_svg(r::PathsFigureInput{}, st), emonav::Error);
}

TEST_CASE("SII figure draws both threshold lines and the curves") {
    std::vector<emonav::metrics::SiiSample> series;
    for (int k = 0; k <= 100; ++k) {
        const double t = 0.1 * k, d = std::abs(5.0 - t) + 0.3;
        series.push_back({t, std::exp(-2.0 * d * d / 2.25), std::exp(-2.0 * d * d / 1.44)});
    }
    const std::string svg = r::sii_figure_svg(series, 0.14, 0.54, "Fig. 3");
    CHECK(xml_problem(svg).empty());
    CHECK(count(svg, "<polyline") == 2);
    CHECK(svg.find("comfort 0.14") != std::string::npos);
    CHECK(svg.find("safety 0.54") != std::string::npos);
    CHECK(svg.find(">time [s]<") != std::string::npos);
    CHECK(svg.find(">SII<") != std::string::npos);
    CHECK(r::sii_figure_svg(series, 0.14, 0.54, "Fig. 3") == svg);
    r::SiiCurve bad{"bad", {0.0, 1.0}, {0.5}, ""};
    CHECK_THROWS_AS(r::sii_figure_svg(std::vector<r::SiiCurve>{bad}), emonav::Error);
    CHECK(xml_problem(r::sii_figure_svg(std::vector<emonav::metrics::SiiSample>{})).empty());
}

TEST_CASE("SVG writer escapes text and comments and checks groups") {
    r::SvgDocument doc(100, 50);
    doc.comment("a -- b <c>");
    doc.open_group("g\"1");
    doc.text(1, 2, "x < y & 'z'");
    CHECK_THROWS_AS(doc.str(), emonav::Error);
    doc.close_group();
    CHECK_THROWS_AS(doc.close_group(), emonav::Error);
    CHECK(xml_problem(doc.str()).empty());
    CHECK(r::svg_number(-0.0001) == "0");
    CHECK(r::svg_number(1.5) == "1.5");
    CHECK(r::svg_number(2.0) == "2");
    CHECK_THROWS_AS(r::svg_number(NAN), emonav::Error);
}

TEST_CASE("Summary table has one row per episode") {
    emonav::metrics::EpisodeMetrics a, b;
    a.name = "known|angry";
    a.has_goal = true;
    a.reached_goal = true;
    a.time_to_goal_s = 12.5;
    a.max_sii_true = 0.1;
    b.name = "unknown";
    b.psych_violation = true;
    const std::string md = r::summary_table_markdown({a, b});
    CHECK(count(md, "\n") == 4);
    CHECK(md.find("known\\|angry") != std::string::npos);
    CHECK(md.find("12.500") != std::string::npos);
    CHECK(md.find("| - |") != std::string::npos);  // no goal, infinite min distance
    CHECK(count(r::summary_table_markdown({}), "\n") == 2);
}

TEST_CASE("Paths figure: legend below the plot, labels apart, encounters drawn") {
    emonav::costmap::Costmap2D map;
    r::PathsFigureInput in = scene(map);
    // Three people at nearly one place (an F-formation), each with a long label and an encounter.
    in.people.clear();
    for (int i = 0; i < 3; ++i) {
        r::FigurePerson p;
        p.position = Vec2(1.0 + 0.1 * i, -0.5 + 0.05 * i);
        p.planned_radius = 1.0;
        p.label = "#" + std::to_string(i) + " neutral, planned 1.00 m";
        p.colour = r::palette::emotion(emonav::proxemics::Emotion::neutral);
        p.has_encounter = true;
        p.encounter_robot = Vec2(1.0, 0.6);
        p.encounter_t = 3.4 + i;
        in.people.push_back(p);
    }
    const std::string svg = r::paths_figure_svg(in);
    CHECK(xml_problem(svg).empty());
    CHECK(svg.find(r::palette::emotion(emonav::proxemics::Emotion::neutral)) != std::string::npos);
    CHECK(svg.find(">3.4 s<") != std::string::npos);
    CHECK(svg.find("robot at the closest approach") != std::string::npos);
    // The legend starts below the plot frame (the first rect of the axes group).
    auto number_after = [&](std::size_t from, const std::string& attr) {
        const std::size_t at = svg.find(attr + "=\"", from) + attr.size() + 2;
        return std::stod(svg.substr(at, svg.find('"', at) - at));
    };
    const std::size_t axes = svg.find("<g id=\"axes\">");
    const double plot_bottom = number_after(axes, "y") + number_after(axes, "height");
    const std::size_t legend = svg.find("<g id=\"legend\">");
    REQUIRE(legend != std::string::npos);
    for (std::size_t at = svg.find(" y=\"", legend); at != std::string::npos && at < svg.find("</g>", legend);
         at = svg.find(" y=\"", at + 1))
        CHECK(std::stod(svg.substr(at + 4)) > plot_bottom);
    // Labels: estimated boxes (0.6 em per character, 13 px high, text baseline 3 px above the box bottom)
    // do not overlap.
    struct Box {
        double x0, y0, x1, y1;
    };
    std::vector<Box> boxes;
    const std::size_t labels = svg.find("<g id=\"labels\">");
    const std::size_t labels_end = svg.find("</g>", labels);
    for (std::size_t at = svg.find("<text", labels); at < labels_end; at = svg.find("<text", at + 1)) {
        const double x = number_after(at, "x"), y = number_after(at, "y");
        const std::size_t open = svg.find('>', at) + 1;
        const std::string text = svg.substr(open, svg.find('<', open) - open);
        boxes.push_back({x, y + 3.0 - 13.0, x + 0.6 * 11.0 * static_cast<double>(text.size()), y + 3.0});
    }
    REQUIRE(boxes.size() == 6);  // three labels, three encounter times
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
            const bool overlap = std::min(boxes[i].x1, boxes[j].x1) > std::max(boxes[i].x0, boxes[j].x0) + 1e-9 &&
                                 std::min(boxes[i].y1, boxes[j].y1) > std::max(boxes[i].y0, boxes[j].y0) + 1e-9;
            CHECK_FALSE(overlap);
        }
}
