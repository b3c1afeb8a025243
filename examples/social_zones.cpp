// The same scene -- Pepper at the left, one standing person, a wall above them -- as the social layer writes
// it into a 6 m x 6 m local costmap, once for a happy, once for a neutral and once for an angry person
// (personal radii 0.5 / 1.0 / 1.5 m, the paper's values). Writes, in the current directory:
//   social_zones_happy.pgm, social_zones_neutral.pgm, social_zones_angry.pgm   (costs as grey levels)
//   social_zones.svg                                                            (the three side by side)
// and prints the radius and the number of cells in the zone and in the Gaussian for each.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "emonav/costmap/map_io.hpp"
#include "emonav/costmap/social_layer.hpp"
#include "emonav/proxemics.hpp"

namespace en = emonav;
using en::core::Vec2;
using en::costmap::Costmap2D;

namespace {

constexpr double kResolution = 0.05;  // [m/cell], costmap_2d's usual local resolution
constexpr unsigned kCells = 120;      // 6 m x 6 m
const Vec2 kOrigin(-3.0, -3.0);
const Vec2 kRobot(-2.2, -0.6);
const Vec2 kPerson(0.4, 0.0);
constexpr double kWallY = 1.9;  // [m] a wall along x, 0.1 m thick

/// The scene for one emotion: the wall as lethal cells, then the social layer, as one layered-costmap cycle.
Costmap2D render(en::proxemics::Emotion emotion, double& radius_out) {
    Costmap2D map(kCells, kCells, kResolution, kOrigin, en::costmap::cost::free_space);
    map.fill(map.window_of(Vec2(-3.0, kWallY), Vec2(3.0, kWallY + 0.1)), en::costmap::cost::lethal);

    en::proxemics::Person person;
    person.id = 1;
    person.position = kPerson;
    person.emotion = emotion;
    const en::proxemics::ProxemicsPolicy policy;  // happy 0.5, neutral 1.0, angry 1.5 m
    radius_out = policy.radius(person);

    en::costmap::SocialLayer social;  // ROS social_navigation_layers Gaussian around the zone
    social.set_people({person}, policy, 0.0);
    en::costmap::WorldBounds bounds;
    en::costmap::UpdateContext context;
    context.robot = en::core::Pose2(kRobot, 0.0);
    social.update_bounds(context, bounds);
    social.update_costs(map, map.window_of(Vec2(bounds.min_x, bounds.min_y), Vec2(bounds.max_x, bounds.max_y)));
    return map;
}

/// Grey level of a cost: free white, graded darker, lethal black, unknown mid grey.
unsigned grey(std::uint8_t c) {
    if (c == en::costmap::cost::unknown) return 128;
    return 255u - c;
}

void write_pgm(const Costmap2D& map, const std::string& path) {
    en::costmap::PgmImage image;
    image.width = map.size_x();
    image.height = map.size_y();
    image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
    for (unsigned y = 0; y < map.size_y(); ++y)  // PGM: top row first; map row 0 is at the bottom
        for (unsigned x = 0; x < map.size_x(); ++x)
            image.pixels[static_cast<std::size_t>(map.size_y() - 1 - y) * image.width + x] =
                static_cast<std::uint16_t>(grey(map.cost(x, y)));
    en::costmap::write_pgm(image, path);
}

/// Colour of a cost band in the SVG: zone red, Gaussian in 8 bands from orange to pale yellow, wall black.
const char* colour(std::uint8_t c) {
    if (c >= en::costmap::cost::lethal) return "#000000";
    if (c >= en::costmap::cost::inscribed) return "#c0392b";
    static constexpr const char* bands[8] = {"#fff7d6", "#ffeeb0", "#ffe08a", "#ffd166",
                                             "#ffbf47", "#ffa82e", "#ff8f1f", "#f57413"};
    const int band = std::min(7, static_cast<int>(c) * 8 / 78);
    return bands[band];
}

/// One panel: the grid as horizontal runs of equal colour, the zone circle, the robot and a title.
void svg_panel(std::ofstream& out, const Costmap2D& map, double offset_px, double scale, const std::string& title,
               double radius) {
    const double h = map.size_y() * scale;
    out << "<g transform=\"translate(" << offset_px << ",30)\">\n";
    out << "<rect x=\"0\" y=\"0\" width=\"" << map.size_x() * scale << "\" height=\"" << h
        << "\" fill=\"#ffffff\" stroke=\"#888\"/>\n";
    for (unsigned y = 0; y < map.size_y(); ++y) {
        unsigned x = 0;
        while (x < map.size_x()) {
            const std::uint8_t c = map.cost(x, y);
            const char* col = colour(c);
            unsigned end = x + 1;
            while (end < map.size_x() && colour(map.cost(end, y)) == col) ++end;
            if (c != 0)
                out << "<rect x=\"" << x * scale << "\" y=\"" << h - (y + 1) * scale << "\" width=\""
                    << (end - x) * scale << "\" height=\"" << scale << "\" fill=\"" << col << "\"/>\n";
            x = end;
        }
    }
    const auto px = [&](const Vec2& w) {
        return Vec2((w.x() - map.origin().x()) / map.resolution() * scale,
                    h - (w.y() - map.origin().y()) / map.resolution() * scale);
    };
    const Vec2 p = px(kPerson), r = px(kRobot);
    const double per_m = scale / map.resolution();
    out << "<circle cx=\"" << p.x() << "\" cy=\"" << p.y() << "\" r=\"" << radius * per_m
        << "\" fill=\"none\" stroke=\"#7b241c\" stroke-dasharray=\"4 3\"/>\n";
    out << "<circle cx=\"" << p.x() << "\" cy=\"" << p.y() << "\" r=\"" << 0.2 * per_m << "\" fill=\"#2c3e50\"/>\n";
    out << "<circle cx=\"" << r.x() << "\" cy=\"" << r.y() << "\" r=\"" << 0.3 * per_m
        << "\" fill=\"#2e86c1\" fill-opacity=\"0.8\"/>\n";
    out << "<text x=\"" << map.size_x() * scale / 2
        << "\" y=\"-10\" text-anchor=\"middle\" font-family=\"sans-serif\" "
           "font-size=\"14\">"
        << title << "</text>\n</g>\n";
}

}  // namespace

