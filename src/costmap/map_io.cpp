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
#include "pgm_raster.hpp"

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
        throw field_error(path, "origin",
                          origin.IsSequence() ? std::to_string(origin.size()) + " elements" : "not a list",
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
    require(std::isfinite(meta.free_thresh) && meta.free_thresh >= 0.0 && meta.free_thresh <= 1.0, path, "free_thresh",
            meta.free_thresh, "must be in [0, 1]");
    require(meta.free_thresh < meta.occupied_thresh, path, "free_thresh", meta.free_thresh,
            "must be below occupied_thresh = " + emonav::detail::to_text(meta.occupied_thresh));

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
    require(lethal_threshold >= 1 && lethal_threshold <= 100, "MapInterpretation", "lethal_threshold", lethal_threshold,
            "must be in 1..100");
}

void MapSaveOptions::validate() const {
    require(threshold_free >= 0 && threshold_free <= 100, "MapSaveOptions", "threshold_free", threshold_free,
            "must be in 0..100");
    require(threshold_occupied > threshold_free && threshold_occupied <= 100, "MapSaveOptions", "threshold_occupied",
            threshold_occupied, "must be in (threshold_free, 100]");
}

namespace {

/// A map YAML's metadata and the path of its image (relative paths resolved against the YAML's folder).
struct MapSource {
    MapMetadata meta;
    std::string image_path;
};

MapSource read_map_yaml(const std::string& yaml_path) {
    core::detail::require_regular_file_or_absent(yaml_path, yaml_path, "file");
    YAML::Node root;
    try {
        root = YAML::LoadFile(yaml_path);
    } catch (const YAML::BadFile&) {
        throw field_error(yaml_path, "file", yaml_path, "cannot open the map YAML");
    } catch (const YAML::Exception& e) {
        throw field_error(yaml_path, "yaml", e.what(), "malformed YAML");
    }
    MapSource source;
    source.meta = parse_metadata(root, yaml_path);
    fs::path image_path(source.meta.image);
    if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
    source.image_path = image_path.string();
    return source;
}

/// costmap_2d's static layer reading of one occupancy value.
std::uint8_t occupancy_cost(int v, const MapInterpretation& interpretation) {
    if (v < 0) return interpretation.track_unknown_space ? cost::unknown : cost::free_space;
    if (v >= interpretation.lethal_threshold) return cost::lethal;
    if (interpretation.trinary_costmap) return cost::free_space;
    return static_cast<std::uint8_t>(v / static_cast<double>(interpretation.lethal_threshold) * cost::lethal);
}

}  // namespace

OccupancyGrid load_occupancy_grid(const std::string& yaml_path) {
    const MapSource source = read_map_yaml(yaml_path);
    const MapMetadata& meta = source.meta;
    const PgmImage image = read_pgm(source.image_path);

    OccupancyGrid grid;
    grid.width = image.width;
    grid.height = image.height;
    grid.meta = meta;
    grid.data.resize(image.pixels.size());
    // One conversion per possible pixel value (maxval + 1 of them), then a lookup per pixel.
    std::vector<std::int8_t> occupancy(static_cast<std::size_t>(image.maxval) + 1);
    for (unsigned v = 0; v <= image.maxval; ++v) occupancy[v] = pixel_to_occupancy(v, image.maxval, meta);
    for (unsigned j = 0; j < image.height; ++j) {
        const std::uint16_t* src = image.pixels.data() + static_cast<std::size_t>(j) * image.width;
        std::int8_t* dst = grid.data.data() + static_cast<std::size_t>(image.height - 1 - j) * image.width;  // y up
        for (unsigned i = 0; i < image.width; ++i) dst[i] = occupancy[src[i]];
    }
    return grid;
}

Costmap2D occupancy_to_costmap(const OccupancyGrid& grid, const MapInterpretation& interpretation) {
    interpretation.validate();
    require(grid.data.size() == static_cast<std::size_t>(grid.width) * grid.height, "OccupancyGrid", "data.size()",
            grid.data.size(), "must equal width * height");
    Costmap2D map(grid.width, grid.height, grid.meta.resolution, grid.meta.origin);
    std::uint8_t costs[256];
    for (int v = -128; v < 128; ++v) costs[static_cast<std::uint8_t>(v)] = occupancy_cost(v, interpretation);
    std::uint8_t* out = map.data();
    const std::int8_t* in = grid.data.data();
    for (std::size_t i = 0; i < grid.data.size(); ++i) out[i] = costs[static_cast<std::uint8_t>(in[i])];
    return map;
}

Costmap2D load_map(const std::string& yaml_path, const MapInterpretation& interpretation) {
    // 8-bit binary images (what map_saver writes) go from the file's bytes to costs through one table of
    // 256 entries, without the intermediate image and occupancy grid; anything else takes the general path.
    const MapSource source = read_map_yaml(yaml_path);
    const detail::PgmRaster raster = detail::read_pgm_raster(source.image_path);
    if (!raster.binary || raster.maxval > 255)
        return occupancy_to_costmap(load_occupancy_grid(yaml_path), interpretation);
    interpretation.validate();
    std::uint8_t costs[256];
    bool valid[256];
    for (unsigned v = 0; v < 256; ++v) {
        valid[v] = v <= raster.maxval;
        costs[v] = valid[v] ? occupancy_cost(pixel_to_occupancy(v, raster.maxval, source.meta), interpretation) : 0;
    }
    const unsigned char* pixels = raster.bytes.data() + raster.offset;
    const std::size_t count = static_cast<std::size_t>(raster.width) * raster.height;
    bool all_valid = true;
    for (std::size_t i = 0; i < count; ++i) all_valid &= valid[pixels[i]];
    // A pixel above maxval: the general path reports it, naming the value.
    if (!all_valid) return occupancy_to_costmap(load_occupancy_grid(yaml_path), interpretation);
    Costmap2D map(raster.width, raster.height, source.meta.resolution, source.meta.origin);
    for (unsigned j = 0; j < raster.height; ++j) {
        const unsigned char* src = pixels + static_cast<std::size_t>(j) * raster.width;
        std::uint8_t* dst = map.data() + static_cast<std::size_t>(raster.height - 1 - j) * raster.width;  // y up
        for (unsigned i = 0; i < raster.width; ++i) dst[i] = costs[src[i]];
    }
    return map;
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
