#include "track/irregularity_profile.h"

#include "common/units.h"
#include "io/csv_line.h"
#include "io/input_error.h"
#include "io/input_file.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace tb {
namespace {

// The natural cubic spline's second derivatives (zero at both ends): the
// tridiagonal system of continuous slopes, by the Thomas algorithm.
std::vector<double> calcSplineCurvatures(const std::vector<double>& x, const std::vector<double>& y) {
    const size_t n = x.size();
    std::vector<double> m(n, 0.0), diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
    for (size_t i = 1; i + 1 < n; ++i) {
        const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        const double lower = h0;
        diag[i] = 2 * (h0 + h1);
        upper[i] = h1;
        rhs[i] = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        // Eliminate the lower diagonal against the previous row.
        const double f = lower / diag[i - 1];
        diag[i] -= f * upper[i - 1];
        rhs[i] -= f * rhs[i - 1];
    }
    for (size_t i = n - 2; i >= 1; --i) m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
    return m;
}

}  // namespace

IrregularityProfile::IrregularityProfile(ProfileSamples samples) : samples_(std::move(samples)) {
    const std::vector<double>& x = samples_.x_m;
    if (x.size() < static_cast<size_t>(kMinSamples))
        throw std::invalid_argument("irregularity profile: " + std::to_string(x.size()) + " samples, expected " +
                                    std::to_string(kMinSamples) + " or more");
    for (size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
            throw std::invalid_argument("irregularity profile: distance " + std::to_string(i + 1) +
                                        " is not finite or does not increase");
    }
    for (int c = 0; c < kRailChannelCount; ++c) {
        const std::vector<double>& y = samples_.values_m[c];
        if (y.size() != x.size())
            throw std::invalid_argument(std::string("irregularity profile: ") + kRailChannelColumns[c] + " has " +
                                        std::to_string(y.size()) + " values for " + std::to_string(x.size()) +
                                        " distances");
        if (!std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); }))
            throw std::invalid_argument(std::string("irregularity profile: ") + kRailChannelColumns[c] +
                                        " has a value that is not finite");
        second_derivative_[c] = calcSplineCurvatures(x, y);
    }
}

int IrregularityProfile::findInterval(double x_m) const {
    const std::vector<double>& x = samples_.x_m;
    const auto it = std::upper_bound(x.begin(), x.end(), x_m);
    return std::clamp(static_cast<int>(it - x.begin()) - 1, 0, static_cast<int>(x.size()) - 2);
}