int main() {
    try {
        const en::proxemics::Emotion emotions[3] = {en::proxemics::Emotion::happy, en::proxemics::Emotion::neutral,
                                                    en::proxemics::Emotion::angry};
        std::vector<Costmap2D> maps;
        double radii[3] = {0, 0, 0};
        std::printf("%-8s %10s %11s %15s %22s\n", "emotion", "radius_m", "zone_cells", "gaussian_cells",
                    "robot_to_zone_edge_m");
        for (int i = 0; i < 3; ++i) {
            maps.push_back(render(emotions[i], radii[i]));
            const std::string name = std::string("social_zones_") + std::string(to_string(emotions[i])) + ".pgm";
            write_pgm(maps.back(), name);
            long zone = 0, graded = 0;
            for (unsigned y = 0; y < kCells; ++y)
                for (unsigned x = 0; x < kCells; ++x) {
                    const std::uint8_t c = maps.back().cost(x, y);
                    if (c == en::costmap::cost::inscribed) ++zone;
                    else if (c > 0 && c < en::costmap::cost::inscribed) ++graded;
                }
            std::printf("%-8s %10.2f %11ld %15ld %22.2f\n", std::string(to_string(emotions[i])).c_str(), radii[i], zone,
                        graded, (kPerson - kRobot).norm() - radii[i]);
        }
        const double scale = 3.0;  // px per cell
        const double panel = kCells * scale;
        std::ofstream svg("social_zones.svg");
        if (!svg) throw en::Error("social_zones.svg: cannot be written");
        svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 3 * panel + 80 << "\" height=\"" << panel + 60
            << "\" viewBox=\"0 0 " << 3 * panel + 80 << " " << panel + 60 << "\">\n";
        for (int i = 0; i < 3; ++i) {
            char title[96];
            std::snprintf(title, sizeof title, "%s: personal radius %.1f m",
                          std::string(to_string(emotions[i])).c_str(), radii[i]);
            svg_panel(svg, maps[static_cast<std::size_t>(i)], 20 + i * (panel + 20), scale, title, radii[i]);
        }
        svg << "</svg>\n";
        if (!svg) throw en::Error("social_zones.svg: write failed");
        std::printf("wrote social_zones_{happy,neutral,angry}.pgm and social_zones.svg\n");
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "social_zones: %s\n", e.what());
        return 1;
    }
}
