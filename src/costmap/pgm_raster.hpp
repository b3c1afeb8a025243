#pragma once
// Internal to the costmap library: a PGM file read into memory with its header checked, shared by
// read_pgm() and load_map()'s direct conversion of 8-bit binary rasters.
#include <cstddef>
#include <string>
#include <vector>

#include "emonav/core/detail/large_page_allocator.hpp"

namespace emonav::costmap::detail {

/// The bytes of a PGM file and what its header says. For binary (P5) files the raster's size has been
/// checked against width * height (exactly); pixel values are not checked yet.
struct PgmRaster {
    std::vector<unsigned char, core::detail::LargePageAllocator<unsigned char>> bytes;  ///< the whole file
    unsigned width = 0;
    unsigned height = 0;
    unsigned maxval = 255;
    bool binary = true;      ///< P5; false: P2 (ASCII)
    std::size_t offset = 0;  ///< P5: first raster byte; P2: first byte after the header's maxval
};

/// Reads `path` with one read call and checks its header (magic, width, height, maxval, the raster's
/// size). Throws emonav::Error naming `path` and the field, with the messages of read_pgm().
PgmRaster read_pgm_raster(const std::string& path);

}  // namespace emonav::costmap::detail
