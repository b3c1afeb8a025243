#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "emonav/costmap.hpp"
#include "test_paths.hpp"

using namespace emonav::costmap;
using emonav::core::Vec2;
namespace fs = std::filesystem;

namespace {

/// A fresh scratch folder per test case under the build tree.
fs::path scratch(const std::string& name) {
    const fs::path dir = emonav::test::binary_dir() / "test_scratch" / "map_io" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write_file(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

std::string yaml_text(const std::string& image, const std::string& extra = "", double resolution = 0.1,
                      const std::string& origin = "[1.0, -2.0, 0.0]") {
    return "image: " + image + "\nresolution: " + std::to_string(resolution) + "\norigin: " + origin +
           "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

/// The message of the emonav::Error thrown by `f` (fails the test if none is thrown).
template <typename F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const emonav::Error& e) {
        return e.what();
    }
    FAIL("no emonav::Error thrown");
    return {};
}

}  // namespace

TEST_CASE("load_map reads the example office map") {
    const fs::path yaml = emonav::test::source_dir() / "examples" / "maps" / "office.yaml";
    const Costmap2D map = load_map(yaml.string());
    REQUIRE(map.size_x() == 240);
    REQUIRE(map.size_y() == 160);
    CHECK(map.resolution() == Approx(0.05));
    CHECK(map.origin().x() == 0.0);
    const auto at = [&](double x, double y) {
        Cell c;
        REQUIRE(map.world_to_map(Vec2(x, y), c));
        return map.cost(c.x, c.y);
    };
    CHECK(at(0.02, 4.0) == cost::lethal);  // west wall
    CHECK(at(4.0, 4.0) == cost::free_space);
    CHECK(at(8.05, 2.0) == cost::lethal);      // partition
    CHECK(at(8.05, 4.0) == cost::free_space);  // doorway
    CHECK(at(2.5, 5.4) == cost::lethal);       // the table sits in the upper half: rows were flipped
    CHECK(at(2.5, 2.6) == cost::free_space);
}

TEST_CASE("PGM P2 with comments rows flipped and modes") {
    const fs::path dir = scratch("p2_modes");
    // 3 x 2 image, top row first: white, black, mid-grey / light grey, dark grey, 205 (unknown-ish).
    write_file(dir / "m.pgm", "P2\n# a comment\n3 2 # inline\n255\n255 0 128\n230 40 205\n");
    write_file(dir / "trinary.yaml", yaml_text("m.pgm"));
    write_file(dir / "scale.yaml", yaml_text("m.pgm", "mode: scale\n"));
    write_file(dir / "raw.yaml", yaml_text("m.pgm", "mode: raw\n"));
    std::string negated = yaml_text("m.pgm");
    negated.replace(negated.find("negate: 0"), 9, "negate: 1");
    write_file(dir / "negate.yaml", negated);

    const OccupancyGrid t = load_occupancy_grid((dir / "trinary.yaml").string());
    REQUIRE(t.width == 3);
    REQUIRE(t.height == 2);
    // Grid row 0 is the image's bottom row (230 40 205).
    CHECK(t.data[0] == 0);    // 230: occ = 0.098 < 0.196
    CHECK(t.data[1] == 100);  // 40: occ = 0.843 > 0.65
    CHECK(t.data[2] == -1);   // 205: occ = 0.196078 just above free_thresh
    CHECK(t.data[3] == 0);    // 255
    CHECK(t.data[4] == 100);  // 0
    CHECK(t.data[5] == -1);   // 128: occ = 0.498
    CHECK(t.meta.origin.x() == Approx(1.0));
    CHECK(t.meta.origin.y() == Approx(-2.0));

    const OccupancyGrid s = load_occupancy_grid((dir / "scale.yaml").string());
    const double occ128 = 1.0 - 128.0 / 255.0;
    CHECK(s.data[5] == static_cast<int>(1.0 + 98.0 * (occ128 - 0.196) / (0.65 - 0.196)));
    CHECK(s.data[0] == 0);
    CHECK(s.data[1] == 100);

    const OccupancyGrid r = load_occupancy_grid((dir / "raw.yaml").string());
    CHECK(r.data[3] == -1);  // raw 255 is unknown
    CHECK(r.data[4] == 0);
    CHECK(r.data[1] == 40);
    CHECK(r.data[5] == 100);  // raw values above 100 are occupied

    const OccupancyGrid n = load_occupancy_grid((dir / "negate.yaml").string());
    CHECK(n.data[3] == 100);  // white is occupied when negated
    CHECK(n.data[4] == 0);

    // Interpretation as costs (StaticLayer::interpretValue).
    const Costmap2D c = occupancy_to_costmap(s);
    CHECK(c.cost(0, 1) == cost::free_space);
    CHECK(c.cost(1, 1) == cost::lethal);
    CHECK(c.cost(2, 1) == cost::free_space);  // trinary_costmap folds the graded value to free
    MapInterpretation graded;
    graded.trinary_costmap = false;
    const Costmap2D g = occupancy_to_costmap(s, graded);
    CHECK(g.cost(2, 1) == static_cast<std::uint8_t>(s.data[5] / 100.0 * 254));
    MapInterpretation untracked;
    untracked.track_unknown_space = false;
    CHECK(occupancy_to_costmap(t, untracked).cost(2, 0) == cost::free_space);
    CHECK(occupancy_to_costmap(t).cost(2, 0) == cost::unknown);
}

TEST_CASE("PGM raw mode maps 255 to unknown") {
    const fs::path dir = scratch("raw");
    write_file(dir / "m.pgm", "P2 2 1 255 255 100\n");
    write_file(dir / "m.yaml", yaml_text("m.pgm", "mode: raw\n"));
    const OccupancyGrid r = load_occupancy_grid((dir / "m.yaml").string());
    CHECK(r.data[0] == -1);
    CHECK(r.data[1] == 100);
}

TEST_CASE("PGM P5 with 16-bit pixels") {
    const fs::path dir = scratch("p5_16");
    std::string bytes = "P5\n2 1\n65535\n";
    bytes += std::string{'\xff', '\xff', '\x00', '\x00'};
    write_file(dir / "m.pgm", bytes);
    write_file(dir / "m.yaml", yaml_text("m.pgm"));
    const Costmap2D map = load_map((dir / "m.yaml").string());
    CHECK(map.cost(0, 0) == cost::free_space);
    CHECK(map.cost(1, 0) == cost::lethal);
}

TEST_CASE("save_map then load_map round-trips random maps") {
    const fs::path dir = scratch("round_trip");
    std::mt19937 rng(11);
    const std::uint8_t values[] = {cost::free_space, cost::lethal, cost::unknown};
    for (int trial = 0; trial < 20; ++trial) {
        const unsigned w = 1 + rng() % 60, h = 1 + rng() % 40;
        const double res = 0.01 * (1 + rng() % 20);
        Costmap2D map(w, h, res, Vec2(-3.25 + 0.5 * (rng() % 10), 1.5 - 0.25 * (rng() % 10)));
        for (unsigned y = 0; y < h; ++y)
            for (unsigned x = 0; x < w; ++x) map.set_cost(x, y, values[rng() % 3]);
        const std::string yaml = (dir / ("map" + std::to_string(trial) + ".yaml")).string();
        save_map(map, yaml);
        const Costmap2D back = load_map(yaml);
        REQUIRE(back.size_x() == w);
        REQUIRE(back.size_y() == h);
        CHECK(back.resolution() == map.resolution());
        CHECK(back.origin().x() == map.origin().x());
        CHECK(back.origin().y() == map.origin().y());
        CHECK(std::equal(map.data(), map.data() + map.cell_count(), back.data()));
    }
}

TEST_CASE("save_map writes the map_saver pixel convention") {
    const fs::path dir = scratch("saver_convention");
    Costmap2D map(4, 1, 0.05, Vec2(0, 0));
    map.set_cost(0, 0, cost::free_space);
    map.set_cost(1, 0, cost::lethal);
    map.set_cost(2, 0, cost::unknown);
    map.set_cost(3, 0, 128);  // ~50 % occupancy: between map_saver's thresholds
    save_map(map, (dir / "m.yaml").string());
    const PgmImage image = read_pgm((dir / "m.pgm").string());
    REQUIRE(image.pixels.size() == 4);
    CHECK(image.pixels[0] == 254);
    CHECK(image.pixels[1] == 0);
    CHECK(image.pixels[2] == 205);
    CHECK(image.pixels[3] == 205);
}

TEST_CASE("load_map reads a file written by the ROS map_saver convention") {
    const fs::path dir = scratch("ros_saver");
    // As ROS 1 map_saver writes it: P5, comment line, 254 free / 0 occupied / 205 unknown, top row first.
    std::string pgm = "P5\n# CREATOR: map_saver.cpp 0.050 m/pix\n3 2\n255\n";
    pgm += std::string{'\xfe', '\x00', '\xcd', '\xcd', '\xfe', '\x00'};
    write_file(dir / "saved.pgm", pgm);
    write_file(dir / "saved.yaml",
               "image: saved.pgm\nresolution: 0.050000\norigin: [-10.000000, -10.000000, 0.000000]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n\n");
    const Costmap2D map = load_map((dir / "saved.yaml").string());
    CHECK(map.origin().x() == Approx(-10.0));
    // Bottom row (image row 1): 205 254 0
    CHECK(map.cost(0, 0) == cost::unknown);
    CHECK(map.cost(1, 0) == cost::free_space);
    CHECK(map.cost(2, 0) == cost::lethal);
    CHECK(map.cost(0, 1) == cost::free_space);
    CHECK(map.cost(1, 1) == cost::lethal);
    CHECK(map.cost(2, 1) == cost::unknown);
    // Saving it again reproduces the pixels byte for byte.
    save_map(map, (dir / "again.yaml").string());
    const PgmImage a = read_pgm((dir / "saved.pgm").string());
    const PgmImage b = read_pgm((dir / "again.pgm").string());
    CHECK(a.pixels == b.pixels);
}

TEST_CASE("load_map resolves the image against the YAML folder and accepts absolute paths") {
    const fs::path dir = scratch("paths");
    fs::create_directories(dir / "sub" / "img");
    write_file(dir / "sub" / "img" / "m.pgm", "P2 1 1 255 0\n");
    write_file(dir / "sub" / "rel.yaml", yaml_text("img/m.pgm"));
    write_file(dir / "abs.yaml", yaml_text((dir / "sub" / "img" / "m.pgm").string()));
    CHECK(load_map((dir / "sub" / "rel.yaml").string()).cost(0, 0) == cost::lethal);
    CHECK(load_map((dir / "abs.yaml").string()).cost(0, 0) == cost::lethal);
}

TEST_CASE("load_map rejects malformed YAML naming file and field") {
    const fs::path dir = scratch("bad_yaml");
    write_file(dir / "m.pgm", "P2 2 2 255 0 255 255 0\n");
    struct Case {
        std::string name, text, field;
    };
    const std::vector<Case> cases = {
        {"syntax", "image: [m.pgm\nresolution: 0.1\n", "yaml"},
        {"scalar_doc", "just a string\n", "document"},
        {"no_image", "resolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "image"},
        {"no_resolution", "image: m.pgm\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "resolution"},
        {"no_origin", "image: m.pgm\nresolution: 0.1\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "origin"},
        {"no_negate", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "negate"},
        {"no_occ", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\nfree_thresh: 0.196\n",
         "occupied_thresh"},
        {"no_free", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\n",
         "free_thresh"},
        {"zero_res", yaml_text("m.pgm", "", 0.0), "resolution"},
        {"neg_res", yaml_text("m.pgm", "", -0.05), "resolution"},
        {"nan_res",
         "image: m.pgm\nresolution: .nan\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "resolution"},
        {"text_res",
         "image: m.pgm\nresolution: fine\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "resolution"},
        {"nan_origin", yaml_text("m.pgm", "", 0.1, "[.nan, 0.0, 0.0]"), "origin[0]"},
        {"inf_origin", yaml_text("m.pgm", "", 0.1, "[0.0, .inf, 0.0]"), "origin[1]"},
        {"short_origin", yaml_text("m.pgm", "", 0.1, "[0.0, 0.0]"), "origin"},
        {"scalar_origin", yaml_text("m.pgm", "", 0.1, "3"), "origin"},
        {"bad_negate",
         "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
         "negate"},
        {"order", "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.1\nfree_thresh: 0.5\n",
         "free_thresh"},
        {"occ_range",
         "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.196\n",
         "occupied_thresh"},
        {"free_nan",
         "image: m.pgm\nresolution: 0.1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: .nan\n",
         "free_thresh"},
        {"mode", yaml_text("m.pgm", "mode: fancy\n"), "mode"},
    };
    for (const Case& c : cases) {
        const fs::path yaml = dir / (c.name + ".yaml");
        write_file(yaml, c.text);
        INFO(c.name);
        const std::string message = error_of([&] { load_map(yaml.string()); });
        CHECK_THAT(message, Catch::Contains(yaml.filename().string()));
        CHECK_THAT(message, Catch::Contains(c.field));
    }
    const std::string missing = error_of([&] { load_map((dir / "absent.yaml").string()); });
    CHECK_THAT(missing, Catch::Contains("absent.yaml"));
}

TEST_CASE("load_map rejects malformed PGM naming file and field") {
    const fs::path dir = scratch("bad_pgm");
    struct Case {
        std::string name, bytes, field;
    };
    const std::vector<Case> cases = {
        {"magic", "P6\n2 2\n255\n" + std::string(12, '\0'), "magic"},
        {"magic_text", "hello", "magic"},
        {"empty", "", "magic"},
        {"zero_width", "P5\n0 2\n255\n", "width"},
        {"no_height", "P5\n2", "height"},
        {"text_width", "P2\nab 2\n255\n", "width"},
        {"maxval_zero", "P5\n2 2\n0\n" + std::string(4, '\0'), "maxval"},
        {"maxval_big", "P5\n2 2\n70000\n" + std::string(8, '\0'), "maxval"},
        {"truncated_p5", "P5\n4 4\n255\n" + std::string(10, '\0'), "pixels"},
        {"no_raster", "P5\n4 4\n255", "pixels"},
        {"too_long_p5", "P5\n2 2\n255\n" + std::string(5, '\0'), "pixels"},
        {"truncated_p2", "P2\n2 2\n255\n0 0 0\n", "pixels"},
        {"too_many_p2", "P2\n2 2\n255\n0 0 0 0 0\n", "pixels"},
        {"above_maxval_p2", "P2\n2 1\n15\n0 16\n", "pixels"},
        {"above_maxval_p5", "P5\n2 1\n100\n\x10\xff", "pixels"},
    };
    for (const Case& c : cases) {
        const fs::path pgm = dir / (c.name + ".pgm");
        write_file(pgm, c.bytes);
        const fs::path yaml = dir / (c.name + ".yaml");
        write_file(yaml, yaml_text(pgm.filename().string()));
        INFO(c.name);
        const std::string message = error_of([&] { load_map(yaml.string()); });
        CHECK_THAT(message, Catch::Contains(pgm.filename().string()));
        CHECK_THAT(message, Catch::Contains(c.field));
    }
    write_file(dir / "missing_image.yaml", yaml_text("nowhere.pgm"));
    CHECK_THAT(error_of([&] { load_map((dir / "missing_image.yaml").string()); }), Catch::Contains("nowhere.pgm"));
}

TEST_CASE("map I/O option structs validate") {
    MapInterpretation i;
    i.lethal_threshold = 0;
    CHECK_THROWS_WITH(i.validate(), Catch::Contains("lethal_threshold"));
    MapSaveOptions s;
    s.threshold_free = 70;
    CHECK_THROWS_WITH(s.validate(), Catch::Contains("threshold_occupied"));
    CHECK_THROWS_WITH(save_map(Costmap2D(), "x.yaml"), Catch::Contains("x.yaml"));
    CHECK_THROWS_WITH(parse_map_mode("bogus"), Catch::Contains("mode"));
    CHECK(parse_map_mode("scale") == MapMode::scale);
    CHECK(std::string(to_string(MapMode::raw)) == "raw");
}

TEST_CASE("load_map's direct 8-bit path equals occupancy_to_costmap(load_occupancy_grid)") {
    // load_map converts 8-bit binary images straight from the file's bytes through a 256-entry table;
    // every mode, negate, maxval and interpretation must give the general path's costs cell for cell.
    const fs::path dir = scratch("direct_path");
    std::mt19937 rng(11);
    int compared = 0;
    for (const std::string mode : {"trinary", "scale", "raw"}) {
        for (const std::string negate : {"0", "1"}) {
            for (const unsigned maxval : {255u, 200u, 100u}) {
                const unsigned w = 37, h = 23;
                std::string pgm = "P5\n# random\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                                  std::to_string(maxval) + "\n";
                std::uniform_int_distribution<unsigned> pixel(0, maxval);
                for (unsigned i = 0; i < w * h; ++i) pgm += static_cast<char>(pixel(rng));
                write_file(dir / "m.pgm", pgm);
                std::string yaml = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: " + negate +
                                   "\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: " + mode + "\n";
                write_file(dir / "m.yaml", yaml);
                for (const bool trinary : {true, false}) {
                    for (const bool unknown : {true, false}) {
                        MapInterpretation in;
                        in.trinary_costmap = trinary;
                        in.track_unknown_space = unknown;
                        in.lethal_threshold = trinary ? 100 : 65;
                        const Costmap2D direct = load_map((dir / "m.yaml").string(), in);
                        const Costmap2D general =
                            occupancy_to_costmap(load_occupancy_grid((dir / "m.yaml").string()), in);
                        REQUIRE(direct.size_x() == w);
                        REQUIRE(direct.size_y() == h);
                        CHECK(direct.origin() == general.origin());
                        CHECK(direct.resolution() == general.resolution());
                        CHECK(std::equal(direct.data(), direct.data() + direct.cell_count(), general.data()));
                        ++compared;
                    }
                }
            }
        }
    }
    CHECK(compared == 72);
    // A pixel above maxval is reported as by read_pgm, naming the value.
    write_file(dir / "bad.pgm", std::string("P5\n2 1\n100\n") + static_cast<char>(5) + static_cast<char>(101));
    write_file(dir / "bad.yaml", yaml_text("bad.pgm"));
    const std::string message = error_of([&] { load_map((dir / "bad.yaml").string()); });
    CHECK(message.find("101") != std::string::npos);
    CHECK(message.find("maxval 100") != std::string::npos);
}
