// Scenario YAML loading with strict key and value checks.
#include "emonav/sim/scenario.hpp"
#include "emonav/core/detail/regular_file.hpp"

#include <yaml-cpp/yaml.h>

#include "emonav/costmap/map_io.hpp"
#include "emonav/sim/initial_overlap.hpp"
#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace emonav::sim {

using core::Vec2;

Obstacle Obstacle::box(const Vec2& center, const Vec2& size, double yaw) {
    const Eigen::Rotation2Dd r(yaw);
    const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
    Obstacle o;
    o.vertices = {center + r * Vec2(hx, -hy), center + r * Vec2(hx, hy), center + r * Vec2(-hx, hy),
                  center + r * Vec2(-hx, -hy)};
    return o;
}

std::vector<Vec2> Furniture::leg_centers() const {
    if (kind == Kind::post) return {center};
    const Eigen::Rotation2Dd r(yaw);
    const double ix = 0.5 * size.x() - 1.5 * leg_radius, iy = 0.5 * size.y() - 1.5 * leg_radius;
    return {center + r * Vec2(ix, iy), center + r * Vec2(-ix, iy), center + r * Vec2(-ix, -iy),
            center + r * Vec2(ix, -iy)};
}

Furniture Furniture::post(const Vec2& center, double radius) {
    Furniture f;
    f.kind = Kind::post;
    f.center = center;
    f.leg_radius = radius;
    f.size = Vec2(2.0 * radius, 2.0 * radius);
    return f;
}

std::string_view to_string(Clothing c) {
    switch (c) {
        case Clothing::none: return "none";
        case Clothing::skirt: return "skirt";
        case Clothing::coat: return "coat";
    }
    return "none";
}

Clothing parse_clothing(std::string_view text, std::string_view where) {
    for (Clothing c : {Clothing::none, Clothing::skirt, Clothing::coat})
        if (text == to_string(c)) return c;
    throw field_error(where, "clothing", text, "expected none, skirt or coat");
}

std::string_view to_string(Behaviour b) {
    switch (b) {
        case Behaviour::standing: return "standing";
        case Behaviour::waypoints: return "waypoints";
        case Behaviour::social_force: return "social_force";
    }
    return "standing";
}

namespace {

bool strictly_convex_ccw(const std::vector<Vec2>& v) {
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 e1 = v[(i + 1) % n] - v[i], e2 = v[(i + 2) % n] - v[(i + 1) % n];
        if (e1.x() * e2.y() - e1.y() * e2.x() <= 1e-12) return false;
    }
    return true;
}

// Reads YAML into a Scenario, naming "<file>: <key path>" in every error.
class Reader : public detail::YamlReader {
public:
    explicit Reader(std::string source) : YamlReader(std::move(source)) {}

    Vec2 point(const YAML::Node& n, const std::string& key) const {
        const auto v = numbers(n, key, 2, 2);
        return {v[0], v[1]};
    }
    core::Pose2 pose(const YAML::Node& n, const std::string& key) const {
        const auto v = numbers(n, key, 2, 3);
        return {v[0], v[1], v.size() == 3 ? core::normalize_angle(v[2]) : 0.0};
    }
    Vec2 positive_size(const YAML::Node& n, const std::string& key) const {
        const Vec2 s = point(n, key);
        if (!(s.x() > 0.0 && s.y() > 0.0)) fail(key, text(n), "sizes must be > 0");
        return s;
    }

