// Trajectory CSV: strict reader (every bad row is an error with its line number) and writer.
#include "emonav/metrics/trajectory_csv.hpp"
#include "emonav/core/detail/parse_number.hpp"
#include "emonav/core/detail/regular_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

namespace emonav::metrics {
namespace {

constexpr std::array<std::string_view, 11> kColumns = {"t",         "robot_x",  "robot_y",  "robot_yaw",
                                                       "person_id", "person_x", "person_y", "person_vx",
                                                       "person_vy", "emotion",  "age"};
enum Col { T, RX, RY, RYAW, PID, PX, PY, PVX, PVY, EMO, AGE };

std::string where(std::string_view source, std::size_t line) {
    return std::string(source) + ":" + std::to_string(line);
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    for (char c : line) {
        if (c == ',') {
            out.push_back(field);
            field.clear();
        } else {
            field.push_back(c);
        }
    }
    out.push_back(field);
    for (std::string& f : out) {  // trim spaces
        const auto b = f.find_first_not_of(" \t");
        const auto e = f.find_last_not_of(" \t");
        f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
    }
    return out;
}

double parse_number(const std::string& text, const std::string& at, std::string_view column) {
    const double v = core::detail::parse_number_or_throw<double>(text, at, column);
    if (!std::isfinite(v)) throw field_error(at, column, text, "must be finite");
    return v;
}

int parse_id(const std::string& text, const std::string& at) {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < -2147483647L || v > 2147483647L)
        throw field_error(at, "person_id", text, "not an integer");
    return static_cast<int>(v);
}

void put(std::ostream& out, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out << buf;
}

}  // namespace

std::string_view trajectory_csv_header() {
    return "t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age";
}

void TrajectoryReadParams::validate() const {
    require(std::isfinite(max_gap_factor) && (max_gap_factor == 0.0 || max_gap_factor >= 1.0), "TrajectoryReadParams",
            "max_gap_factor", max_gap_factor, "must be 0 (no check) or a finite number >= 1");
}

namespace {

// Refuses a step interval beyond params.max_gap_factor times the lower median interval.
void check_gaps(const Trajectory& tr, const std::vector<std::size_t>& step_lines, std::string_view source,
                const TrajectoryReadParams& params) {
    if (params.max_gap_factor == 0.0 || tr.steps.size() < 3) return;
    std::vector<double> intervals(tr.steps.size() - 1);
    for (std::size_t i = 1; i < tr.steps.size(); ++i) intervals[i - 1] = tr.steps[i].t - tr.steps[i - 1].t;
    std::vector<double> sorted = intervals;
    const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>((sorted.size() - 1) / 2);
    std::nth_element(sorted.begin(), mid, sorted.end());
    const double period = *mid;
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        if (intervals[i] <= params.max_gap_factor * period) continue;
        std::ostringstream why;
        why.precision(6);
        why << "jumps " << intervals[i]
            << " s after the previous step, more than max_gap_factor = " << params.max_gap_factor
            << " times the log's period " << period << " s (the median step)";
        throw field_error(where(source, step_lines[i + 1]), "t", tr.steps[i + 1].t, why.str());
    }
}

}  // namespace

