// Loaders of the perception module refuse paths that are not regular files (a folder, /dev/zero) with
// an emonav::Error naming the path, instead of reading forever.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "test_paths.hpp"

using namespace emonav;

TEST_CASE("forest and scans CSV loaders refuse folders and devices") {
    const auto dir = emonav::test::binary_dir() / "test_scratch" / "perception_folder.forest";
    std::filesystem::create_directories(dir);
    CHECK_THROWS_WITH(perception::RandomForest::load(dir.string()), Catch::Contains("not a regular file"));
    CHECK_THROWS_WITH(perception::read_scans_csv(dir.string()), Catch::Contains("not a regular file"));
    if (std::filesystem::exists("/dev/zero")) {
        CHECK_THROWS_WITH(perception::RandomForest::load("/dev/zero"), Catch::Contains("/dev/zero"));
        CHECK_THROWS_WITH(perception::read_scans_csv("/dev/zero"), Catch::Contains("not a regular file"));
    }
    CHECK_THROWS_WITH(perception::RandomForest::load((dir / "absent.forest").string()), Catch::Contains("cannot open"));
}
