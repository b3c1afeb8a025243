#pragma once
/// \file
/// map_server maps (a YAML file plus a PGM image) to and from Costmap2D, following ROS 1's map_server
/// (image_loader.cpp, map_saver.cpp) and costmap_2d's StaticLayer::interpretValue. Compiled: link
/// emonav::io.

#include <cstdint>
#include <string>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/costmap/costmap2d.hpp"

namespace emonav::costmap {

/// How image shades become occupancy values (map_server's `mode` key).
enum class MapMode {
    trinary,  ///< occupied (100), free (0) or unknown (-1) by the two thresholds (map_server's default)
    scale,    ///< like trinary, but the band between the thresholds is graded 1..99
    raw,      ///< the (negated if asked) pixel value is the occupancy value; 255 means unknown
};

/// Parses "trinary", "scale" or "raw". Throws emonav::Error naming `where` and the field `mode` otherwise.
MapMode parse_map_mode(const std::string& text, const std::string& where = "map");
/// "trinary", "scale" or "raw".
const char* to_string(MapMode mode);

/// The metadata of a map_server YAML file.
struct MapMetadata {
    std::string image;                       ///< image path as written in the YAML (relative to the YAML's folder)
    double resolution = 0.05;                ///< [m/pixel], finite and > 0
    core::Vec2 origin = core::Vec2::Zero();  ///< world position of the lower-left pixel's corner [m]
    double origin_yaw = 0.0;          ///< [rad]; read and kept, but the grid itself is axis-aligned (as costmap_2d)
    bool negate = false;              ///< invert shades before thresholding
    double occupied_thresh = 0.65;    ///< occupancy above this is occupied (map_server default 0.65)
    double free_thresh = 0.196;       ///< occupancy below this is free (map_server default 0.196)
    MapMode mode = MapMode::trinary;  ///< optional key; map_server's default is trinary
};

/// A map_server occupancy grid: values 0..100 (occupancy percent) or -1 (unknown), row 0 at the bottom
/// (world y = origin.y), like nav_msgs/OccupancyGrid.
struct OccupancyGrid {
    unsigned width = 0;             ///< [cells]
    unsigned height = 0;            ///< [cells]
    MapMetadata meta;               ///< the YAML it came from
    std::vector<std::int8_t> data;  ///< width * height values, row-major, bottom row first
};

/// How occupancy values become costs: costmap_2d's StaticLayer parameters and their defaults.
struct MapInterpretation {
    int lethal_threshold = 100;       ///< occupancy >= this is lethal (254) [percent]; costmap_2d default 100
    bool track_unknown_space = true;  ///< unknown (-1) stays 255; otherwise it becomes free; costmap_2d default true
    bool trinary_costmap = true;      ///< values below the threshold become free; otherwise scaled
                                      ///< value / lethal_threshold * 254; costmap_2d default true

    /// Throws emonav::Error naming the field when lethal_threshold is outside 1..100.
    void validate() const;
};

/// Reads a map_server YAML file and its image into an occupancy grid. Keys `image`, `resolution`,
/// `origin` (a sequence [x, y, yaw]), `negate`, `occupied_thresh`, `free_thresh` are required (as ROS 1's
/// map_server), `mode` is optional. The image is a PGM, binary (P5) or ASCII (P2), maxval 1..65535; a relative
/// path resolves against the YAML's folder. Image row j becomes grid row height-1-j.
/// Throws emonav::Error naming the file and field for: unreadable or malformed YAML, a missing or mistyped
/// key, a non-finite or non-positive resolution, a non-finite origin, thresholds outside [0, 1] or with
/// free_thresh >= occupied_thresh, an unknown mode, an unreadable image, a wrong magic number, a bad
/// header (zero size, maxval outside 1..65535), pixels above maxval, a truncated pixel section or a pixel
/// count that does not match width * height. Nothing is returned on failure.
OccupancyGrid load_occupancy_grid(const std::string& yaml_path);

/// Converts occupancy to costs (costmap_2d StaticLayer::interpretValue): -1 -> 255 (or 0 without
/// track_unknown_space), >= lethal_threshold -> 254, otherwise 0 (trinary) or value/threshold*254.
/// The costmap has the grid's resolution and origin.
Costmap2D occupancy_to_costmap(const OccupancyGrid& grid, const MapInterpretation& interpretation = {});

/// load_occupancy_grid then occupancy_to_costmap. Same exceptions as both.
Costmap2D load_map(const std::string& yaml_path, const MapInterpretation& interpretation = {});

/// Options of save_map: ROS 1 map_saver's thresholds, on an occupancy percentage.
struct MapSaveOptions {
    int threshold_free = 25;      ///< occupancy <= this is written free (254); map_saver default 25 [percent]
    int threshold_occupied = 65;  ///< occupancy >= this is written occupied (0); map_saver default 65 [percent]

    /// Throws emonav::Error unless 0 <= threshold_free < threshold_occupied <= 100.
    void validate() const;
};

/// The occupancy percentage a cost stands for (inverse of the scaled interpretation): 255 -> -1,
/// 253 and 254 -> 100, others round(cost * 100 / 254).
int cost_to_occupancy(std::uint8_t cost);

/// Writes `map` as a map_server map the way ROS 1's map_saver does: a binary PGM (P5) beside the YAML
/// (same stem, ".pgm"), top row first, pixels 254 free / 0 occupied / 205 unknown by the thresholds of
/// `options` applied to cost_to_occupancy, and a YAML with image (relative), resolution, origin
/// [x, y, 0], negate 0, occupied_thresh 0.65, free_thresh 0.196, mode trinary. Loading the result with
/// load_map gives back 0 / 254 / 255 for free / lethal / unknown cells.
/// Throws emonav::Error naming the file when either file cannot be written (or the map is empty).
void save_map(const Costmap2D& map, const std::string& yaml_path, const MapSaveOptions& options = {});

/// A PGM image, top row first, values 0..maxval.
struct PgmImage {
    unsigned width = 0;
    unsigned height = 0;
    unsigned maxval = 255;
    std::vector<std::uint16_t> pixels;  ///< width * height, top row first
};

/// Reads a P5 or P2 PGM (comments allowed in the header). Throws emonav::Error naming the file and the
/// field (magic, width, height, maxval, pixels) on any malformation.
PgmImage read_pgm(const std::string& path);

/// Writes a P5 PGM with maxval 255 (values must be <= 255). Throws emonav::Error naming the file on a
/// write failure or a bad image.
void write_pgm(const PgmImage& image, const std::string& path);

}  // namespace emonav::costmap
