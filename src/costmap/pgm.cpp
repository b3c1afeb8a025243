// PGM (netpbm graymap) reading and writing: binary P5 and ASCII P2, header comments, maxval 1..65535.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string_view>

#include "emonav/core/detail/regular_file.hpp"
#include "emonav/core/error.hpp"
#include "emonav/costmap/map_io.hpp"
#include "pgm_raster.hpp"

namespace emonav::costmap {
namespace {

constexpr unsigned long long kMaxPixels = static_cast<unsigned long long>(std::numeric_limits<int>::max());

/// A cursor over the file's bytes that reads netpbm header tokens.
class PgmCursor {
public:
    PgmCursor(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

    /// Skips whitespace and '#' comments (to the end of the line).
    void skip_space_and_comments() {
        while (pos_ < bytes_.size()) {
            const unsigned char c = static_cast<unsigned char>(bytes_[pos_]);
            if (c == '#') {
                while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
            } else if (std::isspace(c)) {
                ++pos_;
            } else {
                return;
            }
        }
    }

    /// Reads a decimal unsigned integer token, or throws naming `field`. Returns false at end of file
    /// when `allow_end` is set.
    bool read_unsigned(const char* field, unsigned long long& out, bool allow_end = false) {
        skip_space_and_comments();
        if (pos_ >= bytes_.size()) {
            if (allow_end) return false;
            throw field_error(path_, field, "end of file", "truncated header or pixel data");
        }
        const std::size_t start = pos_;
        unsigned long long value = 0;
        while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
            value = value * 10 + static_cast<unsigned>(bytes_[pos_] - '0');
            if (value > 1000000000ULL)
                throw field_error(path_, field, std::string(bytes_.substr(start, pos_ - start + 1)),
                                  "number too large");
            ++pos_;
        }
        if (pos_ == start)
            throw field_error(path_, field, std::string(bytes_.substr(start, 8)), "expected a decimal number");
        if (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])) && bytes_[pos_] != '#')
            throw field_error(path_, field, std::string(bytes_.substr(start, pos_ - start + 1)),
                              "expected a decimal number");
        out = value;
        return true;
    }

    std::size_t pos() const { return pos_; }
    void advance(std::size_t n) { pos_ += n; }

private:
    std::string_view bytes_;
    const std::string& path_;
    std::size_t pos_ = 0;
};

}  // namespace

namespace detail {

PgmRaster read_pgm_raster(const std::string& path) {
    core::detail::require_regular_file_or_absent(path, path, "image");
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw field_error(path, "image", path, "cannot open the PGM file");
    PgmRaster raster;
    const std::streamoff size = in.tellg();
    if (size < 0) throw field_error(path, "image", path, "read error");
    raster.bytes.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(raster.bytes.data()), size))
        throw field_error(path, "image", path, "read error");
    const std::string_view bytes(reinterpret_cast<const char*>(raster.bytes.data()), raster.bytes.size());

    if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2'))
        throw field_error(path, "magic", std::string(bytes.substr(0, 2)), "expected P5 (binary) or P2 (ASCII) PGM");
    const bool binary = bytes[1] == '5';
    if (bytes.size() > 2 && !std::isspace(static_cast<unsigned char>(bytes[2])) && bytes[2] != '#')
        throw field_error(path, "magic", std::string(bytes.substr(0, 3)), "expected P5 (binary) or P2 (ASCII) PGM");

    PgmCursor cursor(bytes, path);
    cursor.advance(2);
    unsigned long long width = 0, height = 0, maxval = 0;
    cursor.read_unsigned("width", width);
    cursor.read_unsigned("height", height);
    cursor.read_unsigned("maxval", maxval);
    require(width > 0, path, "width", width, "must be > 0");
    require(height > 0, path, "height", height, "must be > 0");
    require(width * height <= kMaxPixels, path, "width * height", width * height, "exceeds 2^31 - 1 pixels");
    require(maxval >= 1 && maxval <= 65535, path, "maxval", maxval, "must be in 1..65535");
    raster.width = static_cast<unsigned>(width);
    raster.height = static_cast<unsigned>(height);
    raster.maxval = static_cast<unsigned>(maxval);
    raster.binary = binary;

    const std::size_t count = static_cast<std::size_t>(width * height);
    // Check that the file can hold the raster before allocating it (a 20-byte header may claim 2^31
    // pixels): binary needs count bytes (x2 above maxval 255), ASCII at least 2 * count - 1 characters.
    const std::size_t left = bytes.size() - std::min(bytes.size(), cursor.pos());
    const std::size_t min_bytes = binary ? count * (maxval > 255 ? 2 : 1) + 1 : 2 * count;
    if (left < min_bytes)
        throw field_error(path, "pixels", left,
                          "truncated: width * height = " + std::to_string(count) + " pixels need at least " +
                              std::to_string(min_bytes) + " more bytes");
    if (!binary) {
        raster.offset = cursor.pos();
        return raster;
    }
    // Exactly one whitespace byte separates maxval from the raster.
    std::size_t start = cursor.pos();
    if (start >= bytes.size()) throw field_error(path, "pixels", 0, "truncated: no pixel data after the header");
    ++start;
    const std::size_t bytes_per_pixel = maxval > 255 ? 2 : 1;
    const std::size_t needed = count * bytes_per_pixel;
    const std::size_t available = bytes.size() - start;
    if (available < needed)
        throw field_error(path, "pixels", available,
                          "truncated: expected width * height * " + std::to_string(bytes_per_pixel) + " = " +
                              std::to_string(needed) + " bytes");
    if (available > needed)
        throw field_error(path, "pixels", available,
                          "size mismatch: expected width * height * " + std::to_string(bytes_per_pixel) + " = " +
                              std::to_string(needed) + " bytes");
    raster.offset = start;
    return raster;
}

}  // namespace detail

