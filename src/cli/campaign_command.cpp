#include "cli/commands.h"

#include "campaign/campaign_runner.h"
#ifdef TRAINBRIDGE_MPI
#include "campaign/campaign_mpi.h"
#endif
#include "cli/command_line.h"
#include "cli/option_checks.h"
#include "io/output_set.h"
#include "output/campaign_outputs.h"

#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

namespace tb::cli {
namespace {

struct Options {
    std::string file, output_dir = "out/campaign";
    int threads = 0;  // 0: every core
};

// Cases allocate and free their histories one after another (a moving-load
// case: 7 MB in 10 ms). glibc would map each large block afresh and fault in
// its pages, which threads of one process do one at a time; kept in the
// heap, the pages are reused from case to case.
void keepLargeBlocksInTheHeap() {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

void printProgress(const CampaignProgress& p) {
    const int left = p.total - p.stored - p.done;
    const double rate = p.elapsed_s > 0 ? p.done / p.elapsed_s : 0;
    const double eta = rate > 0 ? left / rate : 0;
    // On a terminal one line rewritten; in a log a line per tenth of the cases.
    const bool terminal = ::isatty(STDERR_FILENO);
    const int run = p.total - p.stored, tenth = std::max(1, run / 10);
    if (!terminal && p.done % tenth != 0 && left > 0) return;
    std::fprintf(stderr,
                 "%s  cases: %d of %d done (%d stored before), %d failed, %.3g "
                 "per s, %.0f s left%s",
                 terminal ? "\r" : "", p.stored + p.done, p.total, p.stored, p.failed, rate, eta,
                 terminal ? "   " : "\n");
}

// After the last case: how fast they ran (what tools/bench/campaign reads).
void printRate(const CampaignProgress& last) {
    if (last.done == 0)
        std::fprintf(stderr, "  every case was stored already (%d stored before)\n", last.stored);
    else
        std::fprintf(stderr, "\n  ran %d cases in %.3f s: %.4g cases per s\n", last.done, last.elapsed_s,
                     last.done / last.elapsed_s);
}

void printHeader(const Campaign& c) {
    std::cerr << "trainbridge campaign: " << c.file << " (" << c.name << ")\n  " << c.bridges.size() << " bridge(s) x "
              << c.trains.size() << " train(s) x " << c.speeds_kmh.size() << " speeds from " << c.speeds_kmh.front()
              << " to " << c.speeds_kmh.back() << " km/h = " << c.getCaseCount() << " cases\n";
}

void printBridges(const CampaignPlan& plan) {
    for (size_t b = 0; b < plan.bridges.size(); ++b) {
        const ModalBridge& m = plan.bridges[b].modal;
        std::fprintf(stderr, "  %s: %d modes, %.4g to %.4g Hz, damping %.4g%%%s\n",
                     plan.campaign.bridges[b].name.c_str(), m.getModeCount(), m.frequency_hz[0],
                     m.frequency_hz[m.getModeCount() - 1], 100 * m.damping_ratio[0],
                     plan.campaign.en1991_damping ? " (EN 1991-2 Table 6.6, eq. 6.13)" : "");
    }
}

void writeAndReport(const CampaignPlan& plan, const std::vector<nlohmann::json>& records, const std::string& dir) {
    const nlohmann::json summary = summariseCampaign(plan, records);
    OutputSet out(dir);
    writeCampaignOutputs(plan, records, summary, out.getDir());
    out.commit();
    const nlohmann::json& n = summary["cases"];
    std::cerr << "  " << n["ok"] << " cases ok, " << n["diverged"] << " diverged, " << n["failed"]
              << " failed; results in " << dir << "/campaign.json and cases.csv\n";
    for (const nlohmann::json& b : summary["bridges"]) {
        const nlohmann::json& g = b["governing"];
        if (g.is_null()) {
            std::cerr << "  " << b["name"].get<std::string>() << ": no case ran\n";
            continue;
        }
        std::fprintf(stderr,
                     "  %s: %s; governing: %s at %s, %s at %g km/h: %.4g against "
                     "%.4g (%.0f%%)\n",
                     b["name"].get<std::string>().c_str(),
                     b["unfinished_cases"].get<int>() > 0 ? "INCOMPLETE (cases did not finish)"
                     : b["passes"].get<bool>()            ? "passes"
                                                          : "FAILS",
                     g["check"].get<std::string>().c_str(), g["point"].get<std::string>().c_str(),
                     g["train"].get<std::string>().c_str(), g["speed_kmh"].get<double>(), g["value"].get<double>(),
                     g["limit"].get<double>(), 100 * g["utilisation"].get<double>());
    }
}

#ifdef TRAINBRIDGE_MPI
// A step that every rank must pass, or every rank ends: the worst exit code
// over the ranks (0: all passed). The first rank says why; another rank
// says so only when the first passed (a file one node lacks).
template <class Step>
int runAgreedStep(const MpiSession& mpi, const Step& step) {
    int status = 0;
    std::string why;
    try {
        step();
    } catch (...) {
        const Outcome o = classifyCurrentException();
        status = o.exit_code, why = o.message;
    }
    const int agreed = agreeOnStatus(status);
    const int first = broadcastStatus(status);
    if (!why.empty() && mpi.getRank() == 0) std::cerr << why << "\n";
    if (!why.empty() && mpi.getRank() > 0 && first == 0) std::cerr << "rank " << mpi.getRank() << ": " << why << "\n";
    return agreed;
}

// The same over MPI ranks: the first loads the bridges, dispatches, stores
// and writes; a step that fails on any rank ends every rank.
void runCampaignOnMpiRanks(const Options& o) {
    const MpiSession mpi;
    const bool first = mpi.getRank() == 0;
    keepLargeBlocksInTheHeap();
    Campaign c;
    if (const int s = runAgreedStep(mpi, [&] { c = readCampaign(o.file); })) throw CommandFailed{s};
    std::vector<std::string> texts;
    std::optional<CaseStore> store;
    const int loaded = runAgreedStep(mpi, [&] {
        if (!first) return;
        printHeader(c);
        std::cerr << "  " << mpi.getSize() << " MPI ranks\n";
        nlohmann::json fmax = nlohmann::json::array();
        for (size_t b = 0; b < c.bridges.size(); ++b) {
            double f = 0;
            texts.push_back(loadCampaignBridgeText(c, b, &f));
            fmax.push_back(f);
        }
        texts.push_back(fmax.dump());
        store.emplace(o.output_dir);
    });
    if (loaded) throw CommandFailed{loaded};
    texts = broadcastTexts(texts);
    const std::vector<double> fmax = nlohmann::json::parse(texts.back()).get<std::vector<double>>();
    texts.pop_back();
    std::optional<CampaignPlan> plan;
    if (const int s = runAgreedStep(mpi, [&] { plan.emplace(planCampaign(c, texts, fmax)); })) throw CommandFailed{s};
    if (first) printBridges(*plan);
    CampaignProgress last;
    const std::vector<nlohmann::json> records =
        runCampaignOnRanks(mpi, *plan, first ? &*store : nullptr, std::max(1, o.threads),
                           [&last](const CampaignProgress& p) { printProgress(last = p); });
    if (!first) return;
    printRate(last);
    writeAndReport(*plan, records, o.output_dir);
}
#endif

void runCampaignCommand(const Options& o) {
#ifdef TRAINBRIDGE_MPI
    if (isStartedByMpi()) return runCampaignOnMpiRanks(o);
#endif
    const Campaign c = readCampaign(o.file);
    printHeader(c);
    const CampaignPlan plan = prepareCampaign(c);
    writeAndReport(plan, runCampaignCases(plan, o.output_dir, o.threads), o.output_dir);
}

}  // namespace

CampaignPlan prepareCampaign(const Campaign& c) {
    std::vector<std::string> texts;
    std::vector<double> fmax;
    for (size_t b = 0; b < c.bridges.size(); ++b) {
        double f = 0;
        texts.push_back(loadCampaignBridgeText(c, b, &f));
        fmax.push_back(f);
    }
    CampaignPlan plan = planCampaign(c, texts, fmax);
    printBridges(plan);
    return plan;
}

std::vector<nlohmann::json> runCampaignCases(const CampaignPlan& plan, const std::string& dir, int threads) {
    if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
    keepLargeBlocksInTheHeap();
    const CaseStore store(dir);
    CampaignProgress last;
    std::vector<nlohmann::json> records =
        runCampaign(plan, store, threads, [&last](const CampaignProgress& p) { printProgress(last = p); });
    printRate(last);
    return records;
}

void addCampaignCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("campaign",
                                       "Run a design-check campaign: bridges x trains x speeds (EN "
                                       "1991-2 HSLM), envelopes and limits");
    auto o = std::make_shared<Options>();
    cmd->add_option("campaign", o->file, "Campaign file (TOML), e.g. bridge/sesia/campaign-hslm.toml")->required();
    cmd->add_option("-o,--output", o->output_dir,
                    "Output directory (default out/campaign); finished cases are "
                    "kept in DIR/cases and reused when the campaign runs again")
        ->check(kNonEmptyPath);
    cmd->add_option("-j,--jobs", o->threads, "Cases run at once (default: every core; under mpirun, one per rank)")
        ->check(CLI::Range(1, kMaxJobs));
    cmd->callback([o] { runCampaignCommand(*o); });
}

}  // namespace tb::cli