IrregularityProfile::Value IrregularityProfile::evaluate(int c, int i, double x_m) const {
    const std::vector<double>& x = samples_.x_m;
    const std::vector<double>& y = samples_.values_m[c];
    const std::vector<double>& m = second_derivative_[c];
    const double h = x[i + 1] - x[i];
    const double xc = std::clamp(x_m, getStart_m(), getEnd_m());
    const double a = (x[i + 1] - xc) / h, b = (xc - x[i]) / h;  // a + b = 1
    Value v;
    v.r_m = a * y[i] + b * y[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6;
    v.slope = (y[i + 1] - y[i]) / h + ((1 - 3 * a * a) * m[i] + (3 * b * b - 1) * m[i + 1]) * h / 6;
    v.curvature_1_m = a * m[i] + b * m[i + 1];
    if (xc != x_m) v.slope = v.curvature_1_m = 0;  // beyond the ends: constant
    return v;
}

IrregularityProfile::Value IrregularityProfile::calc(RailChannel channel, double x_m) const {
    return evaluate(static_cast<int>(channel), findInterval(x_m), x_m);
}

IrregularityProfile::RailValue IrregularityProfile::calcRail(bool left_rail, double x_m) const {
    const int i = findInterval(x_m);
    const RailChannel z = left_rail ? RailChannel::LeftVertical : RailChannel::RightVertical;
    const RailChannel y = left_rail ? RailChannel::LeftLateral : RailChannel::RightLateral;
    return {evaluate(static_cast<int>(z), i, x_m), evaluate(static_cast<int>(y), i, x_m)};
}

void fadeInProfile(ProfileSamples& p, double from_m, double length_m) {
    for (size_t i = 0; i < p.x_m.size(); ++i) {
        const double u = std::clamp((p.x_m[i] - from_m) / length_m, 0.0, 1.0);
        const double w = 0.5 * (1 - std::cos(kPi * u));
        for (std::vector<double>& channel : p.values_m) channel[i] *= w;
    }
}

ProfileSamples readProfileCsv(const std::string& path) {
    std::istringstream in(readInputText(path, "the irregularity profile"));
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line[0] != '#' && line.find_first_not_of(" \t\r") != std::string::npos) break;
    }
    const std::vector<std::string> header = splitCsvLine(line);
    if (header.empty() || header[0] != "x_m")
        throw InputError(path, line_no, "expected a header row starting with x_m");
    std::vector<int> channel_of_column(header.size(), -1);
    std::array<bool, kRailChannelCount> present{};
    for (size_t c = 1; c < header.size(); ++c) {
        const auto it = std::find(kRailChannelColumns.begin(), kRailChannelColumns.end(), header[c]);
        if (it == kRailChannelColumns.end()) {
            std::string names;
            for (const char* n : kRailChannelColumns) names += std::string(names.empty() ? "" : ", ") + n;
            throw InputError(path, line_no, "column " + std::to_string(c + 1) + " '" + header[c] +
                                                "' is not a profile column (expected " + names + ")");
        }
        const int channel = it - kRailChannelColumns.begin();
        if (present[channel]) throw InputError(path, line_no, "column '" + header[c] + "' appears twice");
        present[channel] = true;
        channel_of_column[c] = channel;
    }
    if (header.size() < 2) throw InputError(path, line_no, "no profile column after x_m");

    ProfileSamples s;
    std::vector<int> lines;
    for (std::string text; std::getline(in, text);) {
        ++line_no;
        if (text.empty() || text[0] == '#' || text.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::vector<std::string> cells = splitCsvLine(text);
        if (cells.size() != header.size())
            throw InputError(path, line_no, std::to_string(cells.size()) + " cells, the header has " +
                                                std::to_string(header.size()));
        for (size_t c = 0; c < cells.size(); ++c) {
            double v;
            if (cells[c].empty())
                throw InputError(path, line_no, "column '" + header[c] + "' is empty (a gap in the profile)");
            if (!parseCsvNumber(cells[c], &v) || !std::isfinite(v))
                throw InputError(path, line_no, "column '" + header[c] + "': '" + cells[c] +
                                                    "' is not a finite number");
            if (c == 0) {
                if (!s.x_m.empty() && !(v > s.x_m.back()))
                    throw InputError(path, line_no, "x_m = " + cells[c] + " does not increase (the row before: " +
                                                        std::to_string(s.x_m.back()) + ")");
                s.x_m.push_back(v);
            } else {
                s.values_m[channel_of_column[c]].push_back(v);
            }
        }
        lines.push_back(line_no);
    }
    const size_t n = s.x_m.size();
    if (n < static_cast<size_t>(IrregularityProfile::kMinSamples))
        throw InputError(path, line_no, std::to_string(n) + " rows, expected " +
                                            std::to_string(IrregularityProfile::kMinSamples) + " or more");
    std::vector<double> steps(n - 1);
    for (size_t i = 1; i < n; ++i) steps[i - 1] = s.x_m[i] - s.x_m[i - 1];
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (size_t i = 0; i < steps.size(); ++i)
        if (steps[i] > kMaxGapRatio * median)
            throw InputError(path, lines[i + 1], "a gap in the profile: x_m jumps by " + std::to_string(steps[i]) +
                                                     " m, more than " + std::to_string(int(kMaxGapRatio)) +
                                                     " times the median spacing " + std::to_string(median) + " m");
    for (int c = 0; c < kRailChannelCount; ++c)
        if (!present[c]) s.values_m[c].assign(n, 0.0);
    return s;
}

void writeProfileCsv(std::ostream& out, const ProfileSamples& s) {
    out << "x_m";
    for (const char* c : kRailChannelColumns) out << ',' << c;
    out << '\n' << std::setprecision(10);
    for (size_t i = 0; i < s.x_m.size(); ++i) {
        out << s.x_m[i];
        for (int c = 0; c < kRailChannelCount; ++c) out << ',' << s.values_m[c][i];
        out << '\n';
    }
}

}  // namespace tb
