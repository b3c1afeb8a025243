#pragma once
/// \file
/// The trajectory log format read by `emonav metrics` and written by the simulator, and the offline
/// evaluation of such a log. Compiled: link emonav::io (evaluate_trajectory: emonav::emonav).
///
/// Format (UTF-8 text, comma-separated, '\n' or "\r\n" line ends, docs/metrics.md has the full spec):
///
///     t,robot_x,robot_y,robot_yaw,person_id,person_x,person_y,person_vx,person_vy,emotion,age
///     0,0,0,0,1,3,0.5,-0.5,0,angry,adult
///     0,0,0,0,2,4,-1,0,0,happy,child
///     0.1,0.03,0,0,,,,,,,
///
/// - one row per time step and person; the rows of one step are consecutive and repeat the same t and
///   robot pose; t strictly increases from step to step;
/// - a step with no people is ONE row whose seven person fields are all empty (last line above);
/// - units: t [s], positions [m] and yaw [rad] in the map frame, person velocity [m/s] in the map frame;
///   emotion is the person's TRUE emotion (happy|neutral|angry|unknown), age child|adult|elderly;
/// - the header names every column exactly once, in any order; lines starting with '#' and blank lines
///   are ignored.
/// Every bad row is an emonav::Error naming the file and line number; rows are never skipped.

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"
#include "emonav/metrics/episode.hpp"
#include "emonav/proxemics/person.hpp"

namespace emonav::metrics {

/// One logged step: time, robot ground-truth pose, and the people present (emotion = TRUE emotion).
struct TrajectoryStep {
    double t = 0.0;                         ///< [s]
    core::Pose2 robot;                      ///< [m, rad] map frame
    std::vector<proxemics::Person> people;  ///< map frame; only id, position, velocity, emotion, age are logged
};

/// A whole log, steps in time order.
struct Trajectory {
    std::vector<TrajectoryStep> steps;
};

/// Checks that parse_trajectory_csv makes beyond the format itself.
struct TrajectoryReadParams {
    /// A step interval longer than this many times the log's own period (the lower median of its step
    /// intervals) is an error: a time column that jumps (to 1e12 s in a 10 Hz log) is a broken log, and its
    /// one interval would dominate every time-weighted metric. 100 lets a 10 Hz log pause for 10 s (an
    /// engineering choice, no external source). Applied from 3 steps on (2 intervals); 0 disables it.
    double max_gap_factor = 100.0;

    /// Throws emonav::Error naming "TrajectoryReadParams" unless max_gap_factor is finite and either 0 or
    /// >= 1.
    void validate() const;
};

/// The header line (without line end) of the format.
std::string_view trajectory_csv_header();

/// Parses a log from `in`; `source` names it in error messages (e.g. the file path). Throws emonav::Error
/// naming source and line on: an empty input or a header without data rows, a missing, duplicate or
/// unknown column, a row with the wrong number of fields, a number that is empty, malformed, NaN or
/// infinite, an unknown emotion or age, a step whose rows disagree on the robot pose, t not increasing,
/// a duplicate person id within a step, a no-people row mixed with person rows, or (params) a step
/// interval far beyond the log's own period (the message names the line, the gap and the period).
Trajectory parse_trajectory_csv(std::istream& in, std::string_view source = "trajectory",
                                const TrajectoryReadParams& params = {});

/// Reads a log file. Throws emonav::Error when the file cannot be opened, and as parse_trajectory_csv.
Trajectory read_trajectory_csv(const std::string& path, const TrajectoryReadParams& params = {});

/// Writes the header line.
void write_trajectory_csv_header(std::ostream& out);
/// Appends one step (one row per person, or the empty-person row), numbers with round-trip precision.
/// Throws emonav::Error on non-finite values (nothing is written then).
void write_trajectory_csv_step(std::ostream& out, double t, const core::Pose2& robot,
                               const std::vector<proxemics::Person>& people);
/// \overload People as HumanState (the same columns; d_c and body radius are not logged).
void write_trajectory_csv_step(std::ostream& out, double t, const core::Pose2& robot,
                               const std::vector<HumanState>& people);
/// Writes a whole log (header and steps).
void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory);
/// Writes a whole log to `path`. Throws emonav::Error when the file cannot be written.
void write_trajectory_csv(const std::string& path, const Trajectory& trajectory);

/// Runs an EpisodeRecorder over every step (people's d_c from params.personal_distances, body radius
/// params.body_radii by age). When `series` is non-null it receives the SII series. Throws like
/// EpisodeRecorder::record (with the step index in the message). Compiled into emonav::emonav (the rest of
/// this file: emonav::io).
EpisodeMetrics evaluate_trajectory(const Trajectory& trajectory, const EpisodeParams& params,
                                   std::vector<SiiSample>* series = nullptr);

}  // namespace emonav::metrics
