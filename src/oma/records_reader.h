// Measured (or synthetic) records for modal identification, from CSV (a
// header naming each channel, such as 2B08Z, one row per sample, and an
// optional first column of times, header "time_s") or from UFF dataset 58.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tb {

// The highest sampling frequency records may have (a microsecond's step).
inline constexpr double kMaxSampleRate_hz = 1e6;

struct Records {
    std::vector<std::string> channels;
    Eigen::MatrixXd data;  // channels x samples
    // Sampling frequency the file states: CSV, from the time column (0
    // without one); UFF 58, 1 / the abscissa increment of record 7.
    double fs_from_time_hz = 0;
    // Time of the first sample: CSV, from the time column (0 without one);
    // UFF 58, always 0 (record 7's abscissa start is not read into it).
    double start_time_s = 0;
};

// CSV; lines starting with '#' and blank lines are skipped. Throws InputError
// naming the file, line and column: ragged rows, cells that are not numbers,
// NaN or infinite values, fewer than two samples, and (line 0) a time column
// that is not uniformly sampled.
Records readRecordsCsv(const std::string& path);

// Universal File Format dataset 58 (ASCII), one dataset per channel, evenly
// sampled real data (single or double precision); the channel's name is the
// dataset's first ID line (channelN when blank). Channels must share their
// length and sampling. Throws InputError naming the file and line: another
// dataset type, complex or unevenly sampled data, a value count other than
// record 7 announces, a cell that is not a finite number.
Records readRecordsUff58(const std::string& path);

// By the last four characters of the path: .uff or .unv -> UFF 58, otherwise CSV.
Records readRecords(const std::string& path);

// The sampling frequency of records read from `path`: fs_option_hz (a
// command's --fs) when positive, else the one the file states. Throws
// InputError naming the file when there is neither, or both disagree.
double findRecordsSampleRate(const Records& rec, double fs_option_hz, const std::string& path);

}  // namespace tb
