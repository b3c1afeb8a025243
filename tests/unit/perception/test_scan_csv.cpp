#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "emonav/perception/scan_csv.hpp"
#include "test_paths.hpp"

using namespace emonav;
using namespace emonav::perception;

namespace {
std::string header() { return std::string(kScansCsvHeader) + "\n"; }
std::string good_row() { return "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,4,1.5 nan 2.25 3,1 -1 0 0\n"; }

std::string error_of(const std::string& text) {
    std::istringstream in(text);
    std::vector<LabelledScan> out;
    try {
        read_scans_csv(in, "t.csv", out);
    } catch (const Error& e) {
        CHECK(out.empty());
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("scans csv parses a row exactly") {
    std::istringstream in(header() + good_row());
    std::vector<LabelledScan> rows;
    read_scans_csv(in, "t.csv", rows);
    REQUIRE(rows.size() == 1);
    const auto& r = rows[0];
    CHECK(r.dataset == "ds");
    CHECK(r.file == "rec.bag");
    CHECK(r.topic == "/scan");
    CHECK(r.scan_id == 3);
    CHECK(r.stamp == 12.5);
    CHECK(r.scan.angle_min == -1.0);
    CHECK(r.scan.angle_increment == 0.5);
    CHECK(r.scan.range_max == 11.0);
    REQUIRE(r.scan.ranges.size() == 4);
    CHECK(r.scan.ranges[0] == 1.5f);
    CHECK(std::isnan(r.scan.ranges[1]));
    CHECK(r.scan.ranges[2] == 2.25f);
    CHECK(r.labels == std::vector<std::int8_t>{1, -1, 0, 0});
}

TEST_CASE("scans csv write then read round trips") {
    std::vector<LabelledScan> rows(2);
    for (int k = 0; k < 2; ++k) {
        auto& r = rows[static_cast<std::size_t>(k)];
        r.dataset = "sim";
        r.file = "scenario_" + std::to_string(k);
        r.topic = "/scan";
        r.scan_id = k;
        r.stamp = 0.1 * k + 1e-9;
        r.scan.angle_min = -2.0;
        r.scan.angle_increment = 0.0061359231;
        r.scan.range_min = 0.03;
        r.scan.range_max = 11.0;
        for (int i = 0; i < 50; ++i) {
            r.scan.ranges.push_back(i % 7 == 0 ? NAN : 0.1f + 0.123456789f * static_cast<float>(i));
            r.labels.push_back(static_cast<std::int8_t>(i % 3 - 1));
        }
        r.scan.ranges[5] = 20.0f;  // beyond range_max: written as nan
    }
    std::stringstream io;
    write_scans_csv(io, rows);
    std::vector<LabelledScan> back;
    read_scans_csv(io, "mem", back);
    REQUIRE(back.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) {
        CHECK(back[k].file == rows[k].file);
        CHECK(back[k].stamp == rows[k].stamp);
        CHECK(back[k].scan.angle_increment == rows[k].scan.angle_increment);
        CHECK(back[k].labels == rows[k].labels);
        for (std::size_t i = 0; i < 50; ++i) {
            if (rows[k].scan.is_valid(i)) CHECK(back[k].scan.ranges[i] == rows[k].scan.ranges[i]);
            else CHECK(std::isnan(back[k].scan.ranges[i]));
        }
    }
}

TEST_CASE("scans csv rejects malformed rows with line numbers") {
    CHECK(error_of("dataset,file\n").find("t.csv:1") != std::string::npos);
    CHECK(error_of("").find("empty") != std::string::npos);
    const std::string h = header() + good_row();
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,4,1.5 nan 2.25 3\n").find("t.csv:3: columns") !=
          std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,4,1.5 x 2.25 3,1 -1 0 0\n")
              .find("t.csv:3: ranges = 'x'") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,5,1.5 1 2.25 3,1 -1 0 0\n")
              .find("t.csv:3: ranges = 4") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,4,1.5 1 2.25 3,1 -1 0\n")
              .find("t.csv:3: labels = 3") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,4,1.5 1 2.25 3,1 -1 0 2\n")
              .find("t.csv:3: labels = '2'") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,x,12.5,-1.0,0.5,0.03,11.0,4,1.5 1 2.25 3,1 -1 0 0\n").find("scan_id") !=
          std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.0,0.03,11.0,4,1.5 1 2.25 3,1 -1 0 0\n")
              .find("t.csv:3: angle_increment") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,0.01,4,1.5 1 2.25 3,1 -1 0 0\n").find("range_max") !=
          std::string::npos);
    CHECK_THROWS_AS(read_scans_csv("no/such/file.csv"), Error);
    // A number beyond its type says so, rather than "not a number".
    CHECK(error_of(h + "ds,rec.bag,/scan,3,12.5,-1.0,0.5,0.03,11.0,4,1.5 1e300 2.25 3,1 -1 0 0\n")
              .find("t.csv:3: ranges = '1e300': outside the range of a 32-bit float") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,99999999999999999999,12.5,-1.0,0.5,0.03,11.0,4,1.5 1 2.25 3,1 -1 0 0\n")
              .find("scan_id = '99999999999999999999': outside the integer range") != std::string::npos);
    CHECK(error_of(h + "ds,rec.bag,/scan,3,1e400,-1.0,0.5,0.03,11.0,4,1.5 1 2.25 3,1 -1 0 0\n")
              .find("stamp = '1e400': outside the range of a 64-bit double") != std::string::npos);
}

TEST_CASE("scans csv writer rejects bad fields before writing") {
    std::vector<LabelledScan> rows(1);
    rows[0].file = "a,b";
    rows[0].scan.angle_increment = 0.1;
    rows[0].scan.range_max = 5.0;
    rows[0].scan.ranges = {1.0f};
    rows[0].labels = {0};
    std::ostringstream out;
    CHECK_THROWS_AS(write_scans_csv(out, rows), Error);
    CHECK(out.str().empty());
    rows[0].file = "ok";
    rows[0].labels = {0, 1};
    CHECK_THROWS_AS(write_scans_csv(out, rows), Error);
}

TEST_CASE("the streaming scans writer: a rejected row leaves nothing, the others read back bit for bit") {
    std::stringstream io;
    ScanCsvWriter writer(io, "mem");
    LabelledScan s;
    s.dataset = "sim";
    s.file = "scene";
    s.topic = "/scan";
    s.stamp = 0.1 + 0.2;  // not a short decimal
    s.scan.angle_min = -2.0 / 3.0;
    s.scan.angle_increment = 1.0 / 300.0;
    s.scan.range_min = 0.05;
    s.scan.range_max = 10.0;
    s.scan.ranges = {1.0f / 3.0f, 9.87654321f, INFINITY, -INFINITY, 0.01f, NAN, 10.0f};
    s.labels = {1, 0, -1, -1, 0, -1, 0};
    writer.write(s);
    const std::string after_first = io.str();
    LabelledScan bad = s;
    bad.labels[0] = 2;
    CHECK_THROWS_WITH(writer.write(bad),
                      Catch::Contains("mem") && Catch::Contains("label = 2") && Catch::Contains("row 2"));
    bad = s;
    bad.topic = "a\nb";
    CHECK_THROWS_WITH(writer.write(bad), Catch::Contains("topic"));
    CHECK_THROWS_WITH(writer.write(s.dataset, s.file, s.topic, 1, NAN, s.scan, s.labels), Catch::Contains("stamp"));
    CHECK(io.str() == after_first);
    CHECK(writer.rows() == 1);
    writer.write(s);
    std::vector<LabelledScan> back;
    read_scans_csv(io, "mem", back);
    REQUIRE(back.size() == 2);
    CHECK(back[1].stamp == s.stamp);
    CHECK(back[1].scan.angle_min == s.scan.angle_min);
    CHECK(back[1].scan.angle_increment == s.scan.angle_increment);
    CHECK(back[1].scan.ranges[0] == s.scan.ranges[0]);
    CHECK(back[1].scan.ranges[1] == s.scan.ranges[1]);
    for (std::size_t i : {2u, 3u, 4u, 5u}) CHECK(std::isnan(back[1].scan.ranges[i]));  // no valid return
    CHECK(back[1].scan.ranges[6] == 10.0f);
    CHECK(back[1].labels == s.labels);
}

TEST_CASE("scans csv reads the head of the shared real file") {
    const auto path = test::shared_file("data/legs/lt_train_scans.csv");
    EMONAV_SKIP_IF_EMPTY(path);
    std::ifstream in(path);
    std::string text, line;
    for (int i = 0; i < 4 && std::getline(in, line); ++i) text += line + "\n";
    std::istringstream head(text);
    std::vector<LabelledScan> rows;
    read_scans_csv(head, path.string(), rows);
    REQUIRE(rows.size() == 3);
    for (const auto& r : rows) {
        CHECK(r.scan.ranges.size() == 768);
        CHECK(r.scan.angle_min == Approx(-2.356194496));
        CHECK(r.scan.angle_increment == Approx(0.006135923));
        CHECK(r.scan.range_max == 11.0);
        CHECK(r.file == "positive_1_extracted.bag");
    }
}
