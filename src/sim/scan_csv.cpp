// The scans-CSV writer.
#include "emonav/sim/scan_csv.hpp"

#include <cinttypes>

namespace emonav::sim {

ScanCsvWriter::ScanCsvWriter(const std::string& path) : file_(std::fopen(path.c_str(), "w")), path_(path) {
    if (!file_) throw Error(path + ": cannot create scans CSV file");
    std::fputs("dataset,file,topic,scan_id,stamp,angle_min,angle_increment,range_min,range_max,n_beams,ranges,labels\n",
               file_.get());
}

ScanCsvWriter::~ScanCsvWriter() = default;

namespace {
void check_field(std::string_view value, const std::string& path, const char* name) {
    for (char c : value)
        if (c == ',' || c == '\n' || c == '\r') throw field_error(path, name, value, "must not contain commas or newlines");
}
}  // namespace

void ScanCsvWriter::write(std::string_view dataset, std::string_view file, std::string_view topic, long scan_id,
                          double stamp, const core::LaserScan& scan, const BeamLabels& labels) {
    require(labels.size() == scan.size(), path_, "labels.size()", labels.size(), "must equal the number of beams");
    check_field(dataset, path_, "dataset");
    check_field(file, path_, "file");
    check_field(topic, path_, "topic");
    char buf[64];
    line_.clear();
    line_.append(dataset).append(",").append(file).append(",").append(topic).append(",");
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%.9f,%.9f,", scan_id, stamp, scan.angle_min, scan.angle_increment);
    line_.append(buf);
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%zu,", scan.range_min, scan.range_max, scan.size());
    line_.append(buf);
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (i) line_.push_back(' ');
        if (scan.is_valid(i)) {
            std::snprintf(buf, sizeof buf, "%.4f", static_cast<double>(scan.ranges[i]));
            line_.append(buf);
        } else {
            line_.append("nan");
        }
    }
    line_.push_back(',');
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (i) line_.push_back(' ');
        // A beam that the CSV marks nan carries no label.
        const int label = scan.is_valid(i) ? labels[i] : -1;
        std::snprintf(buf, sizeof buf, "%d", label);
        line_.append(buf);
    }
    line_.push_back('\n');
    if (std::fputs(line_.c_str(), file_.get()) < 0) throw Error(path_ + ": write error");
    ++rows_;
}

}  // namespace emonav::sim