    void laser(const YAML::Node& n, LaserParams& lp) const {
        if (n.IsScalar()) {
            lp = LaserParams::from_preset(n.Scalar(), source() + ": laser");
            return;
        }
        keys(n, "laser",
             {"preset", "beams", "fov_deg", "range_min", "range_max", "rate", "noise_std", "dropout", "mixed_pixels",
              "mount"});
        if (n["preset"]) lp = LaserParams::from_preset(string(n["preset"], "laser.preset"), source() + ": laser");
        if (n["beams"]) lp.beams = static_cast<int>(number_in(n["beams"], "laser.beams", 2, 100000, "[2, 100000]"));
        if (n["fov_deg"]) lp.fov = core::deg_to_rad(number_in(n["fov_deg"], "laser.fov_deg", 1e-6, 360.0, "(0, 360]"));
        if (n["range_min"]) lp.range_min = number_in(n["range_min"], "laser.range_min", 0.0, 1e6, "[0, 1e6]");
        if (n["range_max"]) lp.range_max = number_in(n["range_max"], "laser.range_max", 1e-6, 1e6, "(0, 1e6]");
        if (n["rate"]) lp.rate_hz = number_in(n["rate"], "laser.rate", 1e-6, 1e4, "(0, 1e4] Hz");
        if (n["noise_std"]) lp.noise_std = number_in(n["noise_std"], "laser.noise_std", 0.0, 10.0, "[0, 10] m");
        if (n["dropout"]) lp.dropout = number_in(n["dropout"], "laser.dropout", 0.0, 0.999999, "[0, 1)");
        if (n["mixed_pixels"]) lp.mixed_pixels = number_in(n["mixed_pixels"], "laser.mixed_pixels", 0.0, 1.0, "[0, 1]");
        if (n["mount"]) lp.mount = pose(n["mount"], "laser.mount");
        if (n["beams"] || n["fov_deg"]) {
            if (lp.preset == "pepper") lp.blank_ranges.clear();
            lp.preset = "custom";
        }
        if (lp.range_max <= lp.range_min) fail("laser.range_max", std::to_string(lp.range_max), "must be > range_min");
    }

    void world(const YAML::Node& n, Scenario& s) const {
        keys(n, "world", {"map", "resolution", "bounds", "walls", "obstacles", "furniture"});
        if (n["map"]) {
            std::filesystem::path p = string(n["map"], "world.map");
            if (p.is_relative() && !source().empty() && source().front() != '<')
                p = std::filesystem::path(source()).parent_path() / p;
            s.map_file = p.string();
            s.walls = false;  // the map has its own walls
        }
        if (n["resolution"])
            s.map_resolution = number_in(n["resolution"], "world.resolution", 0.005, 1.0, "[0.005, 1] m");
        if (n["bounds"]) {
            const auto b = numbers(n["bounds"], "world.bounds", 4, 4);
            s.bounds_min = Vec2(b[0], b[1]);
            s.bounds_max = Vec2(b[2], b[3]);
            if (!(b[2] > b[0] && b[3] > b[1]))
                fail("world.bounds", text(n["bounds"]), "expected [xmin, ymin, xmax, ymax] with max > min");
            if ((b[2] - b[0]) * (b[3] - b[1]) > 1e6) fail("world.bounds", text(n["bounds"]), "area must be <= 1e6 m^2");
        } else if (s.map_file.empty()) {
            fail("world.bounds", "", "required when world.map is not given");
        } else {
            // The map's extent.
            const costmap::Costmap2D map = costmap::load_map(s.map_file);
            s.bounds_min = map.origin();
            s.bounds_max = map.origin() + core::Vec2(map.size_x_m(), map.size_y_m());
        }
        if (n["walls"]) s.walls = boolean(n["walls"], "world.walls");
        if (const YAML::Node obs = n["obstacles"]) {
            if (!obs.IsSequence()) fail("world.obstacles", text(obs), "must be a list");
            for (std::size_t i = 0; i < obs.size(); ++i) {
                const std::string k = "world.obstacles[" + std::to_string(i) + "]";
                const YAML::Node o = obs[i];
                keys(o, k, {"box", "polygon"});
                if (o["box"] && o["polygon"]) fail(k, text(o), "give either box or polygon");
                if (o["box"]) {
                    const YAML::Node b = o["box"];
                    keys(b, k + ".box", {"center", "size", "yaw"});
                    if (!b["center"] || !b["size"]) fail(k + ".box", text(b), "needs center and size");
                    s.obstacles.push_back(Obstacle::box(point(b["center"], k + ".box.center"),
                                                        positive_size(b["size"], k + ".box.size"),
                                                        b["yaw"] ? number(b["yaw"], k + ".box.yaw") : 0.0));
                } else if (o["polygon"]) {
                    const YAML::Node p = o["polygon"];
                    if (!p.IsSequence() || p.size() < 3 || p.size() > 8)
                        fail(k + ".polygon", text(p), "must list 3 to 8 [x, y] vertices");
                    Obstacle ob;
                    for (std::size_t j = 0; j < p.size(); ++j)
                        ob.vertices.push_back(point(p[j], k + ".polygon[" + std::to_string(j) + "]"));
                    double area = 0.0;
                    for (std::size_t j = 0; j < ob.vertices.size(); ++j) {
                        const Vec2& a = ob.vertices[j];
                        const Vec2& b = ob.vertices[(j + 1) % ob.vertices.size()];
                        area += a.x() * b.y() - a.y() * b.x();
                    }
                    if (area < 0.0) std::reverse(ob.vertices.begin(), ob.vertices.end());
                    if (!strictly_convex_ccw(ob.vertices)) fail(k + ".polygon", text(p), "must be strictly convex");
                    if (std::abs(area) < 1e-4) fail(k + ".polygon", text(p), "area is too small");
                    s.obstacles.push_back(ob);
                } else {
                    fail(k, text(o), "needs box or polygon");
                }
            }
        }
        if (const YAML::Node fur = n["furniture"]) {
            if (!fur.IsSequence()) fail("world.furniture", text(fur), "must be a list");
            for (std::size_t i = 0; i < fur.size(); ++i) {
                const std::string k = "world.furniture[" + std::to_string(i) + "]";
                const YAML::Node f = fur[i];
                keys(f, k, {"type", "center", "yaw", "size", "leg_radius"});
                Furniture fu;
                if (!f["type"]) fail(k + ".type", "", "required (table, chair or post)");
                const std::string type = string(f["type"], k + ".type");
                if (type == "table") {
                    fu.kind = Furniture::Kind::table;
                } else if (type == "chair") {
                    fu.kind = Furniture::Kind::chair;
                    fu.size = Vec2(0.45, 0.45);
                    fu.leg_radius = 0.015;
                } else if (type == "post") {
                    fu.kind = Furniture::Kind::post;
                    if (f["size"]) fail(k + ".size", text(f["size"]), "a post has no size, give its leg_radius");
                    if (!f["leg_radius"]) fail(k + ".leg_radius", "", "required for a post (its radius)");
                } else {
                    fail(k + ".type", type, "expected table, chair or post");
                }
                if (!f["center"]) fail(k + ".center", "", "required");
                fu.center = point(f["center"], k + ".center");
                if (f["yaw"]) fu.yaw = number(f["yaw"], k + ".yaw");
                if (fu.kind == Furniture::Kind::post) {
                    fu = Furniture::post(fu.center,
                                         number_in(f["leg_radius"], k + ".leg_radius", 0.005, 2.0, "[0.005, 2] m"));
                    s.furniture.push_back(fu);
                    continue;
                }
                if (f["size"]) fu.size = positive_size(f["size"], k + ".size");
                if (f["leg_radius"])
                    fu.leg_radius = number_in(f["leg_radius"], k + ".leg_radius", 0.002, 0.2, "[0.002, 0.2] m");
                if (fu.size.minCoeff() < 4.0 * fu.leg_radius)
                    fail(k + ".size", text(f["size"]), "too small for its legs");
                s.furniture.push_back(fu);
            }
        }
    }

