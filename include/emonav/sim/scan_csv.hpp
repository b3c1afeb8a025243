#pragma once
/// \file
/// Writes labelled scans in the shared scans-CSV format of the leg-detection data (leg-detection reference
/// 4.1): header `dataset,file,topic,scan_id,stamp,angle_min,angle_increment,range_min,range_max,n_beams,
/// ranges,labels`, ranges space-separated in metres with `nan` for an invalid beam, labels space-separated
/// (1 leg, 0 anything else, -1 no valid return).

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "emonav/core/laser_scan.hpp"
#include "emonav/sim/world.hpp"

namespace emonav::sim {

/// A scans-CSV file being written. Not thread-safe. The file is flushed and closed on destruction.
class ScanCsvWriter {
public:
    /// Creates (truncates) `path` and writes the header. Throws emonav::Error naming the path on failure.
    explicit ScanCsvWriter(const std::string& path);
    ~ScanCsvWriter();
    ScanCsvWriter(const ScanCsvWriter&) = delete;
    ScanCsvWriter& operator=(const ScanCsvWriter&) = delete;

    /// Appends one row. A beam is written as `nan` unless it is a valid return (LaserScan::is_valid).
    /// Throws emonav::Error when labels.size() != scan.size() (nothing is written) or on a write error.
    /// `dataset`, `file` and `topic` must not contain commas or newlines (throws otherwise).
    void write(std::string_view dataset, std::string_view file, std::string_view topic, long scan_id, double stamp,
               const core::LaserScan& scan, const BeamLabels& labels);

    /// Rows written so far.
    long rows() const { return rows_; }

private:
    struct Closer {
        void operator()(std::FILE* f) const {
            if (f) std::fclose(f);
        }
    };
    std::unique_ptr<std::FILE, Closer> file_;
    std::string path_;
    std::string line_;
    long rows_ = 0;
};

}  // namespace emonav::sim