Trajectory parse_trajectory_csv(std::istream& in, std::string_view source, const TrajectoryReadParams& params) {
    params.validate();
    std::vector<std::size_t> step_lines;  // the line of each step's first row
    std::string line;
    std::size_t line_no = 0;
    std::array<int, 11> index{};
    index.fill(-1);
    std::size_t field_count = 0;
    bool have_header = false;
    Trajectory out;
    bool last_step_empty_row = false;

    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
        const std::vector<std::string> fields = split(line);
        const std::string at = where(source, line_no);
        if (!have_header) {
            for (std::size_t i = 0; i < fields.size(); ++i) {
                int col = -1;
                for (std::size_t c = 0; c < kColumns.size(); ++c)
                    if (fields[i] == kColumns[c]) col = static_cast<int>(c);
                if (col < 0) throw field_error(at, "header column", fields[i], "unknown column");
                if (index[static_cast<std::size_t>(col)] >= 0)
                    throw field_error(at, "header column", fields[i], "duplicate column");
                index[static_cast<std::size_t>(col)] = static_cast<int>(i);
            }
            for (std::size_t c = 0; c < kColumns.size(); ++c)
                if (index[c] < 0) throw field_error(at, "header", std::string(kColumns[c]), "missing column");
            field_count = fields.size();
            have_header = true;
            continue;
        }
        if (fields.size() != field_count)
            throw field_error(at, "field count", fields.size(), "expected " + std::to_string(field_count));
        auto f = [&](Col c) -> const std::string& { return fields[static_cast<std::size_t>(index[c])]; };

        const double t = parse_number(f(T), at, "t");
        const core::Pose2 robot(parse_number(f(RX), at, "robot_x"), parse_number(f(RY), at, "robot_y"),
                                parse_number(f(RYAW), at, "robot_yaw"));
        bool all_empty = true, any_empty = false;
        for (Col c : {PID, PX, PY, PVX, PVY, EMO, AGE}) {
            all_empty = all_empty && f(c).empty();
            any_empty = any_empty || f(c).empty();
        }
        if (any_empty && !all_empty)
            throw field_error(at, "person fields", line, "either all seven person fields or none must be empty");

        const bool new_step = out.steps.empty() || t != out.steps.back().t;
        if (new_step) {
            if (!out.steps.empty() && !(t > out.steps.back().t))
                throw field_error(at, "t", t, "must increase from step to step (rows of one step are consecutive)");
            out.steps.emplace_back();
            step_lines.push_back(line_no);
            out.steps.back().t = t;
            out.steps.back().robot = robot;
            last_step_empty_row = false;
        } else {
            const core::Pose2& r = out.steps.back().robot;
            if (r.x() != robot.x() || r.y() != robot.y() || r.yaw != robot.yaw)
                throw field_error(at, "robot pose", robot.position.transpose(),
                                  "differs from the earlier rows of the same step");
            if (all_empty || last_step_empty_row)
                throw field_error(at, "person_id", f(PID), "a no-people row must be the only row of its step");
        }
        if (all_empty) {
            last_step_empty_row = true;
            continue;
        }
        proxemics::Person p;
        p.id = parse_id(f(PID), at);
        p.position = core::Vec2(parse_number(f(PX), at, "person_x"), parse_number(f(PY), at, "person_y"));
        p.velocity = core::Vec2(parse_number(f(PVX), at, "person_vx"), parse_number(f(PVY), at, "person_vy"));
        p.emotion = proxemics::parse_emotion(f(EMO), at);
        p.age = proxemics::parse_age_group(f(AGE), at);
        for (const proxemics::Person& q : out.steps.back().people)
            if (q.id == p.id) throw field_error(at, "person_id", p.id, "duplicate within one step");
        out.steps.back().people.push_back(p);
    }
    if (in.bad()) throw field_error(source, "stream", "read", "I/O error");
    if (!have_header) throw field_error(source, "file", "empty", "no header line");
    if (out.steps.empty()) throw field_error(source, "file", "header only", "no data rows");
    check_gaps(out, step_lines, source, params);
    return out;
}

Trajectory read_trajectory_csv(const std::string& path, const TrajectoryReadParams& params) {
    core::detail::require_regular_file_or_absent(path, path, "file");
    std::ifstream in(path);
    if (!in) throw field_error(path, "file", path, "cannot open");
    return parse_trajectory_csv(in, path, params);
}

void write_trajectory_csv_header(std::ostream& out) { out << trajectory_csv_header() << '\n'; }

namespace {
template <typename PersonT>
void write_step(std::ostream& out, double t, const core::Pose2& robot, const std::vector<PersonT>& people) {
    require(std::isfinite(t), "write_trajectory_csv", "t", t, "must be finite");
    robot.validate("write_trajectory_csv robot pose");
    for (const PersonT& p : people) {
        require(p.position.allFinite(), "write_trajectory_csv", "person position", p.position.transpose(),
                "must be finite");
        require(p.velocity.allFinite(), "write_trajectory_csv", "person velocity", p.velocity.transpose(),
                "must be finite");
    }
    auto prefix = [&] {
        put(out, t);
        out << ',';
        put(out, robot.x());
        out << ',';
        put(out, robot.y());
        out << ',';
        put(out, robot.yaw);
        out << ',';
    };
    if (people.empty()) {
        prefix();
        out << ",,,,,,\n";
        return;
    }
    for (const PersonT& p : people) {
        prefix();
        out << p.id << ',';
        put(out, p.position.x());
        out << ',';
        put(out, p.position.y());
        out << ',';
        put(out, p.velocity.x());
        out << ',';
        put(out, p.velocity.y());
        out << ',' << proxemics::to_string(p.emotion) << ',' << proxemics::to_string(p.age) << '\n';
    }
}

}  // namespace

void write_trajectory_csv_step(std::ostream& out, double t, const core::Pose2& robot,
                               const std::vector<proxemics::Person>& people) {
    write_step(out, t, robot, people);
}

void write_trajectory_csv_step(std::ostream& out, double t, const core::Pose2& robot,
                               const std::vector<HumanState>& people) {
    write_step(out, t, robot, people);
}

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory) {
    write_trajectory_csv_header(out);
    for (const TrajectoryStep& s : trajectory.steps) write_trajectory_csv_step(out, s.t, s.robot, s.people);
}

void write_trajectory_csv(const std::string& path, const Trajectory& trajectory) {
    std::ostringstream buffer;  // format fully first: a bad value leaves no half-written file
    write_trajectory_csv(buffer, trajectory);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw field_error(path, "file", path, "cannot open for writing");
    out << buffer.str();
    out.flush();
    if (!out) throw field_error(path, "file", path, "write failed");
}

}  // namespace emonav::metrics
