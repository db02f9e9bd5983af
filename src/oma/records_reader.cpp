#include "oma/records_reader.h"

#include "io/csv_line.h"
#include "io/input_error.h"
#include "io/input_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace tb {
Records readRecordsCsv(const std::string& path) {
    std::istringstream in(readInputText(path, "the records file"));
    Records r;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line[0] != '#') break;
    }
    const std::vector<std::string> header = splitCsvLine(line);
    if (header.empty() || header[0].empty())
        throw InputError(path, line_no, "expected a header row naming the channels");
    const bool has_time = header[0] == "time_s";
    r.channels.assign(header.begin() + (has_time ? 1 : 0), header.end());
    if (r.channels.empty()) throw InputError(path, line_no, "no channel columns");
    for (size_t c = 0; c < r.channels.size(); ++c)
        if (r.channels[c].empty() || r.channels[c] == "time_s" ||
            std::find(r.channels.begin(), r.channels.begin() + c, r.channels[c]) != r.channels.begin() + c)
            throw InputError(path, line_no, "channel " + std::to_string(c + 1) + " '" + r.channels[c] +
                                                "': every channel needs a name of its own (and time_s comes first)");
    std::vector<double> values, times;
    for (std::string text; std::getline(in, text);) {
        ++line_no;
        if (text.empty() || text[0] == '#') continue;
        const std::vector<std::string> cells = splitCsvLine(text);
        if (cells.size() != header.size())
            throw InputError(path, line_no, "ragged row: " + std::to_string(cells.size()) +
                                                " cells, the header has " +
                                                std::to_string(header.size()));
        for (size_t c = 0; c < cells.size(); ++c) {
            double v;
            if (!parseCsvNumber(cells[c], &v))
                throw InputError(path, line_no, "column " + std::to_string(c + 1) + " ('" +
                                                    header[c] + "'): '" + cells[c] +
                                                    "' is not a number");
            if (!std::isfinite(v))
                throw InputError(path, line_no, "column " + std::to_string(c + 1) + " ('" +
                                                    header[c] + "'): NaN or infinite value");
            (has_time && c == 0 ? times : values).push_back(v);
        }
    }
    const int n = values.size() / r.channels.size();
    if (n < 2) throw InputError(path, line_no, "fewer than two samples");
    r.data = Eigen::Map<Eigen::MatrixXd>(values.data(), r.channels.size(), n);
    if (has_time) {
        const double dt = (times.back() - times.front()) / (n - 1);
        if (!(dt > 0 && 1 / dt <= kMaxSampleRate_hz))
            throw InputError(path, 0, "time_s must increase, by a step of at least 1 microsecond (1 MHz)");
        for (int k = 1; k < n; ++k)
            if (!(std::abs(times[k] - times[k - 1] - dt) <= 1e-6 * dt + 1e-12))
                throw InputError(path, 0, "time_s is not uniformly sampled (sample " +
                                              std::to_string(k + 1) + ")");
        r.fs_from_time_hz = 1 / dt;
        r.start_time_s = times.front();
    }
    return r;
}

Records readRecordsUff58(const std::string& path) {
    std::istringstream in(readInputText(path, "the records file"));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        lines.push_back(l);
    }
    Records r;
    std::vector<std::vector<double>> channels;
    double dt = 0;
    auto trim = [](const std::string& t) {
        const size_t a = t.find_first_not_of(' '), b = t.find_last_not_of(' ');
        return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    size_t i = 0;
    while (i < lines.size()) {
        if (trim(lines[i]).empty()) { ++i; continue; }
        if (trim(lines[i]) != "-1") throw InputError(path, i + 1, "expected -1 opening a dataset");
        if (i + 12 >= lines.size()) throw InputError(path, i + 1, "dataset cut short");
        if (trim(lines[i + 1]) != "58")
            throw InputError(path, i + 2, "dataset type " + trim(lines[i + 1]) +
                                              ": only dataset 58 (function at a nodal dof) is read");
        const int head = i + 2;  // records 1-5: ID lines, record 6: dofs, record 7: data format
        std::istringstream r7(lines[head + 6]);
        int ordinate_type = 0, count = 0, even = 0;
        double x0 = 0, dx = 0;
        if (!(r7 >> ordinate_type >> count >> even >> x0 >> dx))
            throw InputError(path, head + 7, "record 7: expected type, count, spacing, start, step");
        if (ordinate_type != 2 && ordinate_type != 4)
            throw InputError(path, head + 7, "ordinate type " + std::to_string(ordinate_type) +
                                                 ": only real data (2 single, 4 double) is read");
        if (even != 1 || !(dx >= 1e-6))
            throw InputError(path, head + 7, "only evenly sampled data with a step of at least 1 microsecond is read");
        if (dt > 0 && std::abs(dx / dt - 1) > 1e-9)
            throw InputError(path, head + 7, "sampling differs from the first channel's");
        dt = dx;
        const size_t width = ordinate_type == 2 ? 13 : 20;
        std::vector<double> values;
        size_t k = head + 11;  // records 8-11, then the data
        for (; k < lines.size() && trim(lines[k]) != "-1"; ++k)
            for (size_t c = 0; c < lines[k].size(); c += width) {
                const std::string cell = trim(lines[k].substr(c, width));
                if (cell.empty()) continue;
                char* end = nullptr;
                const double v = std::strtod(cell.c_str(), &end);
                if (*end != '\0' || !std::isfinite(v))
                    throw InputError(path, k + 1, "'" + cell + "' is not a finite number");
                values.push_back(v);
            }
        if (static_cast<int>(values.size()) != count)
            throw InputError(path, head + 7, "record 7 announces " + std::to_string(count) +
                                                 " values, the dataset holds " +
                                                 std::to_string(values.size()));
        if (!channels.empty() && values.size() != channels[0].size())
            throw InputError(path, head + 7, "channels differ in length");
        std::string name = trim(lines[head]);
        if (name.empty()) name = "channel" + std::to_string(channels.size() + 1);
        if (std::find(r.channels.begin(), r.channels.end(), name) != r.channels.end())
            throw InputError(path, head + 1, "channel '" + name + "' named twice: every channel needs a name of its own");
        r.channels.push_back(name);
        channels.push_back(values);
        i = k + 1;
    }
    if (channels.empty()) throw InputError(path, 0, "no dataset 58 in the file");
    if (channels[0].size() < 2) throw InputError(path, 0, "fewer than two samples");
    r.data.resize(channels.size(), channels[0].size());
    for (size_t c = 0; c < channels.size(); ++c)
        r.data.row(c) = Eigen::Map<const Eigen::RowVectorXd>(channels[c].data(), channels[c].size());
    r.fs_from_time_hz = 1 / dt;
    return r;
}

Records readRecords(const std::string& path) {
    const std::string ext = path.size() > 4 ? path.substr(path.size() - 4) : "";
    return ext == ".uff" || ext == ".unv" ? readRecordsUff58(path) : readRecordsCsv(path);
}

double findRecordsSampleRate(const Records& rec, double fs_option_hz, const std::string& path) {
    const double fs = fs_option_hz;
    if (rec.fs_from_time_hz > 0 && fs > 0 && std::abs(rec.fs_from_time_hz / fs - 1) > 1e-6)
        throw InputError(path, 0, "--fs " + std::to_string(fs) + " disagrees with time_s (" +
                                      std::to_string(rec.fs_from_time_hz) + " Hz)");
    if (fs > 0) return fs;
    if (rec.fs_from_time_hz > 0) return rec.fs_from_time_hz;
    throw InputError(path, 0, "give --fs HZ (the records have no time_s column)");
}

}  // namespace tb
