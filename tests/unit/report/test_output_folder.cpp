// The output-folder rule of sim, study and soak (report::OutputFolder), on real folders.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "emonav/core/error.hpp"
#include "emonav/report/output_folder.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using emonav::report::OutputFolder;

namespace {

fs::path fresh(const std::string& name) {
    const fs::path dir = emonav::test::binary_dir() / "test_tmp" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void touch(const fs::path& p, const std::string& text = "x\n") {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

std::string read(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("output folder: a run marks its folder and lists what it wrote; the next run replaces it whole") {
    const fs::path dir = fresh("report_output_folder") / "out";
    {
        const OutputFolder out(dir.string(), "emonav test");
        CHECK_THAT(read(dir / ".emonav-output"),
                   Catch::Contains("written by emonav test") && Catch::Contains("state: running"));
        touch(out.file("a/metrics.json"));
        touch(out.file("summary.md"));
        out.seal();
    }
    const std::string marker = read(dir / ".emonav-output");
    CHECK_THAT(marker, Catch::Contains("state: complete") && Catch::Contains("file: a/metrics.json") &&
                           Catch::Contains("file: summary.md"));
    CHECK_NOTHROW(OutputFolder::check(dir.string(), "emonav test"));
    {
        const OutputFolder again(dir.string(), "emonav test");
        CHECK(!fs::exists(dir / "a"));
        CHECK(!fs::exists(dir / "summary.md"));
        again.seal();
    }
    // A user's file beside the listed ones (none now): check() and the constructor refuse, change nothing.
    touch(dir / "notes.txt");
    CHECK_THROWS_WITH(OutputFolder::check(dir.string(), "emonav test"),
                      Catch::Contains("emonav test output folder: path = '") && Catch::Contains("holds 'notes.txt'"));
    CHECK_THROWS_AS(OutputFolder(dir.string(), "emonav test"), emonav::Error);
    CHECK(fs::exists(dir / "notes.txt"));
}

TEST_CASE("output folder: foreign, unmarked and non-folder paths are refused before anything changes") {
    const fs::path dir = fresh("report_output_folder_refused");
    touch(dir / "mine/data.csv");
    CHECK_THROWS_WITH(OutputFolder::check((dir / "mine").string(), "emonav sim"),
                      Catch::Contains("is not empty and was not written by emonav"));
    CHECK(fs::exists(dir / "mine/data.csv"));
    touch(dir / "plain.txt");
    CHECK_THROWS_WITH(OutputFolder::check((dir / "plain.txt").string(), "emonav sim"),
                      Catch::Contains("exists and is not a folder"));
    CHECK_THROWS_WITH(OutputFolder::check((dir / "plain.txt/sub").string(), "emonav sim"),
                      Catch::Contains("cannot create the folder"));
    CHECK_THROWS_WITH(OutputFolder::check("", "emonav sim"), Catch::Contains("must not be empty"));
    // check() creates nothing; an empty folder is used as it is.
    CHECK_NOTHROW(OutputFolder::check((dir / "new/deeper").string(), "emonav sim"));
    CHECK(!fs::exists(dir / "new"));
    fs::create_directories(dir / "empty");
    CHECK_NOTHROW(OutputFolder((dir / "empty").string(), "emonav sim"));
    // A file emonav did not write as the marker's name is not a marker.
    touch(dir / "fake/.emonav-output", "my notes\n");
    touch(dir / "fake/data.csv");
    CHECK_THROWS_WITH(OutputFolder::check((dir / "fake").string(), "emonav sim"),
                      Catch::Contains("was not written by emonav"));
}

TEST_CASE("output folder: single output files are checked for writing without being created") {
    const fs::path dir = fresh("report_output_file");
    CHECK_NOTHROW(emonav::report::require_writable_file((dir / "model.forest").string(), "legs train --out"));
    CHECK(!fs::exists(dir / "model.forest"));
    CHECK_THROWS_WITH(
        emonav::report::require_writable_file((dir / "no/such/model.forest").string(), "legs train --out"),
        Catch::Contains("legs train --out: path = '") && Catch::Contains("does not exist"));
    CHECK_THROWS_WITH(emonav::report::require_writable_file(dir.string(), "legs train --out"),
                      Catch::Contains("exists and is not a regular file"));
}
