// Reader and writer of the scans CSV format (see include/emonav/perception/scan_csv.hpp).
#include "emonav/perception/scan_csv.hpp"
#include "emonav/core/detail/parse_number.hpp"
#include "emonav/core/detail/regular_file.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>

namespace emonav::perception {
namespace {

constexpr std::size_t kColumns = 12;

std::string where(std::string_view name, std::size_t line) { return std::string(name) + ":" + std::to_string(line); }

using core::detail::number_parse_reason;
using core::detail::NumberParse;
using core::detail::parse_number;

/// Parses one header field of a row, or throws naming the line, the field and the real reason.
template <typename T>
T header_field(std::string_view text, const std::string& at, std::string_view field) {
    return core::detail::parse_number_or_throw<T>(text, at, field);
}

/// Calls f(token, k) for each space-separated token; returns the number of tokens.
template <typename F>
std::size_t for_each_token(std::string_view text, F&& f) {
    std::size_t count = 0;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\r')) ++i;
        if (i >= text.size()) break;
        std::size_t j = i;
        while (j < text.size() && text[j] != ' ' && text[j] != '\r') ++j;
        f(text.substr(i, j - i), count);
        ++count;
        i = j;
    }
    return count;
}

bool is_nan_token(std::string_view t) { return t == "nan" || t == "NaN" || t == "NAN" || t == "-nan"; }

LabelledScan parse_row(std::string_view line, std::string_view name, std::size_t line_no) {
    std::array<std::string_view, kColumns> fields;
    std::size_t count = 0;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        if (i == line.size() || line[i] == ',') {
            if (count < kColumns) fields[count] = line.substr(start, i - start);
            ++count;
            start = i + 1;
        }
    }
    const std::string at = where(name, line_no);
    require(count == kColumns, at, "columns", count, "expected 12 comma-separated columns");

    LabelledScan row;
    row.dataset = std::string(fields[0]);
    row.file = std::string(fields[1]);
    row.topic = std::string(fields[2]);
    row.scan_id = header_field<long long>(fields[3], at, "scan_id");
    row.stamp = header_field<double>(fields[4], at, "stamp");
    require(std::isfinite(row.stamp), at, "stamp", fields[4], "must be finite");
    auto& scan = row.scan;
    scan.angle_min = header_field<double>(fields[5], at, "angle_min");
    scan.angle_increment = header_field<double>(fields[6], at, "angle_increment");
    scan.range_min = header_field<double>(fields[7], at, "range_min");
    scan.range_max = header_field<double>(fields[8], at, "range_max");
    const auto n_beams = header_field<long long>(fields[9], at, "n_beams");
    require(n_beams > 0 && n_beams <= 1000000, at, "n_beams", fields[9], "must be an integer in [1, 1000000]");

    scan.ranges.reserve(static_cast<std::size_t>(n_beams));
    NumberParse bad = NumberParse::ok;
    std::string bad_token;
    const std::size_t n_ranges = for_each_token(fields[10], [&](std::string_view t, std::size_t) {
        float r = std::numeric_limits<float>::quiet_NaN();
        if (!is_nan_token(t)) {
            const NumberParse result = parse_number(t, r);
            if (result != NumberParse::ok && bad == NumberParse::ok) {
                bad = result;
                bad_token = std::string(t);
            }
        }
        scan.ranges.push_back(r);
    });
    require(bad == NumberParse::ok, at, "ranges", bad_token, number_parse_reason<float>(bad));
    require(n_ranges == static_cast<std::size_t>(n_beams), at, "ranges", n_ranges,
            "count does not match n_beams = " + std::to_string(n_beams));

    row.labels.reserve(static_cast<std::size_t>(n_beams));
    bool bad_label = false;
    const std::size_t n_labels = for_each_token(fields[11], [&](std::string_view t, std::size_t) {
        int v = 0;
        if (parse_number(t, v) != NumberParse::ok || v < -1 || v > 1) {
            if (!bad_label) bad_token = std::string(t);
            bad_label = true;
        }
        row.labels.push_back(static_cast<std::int8_t>(v));
    });
    require(!bad_label, at, "labels", bad_token, "expected -1, 0 or 1");
    require(n_labels == static_cast<std::size_t>(n_beams), at, "labels", n_labels,
            "count does not match n_beams = " + std::to_string(n_beams));
    scan.validate(at);
    return row;
}

void check_text_field(std::string_view value, std::string_view where, std::string_view field) {
    for (char c : value)
        require(c != ',' && c != '"' && c != '\n' && c != '\r', where, field, value,
                "must not contain a comma, quote or line break");
}

void append_number(std::string& line, const char* format, double value) {
    char buf[40];
    const int n = std::snprintf(buf, sizeof buf, format, value);
    line.append(buf, static_cast<std::size_t>(n));
}

