// map_server maps: YAML metadata (yaml-cpp) + PGM image <-> OccupancyGrid <-> Costmap2D.
#include "emonav/costmap/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "emonav/core/detail/regular_file.hpp"
#include "emonav/core/error.hpp"

namespace emonav::costmap {
namespace {

namespace fs = std::filesystem;

YAML::Node required_key(const YAML::Node& root, const std::string& key, const std::string& path) {
    const YAML::Node node = root[key];
    if (!node.IsDefined() || node.IsNull())
        throw field_error(path, key, "missing", "required map_server key is absent");
    return node;
}

double read_double(const YAML::Node& node, const std::string& field, const std::string& path) {
    if (!node.IsScalar()) throw field_error(path, field, "non-scalar", "expected a number");
    try {
        return node.as<double>();
    } catch (const YAML::Exception&) {
        throw field_error(path, field, node.Scalar(), "expected a number");
    }
}

bool read_negate(const YAML::Node& node, const std::string& path) {
    if (!node.IsScalar()) throw field_error(path, "negate", "non-scalar", "expected 0 or 1");
    try {
        const int value = node.as<int>();
        if (value == 0 || value == 1) return value == 1;
        throw field_error(path, "negate", value, "expected 0 or 1");
    } catch (const YAML::Exception&) {
    }
    try {
        return node.as<bool>();
    } catch (const YAML::Exception&) {
        throw field_error(path, "negate", node.Scalar(), "expected 0 or 1");
    }
}

MapMetadata parse_metadata(const YAML::Node& root, const std::string& path) {
    if (!root.IsMap()) throw field_error(path, "document", "not a mapping", "expected a map_server YAML mapping");
    MapMetadata meta;

    const YAML::Node image = required_key(root, "image", path);
    if (!image.IsScalar() || image.Scalar().empty())
        throw field_error(path, "image", image.IsScalar() ? image.Scalar() : "non-scalar", "expected a file name");
    meta.image = image.Scalar();

    meta.resolution = read_double(required_key(root, "resolution", path), "resolution", path);
    require(std::isfinite(meta.resolution) && meta.resolution > 0.0, path, "resolution", meta.resolution,
            "must be finite and > 0");

    const YAML::Node origin = required_key(root, "origin", path);
    if (!origin.IsSequence() || origin.size() != 3)
        throw field_error(path, "origin", origin.IsSequence() ? std::to_string(origin.size()) + " elements" : "not a list",
                          "expected [x, y, yaw]");
    const double ox = read_double(origin[0], "origin[0]", path);
    const double oy = read_double(origin[1], "origin[1]", path);
    const double oyaw = read_double(origin[2], "origin[2]", path);
    require(std::isfinite(ox), path, "origin[0]", ox, "must be finite");
    require(std::isfinite(oy), path, "origin[1]", oy, "must be finite");
    require(std::isfinite(oyaw), path, "origin[2]", oyaw, "must be finite");
    meta.origin = core::Vec2(ox, oy);
    meta.origin_yaw = oyaw;

    meta.negate = read_negate(required_key(root, "negate", path), path);
    meta.occupied_thresh = read_double(required_key(root, "occupied_thresh", path), "occupied_thresh", path);
    meta.free_thresh = read_double(required_key(root, "free_thresh", path), "free_thresh", path);
    require(std::isfinite(meta.occupied_thresh) && meta.occupied_thresh >= 0.0 && meta.occupied_thresh <= 1.0, path,
            "occupied_thresh", meta.occupied_thresh, "must be in [0, 1]");
    require(std::isfinite(meta.free_thresh) && meta.free_thresh >= 0.0 && meta.free_thresh <= 1.0, path,
            "free_thresh", meta.free_thresh, "must be in [0, 1]");
    require(meta.free_thresh < meta.occupied_thresh, path, "free_thresh", meta.free_thresh,
            "must be below occupied_thresh = " + detail::to_text(meta.occupied_thresh));

    const YAML::Node mode = root["mode"];
    if (mode.IsDefined() && !mode.IsNull()) {
        if (!mode.IsScalar()) throw field_error(path, "mode", "non-scalar", "expected trinary, scale or raw");
        meta.mode = parse_map_mode(mode.Scalar(), path);
    }
    return meta;
}

/// map_server's conversion of one pixel (image_loader.cpp), shade = value / maxval in [0, 1].
std::int8_t pixel_to_occupancy(unsigned value, unsigned maxval, const MapMetadata& meta) {
    if (meta.mode == MapMode::raw) {
        unsigned v = maxval == 255 ? value : static_cast<unsigned>(std::lround(255.0 * value / maxval));
        if (meta.negate) v = 255 - v;
        if (v == 255) return -1;
        return static_cast<std::int8_t>(std::min(v, 100u));
    }
    const double shade = static_cast<double>(value) / static_cast<double>(maxval);
    const double occ = meta.negate ? shade : 1.0 - shade;
    if (occ > meta.occupied_thresh) return 100;
    if (occ < meta.free_thresh) return 0;
    if (meta.mode == MapMode::trinary) return -1;
    const double ratio = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
    return static_cast<std::int8_t>(1.0 + 98.0 * ratio);
}

std::string format_double(double v) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
    return std::string(buffer, result.ptr);
}

}  // namespace

MapMode parse_map_mode(const std::string& text, const std::string& where) {
    if (text == "trinary") return MapMode::trinary;
    if (text == "scale") return MapMode::scale;
    if (text == "raw") return MapMode::raw;
    throw field_error(where, "mode", text, "expected trinary, scale or raw");
}