    void robot(const YAML::Node& n, Scenario& s) const {
        keys(n, "robot",
             {"start", "goal", "goal_tolerance", "radius", "max_linear", "max_angular", "max_linear_acc",
              "max_angular_acc", "odom_noise_xy", "odom_noise_yaw"});
        if (!n["start"]) fail("robot.start", "", "required");
        if (!n["goal"]) fail("robot.goal", "", "required");
        s.robot_start = pose(n["start"], "robot.start");
        s.goal = pose(n["goal"], "robot.goal");
        if (n["goal_tolerance"])
            s.goal_tolerance = number_in(n["goal_tolerance"], "robot.goal_tolerance", 0.01, 10.0, "[0.01, 10] m");
        auto pos = [&](const char* key, double& field) {
            if (n[key]) field = number_in(n[key], std::string("robot.") + key, 1e-6, 1e3, "(0, 1e3]");
        };
        pos("radius", s.pepper.radius);
        pos("max_linear", s.pepper.max_linear);
        pos("max_angular", s.pepper.max_angular);
        pos("max_linear_acc", s.pepper.max_linear_acc);
        pos("max_angular_acc", s.pepper.max_angular_acc);
        if (n["odom_noise_xy"])
            s.pepper.odom_noise_xy = number_in(n["odom_noise_xy"], "robot.odom_noise_xy", 0.0, 1.0, "[0, 1]");
        if (n["odom_noise_yaw"])
            s.pepper.odom_noise_yaw = number_in(n["odom_noise_yaw"], "robot.odom_noise_yaw", 0.0, 1.0, "[0, 1]");
    }

