#pragma once
/// \file
/// The three small CSV files of people tracking on recordings (docs/perception.md, "Tracking recordings").
/// Compiled: link emonav::io. The files:
///
///   odometry  `stamp,x,y,yaw`                          pose of the scan's frame in the odometry frame
///   tracks    `stamp,track_id,x,y,vx,vy,confidence`    one row per confirmed track per scan (`legs track`)
///   truth     `stamp,person_id,x,y`                    annotated people (`legs mot`, the simulator)
///
/// Stamps in seconds, positions in metres, yaw in radians, velocities in m/s; tracks and truth are in
/// the frame of the scan at that stamp (x forward, y left). Each file starts with its header line exactly.
/// Readers throw emonav::Error naming `file:line`, the column and the value on a wrong header, a wrong
/// column count, a number that does not parse or is not finite, an id that is not a non-negative integer,
/// a confidence outside [0, 1], a duplicate (stamp, id) row, or odometry stamps that do not increase;
/// their output is only assigned when the whole file is good.

#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/geometry.hpp"

namespace emonav::perception {

/// The header lines (without the line break).
inline constexpr std::string_view kOdometryCsvHeader = "stamp,x,y,yaw";
inline constexpr std::string_view kTracksCsvHeader = "stamp,track_id,x,y,vx,vy,confidence";
inline constexpr std::string_view kTruthCsvHeader = "stamp,person_id,x,y";

/// One odometry sample: where the scan's frame was at `stamp`.
struct OdometrySample {
    double stamp = 0.0;  ///< [s]
    core::Pose2 pose;    ///< [m, rad] the scan frame in the odometry frame
};

/// One confirmed track at one scan.
struct TrackRow {
    double stamp = 0.0;                        ///< [s] the scan's stamp
    int track_id = 0;                          ///< >= 0, stable over the track's life
    core::Vec2 position = core::Vec2::Zero();  ///< [m] the scan's frame at that scan
    core::Vec2 velocity = core::Vec2::Zero();  ///< [m/s] over the ground, in the axes of that scan's frame
    double confidence = 0.0;                   ///< [0, 1] the tracker's filtered leg probability
};

/// One annotated person at one stamp.
struct TruthRow {
    double stamp = 0.0;                        ///< [s]
    int person_id = 0;                         ///< >= 0
    core::Vec2 position = core::Vec2::Zero();  ///< [m] the scan's frame at that stamp
};

/// Readers of whole files from a stream; `name` (usually the path) prefixes error messages.
std::vector<OdometrySample> read_odometry_csv(std::istream& in, std::string_view name);
std::vector<TrackRow> read_tracks_csv(std::istream& in, std::string_view name);
std::vector<TruthRow> read_truth_csv(std::istream& in, std::string_view name);
/// Readers of files; also throw emonav::Error naming the path when it cannot be opened or is not a file.
std::vector<OdometrySample> read_odometry_csv(const std::string& path);
std::vector<TrackRow> read_tracks_csv(const std::string& path);
std::vector<TruthRow> read_truth_csv(const std::string& path);

/// Row writer of one of the three files: writes the header on construction, then one line per call.
/// Stamps with 9 decimals (nanoseconds), other values with 6 (micrometres, microradians). Values are
/// checked before a byte of the row is written. Not thread-safe.
class TrackingCsvWriter {
public:
    /// The file kinds.
    enum class Kind { odometry, tracks, truth };
    /// Writes the header of `kind` to `out`, which must outlive the writer; `name` names it in errors.
    TrackingCsvWriter(Kind kind, std::ostream& out, std::string name);
    /// Creates (truncates) `path` and writes the header; throws emonav::Error naming the path on failure.
    TrackingCsvWriter(Kind kind, const std::string& path);
    ~TrackingCsvWriter();
    TrackingCsvWriter(const TrackingCsvWriter&) = delete;
    TrackingCsvWriter& operator=(const TrackingCsvWriter&) = delete;

    /// Appends a row; throws emonav::Error when the writer is of another kind, a value is not finite, an
    /// id is negative, a confidence lies outside [0, 1], or the write fails.
    void write(const OdometrySample& row);
    void write(const TrackRow& row);
    void write(const TruthRow& row);
    /// Flushes; throws emonav::Error naming the output when that fails.
    void flush();
    long long rows() const { return rows_; }

private:
    void emit(Kind kind, const double* values, std::size_t count, int id);

    Kind kind_;
    std::unique_ptr<std::ofstream> file_;
    std::ostream* out_;
    std::string name_;
    std::string line_;
    long long rows_ = 0;
};

}  // namespace emonav::perception
