// Measured (or synthetic) records for modal identification: CSV with a
// header naming each channel (such as 2B08Z), one row per sample, and an
// optional first column of times (header "time_s").
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tb {

struct Records {
    std::vector<std::string> channels;
    Eigen::MatrixXd data;  // channels x samples
    double fs_from_time_hz = 0;  // from a time column, 0 without one
    double start_time_s = 0;     // of the first sample: from a time column, else 0
};

// Throws InputError naming the file, line and column: ragged rows, cells
// that are not numbers, NaN or infinite values, fewer than two samples.
Records readRecordsCsv(const std::string& path);

// Universal File Format dataset 58 (ASCII), one dataset per channel, evenly
// sampled real data (single or double precision); the channel's name is the
// dataset's first ID line. Channels must share their length and sampling.
Records readRecordsUff58(const std::string& path);

// By extension: .uff or .unv -> UFF 58, otherwise CSV.
Records readRecords(const std::string& path);

}  // namespace tb