    void people(const YAML::Node& n, Scenario& s) const {
        if (!n.IsSequence()) fail("people", text(n), "must be a list");
        std::set<int> ids;
        for (std::size_t i = 0; i < n.size(); ++i) {
            const std::string k = "people[" + std::to_string(i) + "]";
            const YAML::Node p = n[i];
            keys(p, k,
                 {"id", "emotion", "emotion_known", "age", "behaviour", "start", "waypoints", "loop", "speed",
                  "start_delay", "clothing"});
            PersonSpec ps;
            if (!p["id"]) fail(k + ".id", "", "required");
            ps.id = static_cast<int>(number_in(p["id"], k + ".id", 0, 1e9, "[0, 1e9]"));
            if (!ids.insert(ps.id).second) fail(k + ".id", text(p["id"]), "duplicate id");
            if (p["emotion"]) {
                const std::string e = string(p["emotion"], k + ".emotion");
                if (e != "happy" && e != "neutral" && e != "angry")
                    fail(k + ".emotion", e, "expected happy, neutral or angry");
                ps.emotion = proxemics::parse_emotion(e, source());
            }
            if (p["emotion_known"]) ps.emotion_known = boolean(p["emotion_known"], k + ".emotion_known");
            if (p["age"]) {
                const std::string a = string(p["age"], k + ".age");
                if (a != "child" && a != "adult" && a != "elderly")
                    fail(k + ".age", a, "expected child, adult or elderly");
                ps.age = proxemics::parse_age_group(a, source());
            }
            ps.body = LegParams::for_age(ps.age);
            ps.speed = ps.body.desired_speed;
            if (p["clothing"])
                ps.body.clothing = parse_clothing(string(p["clothing"], k + ".clothing"), source() + ": " + k);
            if (p["behaviour"]) {
                const std::string b = string(p["behaviour"], k + ".behaviour");
                if (b == "standing") ps.behaviour = Behaviour::standing;
                else if (b == "waypoints") ps.behaviour = Behaviour::waypoints;
                else if (b == "social_force") ps.behaviour = Behaviour::social_force;
                else fail(k + ".behaviour", b, "expected standing, waypoints or social_force");
            }
            if (!p["start"]) fail(k + ".start", "", "required");
            ps.start = pose(p["start"], k + ".start");
            if (const YAML::Node w = p["waypoints"]) {
                if (!w.IsSequence()) fail(k + ".waypoints", text(w), "must be a list of [x, y]");
                for (std::size_t j = 0; j < w.size(); ++j)
                    ps.waypoints.push_back(point(w[j], k + ".waypoints[" + std::to_string(j) + "]"));
            }
            if (ps.behaviour != Behaviour::standing && ps.waypoints.empty())
                fail(k + ".waypoints", "", "required for a walking behaviour");
            if (p["loop"]) ps.loop = boolean(p["loop"], k + ".loop");
            if (p["speed"]) ps.speed = number_in(p["speed"], k + ".speed", 0.0, 3.0, "[0, 3] m/s");
            if (p["start_delay"])
                ps.start_delay = number_in(p["start_delay"], k + ".start_delay", 0.0, 1e6, "[0, 1e6] s");
            s.people.push_back(ps);
        }
    }

    void scalars(const YAML::Node& n, const std::string& key, std::map<std::string, std::string>& out) const {
        if (!n.IsMap()) fail(key, text(n), "must be a mapping of name: value");
        for (const auto& kv : n) {
            if (!kv.first.IsScalar()) fail(key, text(kv.first), "keys must be plain names");
            const std::string k = kv.first.Scalar();
            if (!kv.second.IsScalar()) fail(key + "." + k, text(kv.second), "must be a scalar");
            out[k] = kv.second.Scalar();
        }
    }

