// Fuzz target: the map_server loader (YAML metadata + PGM image) and the occupancy -> cost conversion.
// Input layout: the YAML text, a NUL byte, then the bytes of the image file "map.pgm" (the YAML's
// `image:` key must name it to reach the image parser). The image bytes are also parsed on their own.
// Only emonav::Error may come out; anything else (another exception, a crash, a leak) is a finding.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "emonav/core/error.hpp"
#include "emonav/costmap/map_io.hpp"
#include "emonav/costmap/occupancy_grid.hpp"
#include "fuzz_support.hpp"

namespace ec = emonav::costmap;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const char* text = reinterpret_cast<const char*>(data);
    const void* nul = std::memchr(text, '\0', size);
    const std::size_t yaml_size = nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - text) : size;
    const std::size_t image_offset = nul ? yaml_size + 1 : size;

    auto& dir = emonav_fuzz::scratch();
    const std::string yaml_path = dir.file("map.yaml");
    const std::string image_path = dir.file("map.pgm");
    emonav_fuzz::write_file(yaml_path, text, yaml_size);
    emonav_fuzz::write_file(image_path, text + image_offset, size - image_offset);

    try {
        const ec::PgmImage image = ec::read_pgm(image_path);
        if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) __builtin_trap();
    } catch (const emonav::Error&) {
    }
    try {
        const ec::OccupancyGrid grid = ec::load_occupancy_grid(yaml_path);
        if (grid.data.size() != static_cast<std::size_t>(grid.width) * grid.height) __builtin_trap();
        for (const bool track_unknown : {true, false}) {
            ec::MapInterpretation interp;
            interp.track_unknown_space = track_unknown;
            interp.trinary_costmap = !track_unknown;
            const ec::Costmap2D map = ec::occupancy_to_costmap(grid, interp);
            if (map.size_x() != grid.width || map.size_y() != grid.height) __builtin_trap();
            std::vector<std::int8_t> published;
            ec::to_occupancy_grid(map, published);
            for (const std::int8_t v : published)
                if (v < -1 || v > 100) __builtin_trap();
        }
    } catch (const emonav::Error&) {
    }
    return 0;
}
