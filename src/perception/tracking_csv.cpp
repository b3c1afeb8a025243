// Readers and writers of the odometry, tracks and truth CSV files (see tracking_csv.hpp).
#include "emonav/perception/tracking_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <set>
#include <utility>

#include "emonav/core/detail/regular_file.hpp"

namespace emonav::perception {
namespace {

std::string_view header_of(TrackingCsvWriter::Kind kind) {
    switch (kind) {
        case TrackingCsvWriter::Kind::odometry: return kOdometryCsvHeader;
        case TrackingCsvWriter::Kind::tracks: return kTracksCsvHeader;
        case TrackingCsvWriter::Kind::truth: return kTruthCsvHeader;
    }
    return kTruthCsvHeader;
}

/// The comma-separated column names of a header.
std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
        if (i == line.size() || line[i] == ',') {
            out.push_back(line.substr(start, i - start));
            start = i + 1;
        }
    return out;
}

std::string_view trimmed(std::string_view t) {
    while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.remove_suffix(1);
    return t;
}

/// Reads every data row of a numeric CSV with the exact `header`, calling row(values, where) with the
/// parsed (finite) numbers of each row.
template <typename RowFn>
void read_rows(std::istream& in, std::string_view name, std::string_view header, RowFn&& row) {
    const std::vector<std::string_view> columns = split(header);
    std::string line;
    std::size_t line_no = 1;
    if (!std::getline(in, line))
        throw Error(std::string(name) + ": empty file, expected the header '" + std::string(header) + "'");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    require(line == header, std::string(name) + ":1", "header", line, "expected '" + std::string(header) + "'");
    std::vector<double> values(columns.size());
    while (std::getline(in, line)) {
        ++line_no;
        if (trimmed(line).empty()) continue;
        const std::string where = std::string(name) + ":" + std::to_string(line_no);
        const std::vector<std::string_view> fields = split(line);
        require(fields.size() == columns.size(), where, "columns", fields.size(),
                "expected " + std::to_string(columns.size()) + " (" + std::string(header) + ")");
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const std::string_view t = trimmed(fields[c]);
            const char* first = t.data();
            if (!t.empty() && *first == '+') ++first;
            double v = 0.0;
            const auto r = std::from_chars(first, t.data() + t.size(), v);
            require(!t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v), where,
                    columns[c], t, "not a finite number");
            values[c] = v;
        }
        row(values, where);
    }
    if (in.bad()) throw Error(std::string(name) + ": read error after line " + std::to_string(line_no));
}

int id_of(double v, const std::string& where, std::string_view column) {
    require(v >= 0.0 && v <= 2147483647.0 && v == std::floor(v), where, column, v, "must be an integer >= 0");
    return static_cast<int>(v);
}

template <typename T>
std::vector<T> read_file(const std::string& path, std::vector<T> (*reader)(std::istream&, std::string_view)) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open");
    return reader(in, path);
}

}  // namespace

std::vector<OdometrySample> read_odometry_csv(std::istream& in, std::string_view name) {
    std::vector<OdometrySample> out;
    read_rows(in, name, kOdometryCsvHeader, [&](const std::vector<double>& v, const std::string& where) {
        require(out.empty() || v[0] > out.back().stamp, where, "stamp", v[0], "odometry stamps must increase");
        out.push_back({v[0], core::Pose2(v[1], v[2], core::normalize_angle(v[3]))});
    });
    return out;
}

std::vector<TrackRow> read_tracks_csv(std::istream& in, std::string_view name) {
    std::vector<TrackRow> out;
    std::set<std::pair<double, int>> seen;
    read_rows(in, name, kTracksCsvHeader, [&](const std::vector<double>& v, const std::string& where) {
        TrackRow r;
        r.stamp = v[0];
        r.track_id = id_of(v[1], where, "track_id");
        r.position = core::Vec2(v[2], v[3]);
        r.velocity = core::Vec2(v[4], v[5]);
        r.confidence = v[6];
        require(r.confidence >= 0.0 && r.confidence <= 1.0, where, "confidence", r.confidence, "must lie in [0, 1]");
        require(seen.insert({r.stamp, r.track_id}).second, where, "track_id", r.track_id,
                "appears twice at this stamp");
        out.push_back(r);
    });
    return out;
}