    Scenario read(const YAML::Node& root) const {
        Scenario s;
        s.source = source();
        keys(root, "",
             {"name", "seed", "duration", "control_rate", "physics_substeps", "world", "robot", "laser", "people",
              "overrides", "expect", "description"});
        if (!root["name"]) fail("name", "", "required");
        s.name = string(root["name"], "name");
        if (s.name.empty()) fail("name", s.name, "must not be empty");
        for (char c : s.name)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
                fail("name", s.name, "only letters, digits, '_' and '-'");
        if (root["seed"]) {
            const double seed = number_in(root["seed"], "seed", 0.0, 9007199254740992.0, "[0, 2^53]");
            if (seed != std::floor(seed)) fail("seed", text(root["seed"]), "must be an integer");
            s.seed = static_cast<std::uint64_t>(seed);
        }
        if (root["duration"]) s.duration = number_in(root["duration"], "duration", 0.1, 86400.0, "[0.1, 86400] s");
        if (root["control_rate"])
            s.control_rate = number_in(root["control_rate"], "control_rate", 0.1, 1000.0, "[0.1, 1000] Hz");
        if (root["physics_substeps"])
            s.physics_substeps =
                static_cast<int>(number_in(root["physics_substeps"], "physics_substeps", 1, 1000, "[1, 1000]"));
        if (!root["world"]) fail("world", "", "required");
        world(root["world"], s);
        if (!root["robot"]) fail("robot", "", "required");
        robot(root["robot"], s);
        if (root["laser"]) laser(root["laser"], s.laser);
        if (root["people"]) people(root["people"], s);
        if (root["overrides"]) scalars(root["overrides"], "overrides", s.overrides);
        if (root["expect"]) {
            // Not the library's: `emonav sim` reads and checks the block itself. Only its shape is checked.
            std::map<std::string, std::string> expect;
            scalars(root["expect"], "expect", expect);
        }
        s.validate();
        require_no_initial_overlap(s);
        return s;
    }
};

}  // namespace

void Scenario::validate() const {
    const std::string where = source.empty() ? std::string("Scenario") : source;
    require(std::isfinite(duration) && duration > 0.0, where, "duration", duration, "must be > 0");
    require(std::isfinite(control_rate) && control_rate > 0.0, where, "control_rate", control_rate, "must be > 0");
    require(physics_substeps >= 1, where, "physics_substeps", physics_substeps, "must be >= 1");
    require(std::isfinite(map_resolution) && map_resolution > 0.0, where, "world.resolution", map_resolution,
            "must be > 0");
    require(bounds_min.allFinite() && bounds_max.allFinite() && (bounds_max - bounds_min).minCoeff() > 0.0, where,
            "world.bounds", (bounds_max - bounds_min).transpose(), "must be finite with max > min");
    robot_start.validate(where + ": robot.start");
    goal.validate(where + ": robot.goal");
    pepper.validate(where + ": robot");
    laser.validate(where + ": laser");
    social_force.validate(where + ": social_force");
    auto inside = [&](const Vec2& p) {
        return p.x() > bounds_min.x() && p.y() > bounds_min.y() && p.x() < bounds_max.x() && p.y() < bounds_max.y();
    };
    require(inside(robot_start.position), where, "robot.start", robot_start.position.transpose(),
            "must lie inside world.bounds");
    require(inside(goal.position), where, "robot.goal", goal.position.transpose(), "must lie inside world.bounds");
    for (std::size_t i = 0; i < obstacles.size(); ++i)
        require(obstacles[i].vertices.size() >= 3 && obstacles[i].vertices.size() <= 8, where,
                "world.obstacles[" + std::to_string(i) + "].vertices", obstacles[i].vertices.size(), "must be 3 to 8");
    for (std::size_t i = 0; i < people.size(); ++i) {
        const std::string k = "people[" + std::to_string(i) + "]";
        require(people[i].emotion != proxemics::Emotion::unknown, where, k + ".emotion", "unknown",
                "a person's true emotion must be happy, neutral or angry");
        require(inside(people[i].start.position), where, k + ".start", people[i].start.position.transpose(),
                "must lie inside world.bounds");
        people[i].body.validate(where + ": " + k + ".body");
        require(std::isfinite(people[i].speed) && people[i].speed >= 0.0, where, k + ".speed", people[i].speed,
                "must be >= 0");
    }
}

Scenario parse_scenario(std::string_view yaml_text, const std::string& source) {
    YAML::Node root;
    try {
        root = YAML::Load(std::string(yaml_text));
    } catch (const YAML::Exception& e) {
        throw Error(source + ": malformed YAML: " + e.what());
    }
    try {
        return Reader(source).read(root);
    } catch (const YAML::Exception& e) {
        // Every field is checked before conversion; this only turns an unforeseen yaml-cpp conversion
        // failure into the library's error type instead of letting a foreign exception escape.
        throw Error(source + ": bad YAML value: " + e.what());
    }
}

Scenario load_scenario(const std::string& path) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open scenario file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_scenario(text.str(), path);
}

}  // namespace emonav::sim