const char* to_string(MapMode mode) {
    switch (mode) {
        case MapMode::trinary: return "trinary";
        case MapMode::scale: return "scale";
        case MapMode::raw: return "raw";
    }
    return "trinary";
}

void MapInterpretation::validate() const {
    require(lethal_threshold >= 1 && lethal_threshold <= 100, "MapInterpretation", "lethal_threshold",
            lethal_threshold, "must be in 1..100");
}

void MapSaveOptions::validate() const {
    require(threshold_free >= 0 && threshold_free <= 100, "MapSaveOptions", "threshold_free", threshold_free,
            "must be in 0..100");
    require(threshold_occupied > threshold_free && threshold_occupied <= 100, "MapSaveOptions",
            "threshold_occupied", threshold_occupied, "must be in (threshold_free, 100]");
}

OccupancyGrid load_occupancy_grid(const std::string& yaml_path) {
    core::detail::require_regular_file_or_absent(yaml_path, yaml_path, "file");
    YAML::Node root;
    try {
        root = YAML::LoadFile(yaml_path);
    } catch (const YAML::BadFile&) {
        throw field_error(yaml_path, "file", yaml_path, "cannot open the map YAML");
    } catch (const YAML::Exception& e) {
        throw field_error(yaml_path, "yaml", e.what(), "malformed YAML");
    }
    const MapMetadata meta = parse_metadata(root, yaml_path);

    fs::path image_path(meta.image);
    if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
    const PgmImage image = read_pgm(image_path.string());

    OccupancyGrid grid;
    grid.width = image.width;
    grid.height = image.height;
    grid.meta = meta;
    grid.data.resize(image.pixels.size());
    for (unsigned j = 0; j < image.height; ++j) {
        const std::size_t src = static_cast<std::size_t>(j) * image.width;
        const std::size_t dst = static_cast<std::size_t>(image.height - 1 - j) * image.width;  // y up
        for (unsigned i = 0; i < image.width; ++i)
            grid.data[dst + i] = pixel_to_occupancy(image.pixels[src + i], image.maxval, meta);
    }
    return grid;
}

Costmap2D occupancy_to_costmap(const OccupancyGrid& grid, const MapInterpretation& interpretation) {
    interpretation.validate();
    require(grid.data.size() == static_cast<std::size_t>(grid.width) * grid.height, "OccupancyGrid", "data.size()",
            grid.data.size(), "must equal width * height");
    Costmap2D map(grid.width, grid.height, grid.meta.resolution, grid.meta.origin);
    std::uint8_t* out = map.data();
    const double threshold = interpretation.lethal_threshold;
    for (std::size_t i = 0; i < grid.data.size(); ++i) {
        const int v = grid.data[i];
        std::uint8_t c;
        if (v < 0) c = interpretation.track_unknown_space ? cost::unknown : cost::free_space;
        else if (v >= interpretation.lethal_threshold) c = cost::lethal;
        else if (interpretation.trinary_costmap) c = cost::free_space;
        else c = static_cast<std::uint8_t>(v / threshold * cost::lethal);
        out[i] = c;
    }
    return map;
}

Costmap2D load_map(const std::string& yaml_path, const MapInterpretation& interpretation) {
    return occupancy_to_costmap(load_occupancy_grid(yaml_path), interpretation);
}

int cost_to_occupancy(std::uint8_t c) {
    if (c == cost::unknown) return -1;
    if (c >= cost::inscribed) return 100;
    return static_cast<int>(std::lround(c * 100.0 / cost::lethal));
}

void save_map(const Costmap2D& map, const std::string& yaml_path, const MapSaveOptions& options) {
    options.validate();
    require(map.cell_count() > 0, yaml_path, "map", "0 cells", "cannot save an empty map");
    fs::path pgm_path(yaml_path);
    pgm_path.replace_extension(".pgm");
    require(pgm_path.filename() != fs::path(yaml_path).filename(), yaml_path, "file", yaml_path,
            "the YAML path must not end in .pgm");

    PgmImage image;
    image.width = map.size_x();
    image.height = map.size_y();
    image.pixels.resize(map.cell_count());
    for (unsigned my = 0; my < map.size_y(); ++my) {
        const std::size_t row = static_cast<std::size_t>(map.size_y() - 1 - my) * map.size_x();  // top row first
        for (unsigned mx = 0; mx < map.size_x(); ++mx) {
            const int occ = cost_to_occupancy(map.cost(mx, my));
            std::uint16_t pixel = 205;  // map_saver: unknown
            if (occ >= 0 && occ <= options.threshold_free) pixel = 254;
            else if (occ >= options.threshold_occupied) pixel = 0;
            image.pixels[row + mx] = pixel;
        }
    }
    write_pgm(image, pgm_path.string());

    std::ofstream out(yaml_path, std::ios::trunc);
    if (!out) throw field_error(yaml_path, "file", yaml_path, "cannot open for writing");
    out << "image: " << pgm_path.filename().string() << "\n"
        << "resolution: " << format_double(map.resolution()) << "\n"
        << "origin: [" << format_double(map.origin().x()) << ", " << format_double(map.origin().y()) << ", 0.0]\n"
        << "negate: 0\n"
        << "occupied_thresh: 0.65\n"
        << "free_thresh: 0.196\n"
        << "mode: trinary\n";
    out.close();
    if (!out) throw field_error(yaml_path, "file", yaml_path, "write failed");
}

}  // namespace emonav::costmap