std::vector<TruthRow> read_truth_csv(std::istream& in, std::string_view name) {
    std::vector<TruthRow> out;
    std::set<std::pair<double, int>> seen;
    read_rows(in, name, kTruthCsvHeader, [&](const std::vector<double>& v, const std::string& where) {
        TruthRow r;
        r.stamp = v[0];
        r.person_id = id_of(v[1], where, "person_id");
        r.position = core::Vec2(v[2], v[3]);
        require(seen.insert({r.stamp, r.person_id}).second, where, "person_id", r.person_id,
                "appears twice at this stamp");
        out.push_back(r);
    });
    return out;
}

std::vector<OdometrySample> read_odometry_csv(const std::string& path) { return read_file(path, &read_odometry_csv); }
std::vector<TrackRow> read_tracks_csv(const std::string& path) { return read_file(path, &read_tracks_csv); }
std::vector<TruthRow> read_truth_csv(const std::string& path) { return read_file(path, &read_truth_csv); }

TrackingCsvWriter::TrackingCsvWriter(Kind kind, std::ostream& out, std::string name)
    : kind_(kind), out_(&out), name_(std::move(name)) {
    *out_ << header_of(kind_) << '\n';
    if (!*out_) throw Error(name_ + ": write failed");
}

TrackingCsvWriter::TrackingCsvWriter(Kind kind, const std::string& path)
    : kind_(kind),
      file_(std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc)),
      out_(file_.get()),
      name_(path) {
    if (!*file_) throw Error(path + ": cannot create file");
    *out_ << header_of(kind_) << '\n';
    if (!*out_) throw Error(name_ + ": write failed");
}

TrackingCsvWriter::~TrackingCsvWriter() = default;

void TrackingCsvWriter::emit(Kind kind, const double* values, std::size_t count, int id) {
    require(kind == kind_, name_, "row", header_of(kind),
            "this writer writes '" + std::string(header_of(kind_)) + "' rows");
    for (std::size_t i = 0; i < count; ++i)
        require(std::isfinite(values[i]), name_, "value", values[i], "must be finite");
    require(id >= 0, name_, "id", id, "must be >= 0");
    char buf[48];
    line_.clear();
    int n = std::snprintf(buf, sizeof buf, "%.9f", values[0]);
    line_.append(buf, static_cast<std::size_t>(n));
    if (kind != Kind::odometry) line_.append(",").append(std::to_string(id));
    for (std::size_t i = 1; i < count; ++i) {
        n = std::snprintf(buf, sizeof buf, ",%.6f", values[i]);
        line_.append(buf, static_cast<std::size_t>(n));
    }
    line_.push_back('\n');
    out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
    if (!*out_) throw Error(name_ + ": write failed");
    ++rows_;
}

void TrackingCsvWriter::write(const OdometrySample& r) {
    const double v[] = {r.stamp, r.pose.position.x(), r.pose.position.y(), r.pose.yaw};
    emit(Kind::odometry, v, 4, 0);
}

void TrackingCsvWriter::write(const TrackRow& r) {
    require(r.confidence >= 0.0 && r.confidence <= 1.0, name_, "confidence", r.confidence, "must lie in [0, 1]");
    const double v[] = {r.stamp, r.position.x(), r.position.y(), r.velocity.x(), r.velocity.y(), r.confidence};
    emit(Kind::tracks, v, 6, r.track_id);
}

void TrackingCsvWriter::write(const TruthRow& r) {
    const double v[] = {r.stamp, r.position.x(), r.position.y()};
    emit(Kind::truth, v, 3, r.person_id);
}

void TrackingCsvWriter::flush() {
    out_->flush();
    if (!*out_) throw Error(name_ + ": write failed");
}

}  // namespace emonav::perception
