#pragma once
/// \file
/// Labelled laser scans in the project's scans CSV format (one row per scan, per-beam labels), the format
/// of the leg_tracker training scans and of the simulator's recorded scans. See docs/perception.md.
/// Compiled: link emonav::io.
///
/// Header (exactly):
///   dataset,file,topic,scan_id,stamp,angle_min,angle_increment,range_min,range_max,n_beams,ranges,labels
/// `ranges`: n_beams space-separated metres, `nan` for an invalid beam; `labels`: n_beams space-separated
/// integers, 1 = on a leg, 0 = on something that is not a leg, -1 = unknown.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "emonav/core/laser_scan.hpp"

namespace emonav::perception {

/// Beam label values of the scans CSV.
inline constexpr std::int8_t kBeamLeg = 1;       ///< the beam hits a leg
inline constexpr std::int8_t kBeamNotLeg = 0;    ///< the beam hits something that is not a leg
inline constexpr std::int8_t kBeamUnknown = -1;  ///< unknown, ambiguous or invalid

/// The exact header line of the scans CSV (without the line break).
inline constexpr std::string_view kScansCsvHeader =
    "dataset,file,topic,scan_id,stamp,angle_min,angle_increment,range_min,range_max,n_beams,ranges,labels";

/// One row of the scans CSV: a scan, where it came from, and one label per beam.
struct LabelledScan {
    std::string dataset;              ///< data set id, e.g. "lt_train"
    std::string file;                 ///< source recording; the grouping key for cross-validation
    std::string topic;                ///< sensor topic within the recording
    long long scan_id = 0;            ///< index within `file` (restarts at 0 per file)
    double stamp = 0.0;               ///< [s]
    core::LaserScan scan;             ///< ranges are NaN for invalid beams
    std::vector<std::int8_t> labels;  ///< one of kBeamLeg, kBeamNotLeg, kBeamUnknown per beam
};

/// Reads every row of a scans CSV from `in`. `name` (usually the file path) prefixes error messages.
/// Throws emonav::Error naming `name`, the 1-based line number and the field on: a wrong header, a wrong
/// column count, a non-numeric or non-finite header field, n_beams not matching the number of ranges or
/// labels, a label outside {-1, 0, 1}, or a scan whose header fields fail LaserScan::validate().
/// Rows are parsed into a temporary: on error `out` is left unchanged. Appends to `out`.
void read_scans_csv(std::istream& in, std::string_view name, std::vector<LabelledScan>& out);

/// Reads a scans CSV file. Throws emonav::Error when the file cannot be opened or is malformed (see above).
std::vector<LabelledScan> read_scans_csv(const std::string& path);

/// Checks that `scan` can be written as a scans-CSV row: text fields without a comma, quote or line
/// break, a valid scan header (LaserScan::validate), labels one per beam and in {-1, 0, 1}. Throws
/// emonav::Error naming `where`, the field and the value otherwise.
void check_scans_csv_row(const LabelledScan& scan, std::string_view where);

/// The one writer of the scans CSV format (the perception tools and the simulator's --record-scans).
/// Lossless: a beam is `nan` unless it is a valid return (LaserScan::is_valid), a valid range is written
/// with 9 significant digits (every float reads back bit for bit), the header numbers and the stamp with
/// 17 (every double reads back bit for bit); labels are written as given. Rows are checked
/// (check_scans_csv_row) and formatted whole before a byte of them is written, so a rejected row leaves
/// nothing behind. No allocation per row once the line buffer has grown. Not thread-safe.
class ScanCsvWriter {
public:
    /// Writes the header line to `out`, which must outlive the writer. `name` names the output in errors.
    explicit ScanCsvWriter(std::ostream& out, std::string name = "scans CSV");
    /// Creates (truncates) the file `path` and writes the header. Throws emonav::Error naming the path
    /// when it cannot be created.
    explicit ScanCsvWriter(const std::string& path);
    ~ScanCsvWriter();
    ScanCsvWriter(const ScanCsvWriter&) = delete;
    ScanCsvWriter& operator=(const ScanCsvWriter&) = delete;

    /// Appends one row. Throws emonav::Error (see check_scans_csv_row, or a write error naming the output).
    void write(const LabelledScan& scan);
    /// Appends one row from its parts (no copy of the scan). Same checks and errors as write(LabelledScan).
    void write(std::string_view dataset, std::string_view file, std::string_view topic, long long scan_id, double stamp,
               const core::LaserScan& scan, const std::vector<std::int8_t>& labels);
    /// Flushes the output; throws emonav::Error naming it when the flush fails.
    void flush();
    /// Rows written so far.
    long long rows() const { return rows_; }

private:
    std::unique_ptr<std::ofstream> file_;  // owned when writing to a path
    std::ostream* out_;
    std::string name_;
    std::string line_;
    long long rows_ = 0;
};

/// Writes `scans` as a scans CSV (header line first) with ScanCsvWriter, after checking every row, so
/// that a bad row leaves `out` untouched. Throws emonav::Error as check_scans_csv_row.
void write_scans_csv(std::ostream& out, const std::vector<LabelledScan>& scans);

/// Writes a scans CSV file; throws emonav::Error when it cannot be written (or as above).
void write_scans_csv(const std::string& path, const std::vector<LabelledScan>& scans);

}  // namespace emonav::perception
