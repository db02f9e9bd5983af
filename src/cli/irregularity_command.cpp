// trainbridge irregularity: a random track irregularity profile on its own,
// the one a scenario's [irregularity] table would draw, for other tools or to
// check against its spectrum (tools/plot/irregularity).
#include "cli/commands.h"

#include "cli/option_checks.h"
#include "common/units.h"
#include "io/atomic_file.h"
#include "scenario/scenario_track.h"
#include "track/irregularity_profile.h"
#include "track/profile_generator.h"
#include "track/track_spectrum.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

namespace tb::cli {
namespace {

std::string formatBand(double lo, double hi) {
    std::ostringstream b;
    b << lo << ":" << hi;
    return b.str();
}

struct Options {
    std::string spectrum, band = formatBand(kDefaultMinWavelength_m, kDefaultMaxWavelength_m),
                      output = "out/irregularity.csv", target_psd;
    double length_m = 2000, start_m = 0, spacing_m = 0;
    std::uint64_t seed = 1;
};

// "1:80" -> {1, 80}; exit code 2 with the option named otherwise.
std::pair<double, double> parseBand(const std::string& text) {
    double lo = 0, hi = 0;
    if (!parseRange(text, lo, hi)) {
        std::cerr << "error: --band-m '" << text << "': expected SHORTEST:LONGEST wavelengths in m, e.g. 1:80\n";
        throw CommandFailed{kExitBadInput};
    }
    if (!(lo > 0 && hi > lo)) {
        std::cerr << "error: --band-m " << text << ": expected 0 < shortest < longest wavelength\n";
        throw CommandFailed{kExitBadInput};
    }
    return {lo, hi};
}

void writeTargetPsd(std::ostream& f, TrackSpectrum spectrum, double min_wavelength_m, double max_wavelength_m) {
    f << "wavenumber_rad_m";
    for (const NamedValue<IrregularityKind>& k : kIrregularityKindNames)
        if (hasIrregularityKind(spectrum, k.value)) f << "," << k.name << "_psd_m2_per_rad_m";
    f << "\n" << std::setprecision(9);
    // Log-spaced over the band, 50 points a decade.
    const double lo = kTwoPi / max_wavelength_m, hi = kTwoPi / min_wavelength_m;
    const int n = static_cast<int>(std::ceil(50 * std::log10(hi / lo))) + 1;
    for (int i = 0; i < n; ++i) {
        const double omega = lo * std::pow(hi / lo, double(i) / (n - 1));
        f << omega;
        for (const NamedValue<IrregularityKind>& k : kIrregularityKindNames)
            if (hasIrregularityKind(spectrum, k.value)) f << "," << calcIrregularityPsd(spectrum, k.value, omega);
        f << "\n";
    }
}

void run(const Options& o) {
    const std::optional<TrackSpectrum> spectrum = findNamed(kTrackSpectrumNames, o.spectrum);
    if (!spectrum) {
        std::cerr << "error: --spectrum '" << o.spectrum << "': expected " << listNames(kTrackSpectrumNames) << "\n";
        throw CommandFailed{kExitBadInput};
    }
    const std::pair<double, double> band = parseBand(o.band);
    const double lo = band.first, hi = band.second;  // plain names: the writer lambda captures them
    ProfileRequest request;
    request.spectrum = *spectrum;
    request.min_wavelength_m = lo;
    request.max_wavelength_m = hi;
    request.start_x_m = o.start_m;
    request.length_m = o.length_m;
    request.seed = o.seed;
    if (o.spacing_m > 0) request.spacing_m = o.spacing_m;
    ProfileSamples samples;
    try {
        samples = makeRandomProfile(request);
    } catch (const UnusableSettings& e) {
        std::cerr << "error: " << e.what() << "\n";
        throw CommandFailed{kExitBadInput};
    }
    std::vector<OutputFile> files{
        {o.output, "the irregularity profile", [&](std::ostream& f) { writeProfileCsv(f, samples); }}};
    if (!o.target_psd.empty())
        files.push_back({o.target_psd, "the target spectrum",
                         [&](std::ostream& f) { writeTargetPsd(f, *spectrum, lo, hi); }});
    for (const OutputFile& f : files) makeParentDirectory(f.path);
    writeFilesAtomically(files);
    IrregularitySettings described;
    described.spectrum = *spectrum;
    described.min_wavelength_m = lo;
    described.max_wavelength_m = hi;
    described.seed = o.seed;
    std::cerr << "trainbridge irregularity: " << describeIrregularity(described) << "; " << samples.x_m.size()
              << " samples over " << samples.x_m.back() - samples.x_m.front() << " m\n";
    for (int c = 0; c < kRailChannelCount; ++c) {
        const std::vector<double>& v = samples.values_m[c];
        double sum2 = 0;
        for (double x : v) sum2 += x * x;
        std::cerr << "  " << kRailChannelColumns[c] << ": RMS " << 1e3 * std::sqrt(sum2 / v.size()) << " mm\n";
    }
    std::cerr << "  written to " << o.output << (o.target_psd.empty() ? "" : " and " + o.target_psd) << "\n";
}

}  // namespace

void addIrregularityCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("irregularity", "Generate a random track irregularity profile (CSV)");
    auto o = std::make_shared<Options>();
    cmd->add_option("--spectrum", o->spectrum, listNames(kTrackSpectrumNames, ""))->required();
    cmd->add_option("--band-m", o->band, "Wavelength band SHORTEST:LONGEST in m (default " + o->band + ", as a scenario's)");
    cmd->add_option("--length-m", o->length_m, "Length of track (default 2000)")->check(numberIn(0, 1e6, true));
    cmd->add_option("--start-m", o->start_m, "Distance of the first sample (default 0)")->check(numberIn(-1e6, 1e6));
    cmd->add_option("--spacing-m", o->spacing_m, "Sample spacing (default: the shortest wavelength / 20)")
        ->check(numberIn(0, 1e3, true));
    cmd->add_option("--seed", o->seed, "Random seed (default 1): the same seed, the same profile on every machine")
        ->check(integerIn(0, 9223372036854775807LL));
    cmd->add_option("-o,--output", o->output, "Profile CSV (default out/irregularity.csv)")->check(kNonEmptyPath);
    cmd->add_option("--target-psd", o->target_psd, "Also write the spectrum's target PSDs over the band to this CSV")
        ->check(kNonEmptyPath);
    cmd->callback([o] { run(*o); });
}

}  // namespace tb::cli
