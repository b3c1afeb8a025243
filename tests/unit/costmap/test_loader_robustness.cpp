// Inputs found by fuzzing the map loader (fuzz/fuzz_map_loader.cpp) and the non-file paths every loader
// refuses: each must be an emonav::Error naming the file and field, never a huge allocation or an
// endless read.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/costmap/map_io.hpp"
#include "test_paths.hpp"

using namespace emonav;
using namespace emonav::costmap;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir(const std::string& name) {
    const fs::path dir = emonav::test::binary_dir() / "test_scratch" / "loader_robustness" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

template <typename F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::string map_yaml(const std::string& image) {
    return "image: " + image +
           "\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
           "free_thresh: 0.196\n";
}

}  // namespace

TEST_CASE("PGM header claiming 2^31 pixels over a few bytes is refused before allocating") {
    const fs::path dir = scratch_dir("huge_header");
    for (const std::string magic : {"P5", "P2"}) {
        const fs::path pgm = dir / (magic + ".pgm");
        write_bytes(pgm, magic + "\n46340 46340\n255\n0 0 0 0");
        const auto start = std::chrono::steady_clock::now();
        const std::string message = error_of([&] { read_pgm(pgm.string()); });
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        INFO(magic << ": " << message);
        CHECK_THAT(message, Catch::Contains("pixels") && Catch::Contains("truncated") &&
                                Catch::Contains(pgm.filename().string()));
        CHECK(seconds < 1.0);  // no 4 GB vector is filled first
    }
}

TEST_CASE("PGM raster of exactly the announced size still loads after the size check") {
    const fs::path dir = scratch_dir("exact");
    write_bytes(dir / "p5.pgm", std::string("P5\n2 1\n255\n") + '\x01' + '\x02');
    write_bytes(dir / "p2.pgm", "P2\n2 1\n255\n1 2");
    for (const char* name : {"p5.pgm", "p2.pgm"}) {
        const PgmImage image = read_pgm((dir / name).string());
        REQUIRE(image.pixels.size() == 2);
        CHECK(image.pixels[0] == 1);
        CHECK(image.pixels[1] == 2);
    }
}

TEST_CASE("map loader refuses folders and devices as YAML or image") {
    const fs::path dir = scratch_dir("not_files");
    fs::create_directories(dir / "folder.yaml");
    CHECK_THAT(error_of([&] { load_map((dir / "folder.yaml").string()); }),
               Catch::Contains("not a regular file") && Catch::Contains("folder.yaml"));
    fs::create_directories(dir / "folder.pgm");
    write_bytes(dir / "folder_image.yaml", map_yaml("folder.pgm"));
    CHECK_THAT(error_of([&] { load_map((dir / "folder_image.yaml").string()); }),
               Catch::Contains("not a regular file") && Catch::Contains("image"));
    if (fs::exists("/dev/zero")) {  // an endless stream: would read until memory runs out
        write_bytes(dir / "device.yaml", map_yaml("/dev/zero"));
        CHECK_THAT(error_of([&] { load_map((dir / "device.yaml").string()); }),
                   Catch::Contains("not a regular file") && Catch::Contains("/dev/zero"));
    }
}