void check_row(std::string_view dataset, std::string_view file, std::string_view topic, double stamp,
               const core::LaserScan& scan, const std::vector<std::int8_t>& labels, std::string_view where) {
    require(std::isfinite(stamp), where, "stamp", stamp, "must be finite");
    check_text_field(dataset, where, "dataset");
    check_text_field(file, where, "file");
    check_text_field(topic, where, "topic");
    scan.validate(where);
    require(labels.size() == scan.ranges.size(), where, "labels.size()", labels.size(),
            "must equal the number of beams " + std::to_string(scan.ranges.size()));
    for (auto l : labels) require(l >= -1 && l <= 1, where, "label", static_cast<int>(l), "expected -1, 0 or 1");
}

}  // namespace

void read_scans_csv(std::istream& in, std::string_view name, std::vector<LabelledScan>& out) {
    std::vector<LabelledScan> rows;
    std::string line;
    std::size_t line_no = 0;
    if (!std::getline(in, line)) throw Error(std::string(name) + ": empty file, expected the scans CSV header");
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    require(line == kScansCsvHeader, where(name, 1), "header", line, "expected '" + std::string(kScansCsvHeader) + "'");
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line == "\r") continue;
        rows.push_back(parse_row(line, name, line_no));
    }
    if (in.bad()) throw Error(std::string(name) + ": read error after line " + std::to_string(line_no));
    out.insert(out.end(), std::make_move_iterator(rows.begin()), std::make_move_iterator(rows.end()));
}

std::vector<LabelledScan> read_scans_csv(const std::string& path) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open scans CSV");
    std::vector<LabelledScan> rows;
    read_scans_csv(in, path, rows);
    return rows;
}

void check_scans_csv_row(const LabelledScan& s, std::string_view where) {
    check_row(s.dataset, s.file, s.topic, s.stamp, s.scan, s.labels, where);
}

ScanCsvWriter::ScanCsvWriter(std::ostream& out, std::string name) : out_(&out), name_(std::move(name)) {
    *out_ << kScansCsvHeader << '\n';
    if (!*out_) throw Error(name_ + ": write failed");
}

ScanCsvWriter::ScanCsvWriter(const std::string& path)
    : file_(std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc)), out_(file_.get()), name_(path) {
    if (!*file_) throw Error(path + ": cannot create scans CSV file");
    *out_ << kScansCsvHeader << '\n';
    if (!*out_) throw Error(name_ + ": write failed");
}

ScanCsvWriter::~ScanCsvWriter() = default;

void ScanCsvWriter::write(const LabelledScan& s) {
    write(s.dataset, s.file, s.topic, s.scan_id, s.stamp, s.scan, s.labels);
}

void ScanCsvWriter::write(std::string_view dataset, std::string_view file, std::string_view topic, long long scan_id,
                          double stamp, const core::LaserScan& scan, const std::vector<std::int8_t>& labels) {
    try {
        check_row(dataset, file, topic, stamp, scan, labels, name_);
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + " (row " + std::to_string(rows_ + 1) + ")");
    }
    line_.clear();
    line_.append(dataset).append(",").append(file).append(",").append(topic).append(",");
    line_.append(std::to_string(scan_id)).append(",");
    for (double v : {stamp, scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max}) {
        append_number(line_, "%.17g", v);
        line_.push_back(',');
    }
    line_.append(std::to_string(scan.ranges.size())).append(",");
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        if (i) line_.push_back(' ');
        if (scan.is_valid(i)) append_number(line_, "%.9g", static_cast<double>(scan.ranges[i]));
        else line_.append("nan");
    }
    line_.push_back(',');
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (i) line_.push_back(' ');
        line_.append(labels[i] < 0 ? "-1" : labels[i] == 0 ? "0" : "1");
    }
    line_.push_back('\n');
    out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
    if (!*out_) throw Error(name_ + ": write failed");
    ++rows_;
}

void ScanCsvWriter::flush() {
    out_->flush();
    if (!*out_) throw Error(name_ + ": write failed");
}

void write_scans_csv(std::ostream& out, const std::vector<LabelledScan>& scans) {
    for (std::size_t k = 0; k < scans.size(); ++k)
        check_scans_csv_row(scans[k], "write_scans_csv: row " + std::to_string(k + 1));
    ScanCsvWriter writer(out, "write_scans_csv");
    for (const auto& s : scans) writer.write(s);
}

void write_scans_csv(const std::string& path, const std::vector<LabelledScan>& scans) {
    for (std::size_t k = 0; k < scans.size(); ++k)
        check_scans_csv_row(scans[k], path + ": row " + std::to_string(k + 1));
    ScanCsvWriter writer(path);
    for (const auto& s : scans) writer.write(s);
    writer.flush();
}

}  // namespace emonav::perception