PgmImage read_pgm(const std::string& path) {
    const detail::PgmRaster raster = detail::read_pgm_raster(path);
    const std::size_t count = static_cast<std::size_t>(raster.width) * raster.height;
    const unsigned maxval = raster.maxval;
    PgmImage image;
    image.width = raster.width;
    image.height = raster.height;
    image.maxval = maxval;
    std::vector<std::uint16_t> pixels(count);
    if (raster.binary) {
        const unsigned char* data = raster.bytes.data() + raster.offset;
        const bool wide = maxval > 255;
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned v = wide ? (static_cast<unsigned>(data[2 * i]) << 8) | data[2 * i + 1] : data[i];
            if (v > maxval) throw field_error(path, "pixels", v, "pixel above maxval " + std::to_string(maxval));
            pixels[i] = static_cast<std::uint16_t>(v);
        }
    } else {
        const std::string_view bytes(reinterpret_cast<const char*>(raster.bytes.data()), raster.bytes.size());
        PgmCursor cursor(bytes, path);
        cursor.advance(raster.offset);
        for (std::size_t i = 0; i < count; ++i) {
            unsigned long long v = 0;
            if (!cursor.read_unsigned("pixels", v, true))
                throw field_error(
                    path, "pixels", i,
                    "truncated: found this many values, expected width * height = " + std::to_string(count));
            if (v > maxval) throw field_error(path, "pixels", v, "pixel above maxval " + std::to_string(maxval));
            pixels[i] = static_cast<std::uint16_t>(v);
        }
        unsigned long long extra = 0;
        if (cursor.read_unsigned("pixels", extra, true))
            throw field_error(path, "pixels", count + 1, "size mismatch: more values than width * height");
    }
    image.pixels = std::move(pixels);
    return image;
}

void write_pgm(const PgmImage& image, const std::string& path) {
    require(image.width > 0 && image.height > 0, path, "width * height",
            static_cast<unsigned long long>(image.width) * image.height, "image is empty");
    require(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height, path, "pixels.size()",
            image.pixels.size(), "must equal width * height");
    std::string raster(image.pixels.size(), '\0');
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        require(image.pixels[i] <= 255, path, "pixels", image.pixels[i], "must be <= 255 for an 8-bit PGM");
        raster[i] = static_cast<char>(image.pixels[i]);
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw field_error(path, "image", path, "cannot open for writing");
    out << "P5\n" << image.width << ' ' << image.height << "\n255\n";
    out.write(raster.data(), static_cast<std::streamsize>(raster.size()));
    out.close();
    if (!out) throw field_error(path, "image", path, "write failed");
}

}  // namespace emonav::costmap
