#include "campaign/campaign_mpi.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <thread>

namespace tb {
namespace {

enum Tag { kRequest = 1, kResult = 2, kCase = 3, kFault = 4 };

std::string receiveText(int source, int tag, MPI_Status* status) {
    MPI_Status probe;
    MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);
    int size = 0;
    MPI_Get_count(&probe, MPI_CHAR, &size);
    std::string text(size, '\0');
    MPI_Recv(text.data(), size, MPI_CHAR, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, status);
    return text;
}

void sendText(const std::string& text, int destination, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD);
}

// Each rank keeps this many cases asked for ahead of the one it runs, so
// that it never waits for the first rank between cases.
constexpr int kCasesAhead = 2;

// The first rank: answers every ask (a request, or a record with which a
// rank asks for its next case) with a case, or -1 once none is left, and
// stores the records, while its own threads take cases from the same
// ledger. A rank is through when it has had kCasesAhead answers of -1 (its
// asks outnumber the cases it got by that many) or has reported a fault.
std::vector<nlohmann::json> dispatch(const MpiSession& mpi, const CampaignPlan& plan, const CaseStore& store,
                                     int threads, const ProgressCallback& progress) {
    CaseLedger ledger(plan, store, progress);
    {
        const WorkerThreads pool(ledger, threads);
        std::vector<int> ended(mpi.getSize(), 0);  // -1 answers sent, or kCasesAhead after a fault
        for (int through = 0; through < mpi.getSize() - 1;) {
            int waiting = 0;
            MPI_Status status;
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
            if (!waiting) {
                std::this_thread::sleep_for(std::chrono::microseconds(200));
                continue;
            }
            const int rank = status.MPI_SOURCE;
            const std::string text = receiveText(rank, status.MPI_TAG, &status);
            if (status.MPI_TAG == kFault) {  // that rank has stopped
                ledger.fault(std::make_exception_ptr(std::runtime_error("rank " + std::to_string(rank) + ": " + text)));
                if (ended[rank] < kCasesAhead) ++through;
                ended[rank] = kCasesAhead;
                continue;
            }
            if (ended[rank] >= kCasesAhead) continue;
            const int next = ledger.take();
            MPI_Send(&next, 1, MPI_INT, rank, kCase, MPI_COMM_WORLD);
            if (next < 0 && ++ended[rank] == kCasesAhead) ++through;
            if (status.MPI_TAG == kResult) {
                const size_t end = text.find('\n');  // "INDEX\nRECORD"
                try {
                    ledger.finish(std::stoi(text.substr(0, end)), text.substr(end + 1));
                } catch (...) {
                    ledger.fault(std::current_exception());
                }
            }
        }
    }  // the threads join here
    return ledger.release();
}

// Any other rank: asks for kCasesAhead cases, then runs them one by one,
// each record asking for one more, until the first rank has none left; a
// fault it cannot record is sent instead, and it stops.
void serve(const CampaignPlan& plan) {
    for (int k = 0; k < kCasesAhead; ++k) sendText("", 0, kRequest);
    std::deque<int> cases;
    for (int ended = 0; ended < kCasesAhead || !cases.empty();) {
        // Every answer already here, and one at least when no case is queued.
        for (int ready = 1; ended < kCasesAhead && (cases.empty() || ready);) {
            MPI_Iprobe(0, kCase, MPI_COMM_WORLD, &ready, MPI_STATUS_IGNORE);
            if (!ready && !cases.empty()) break;
            int next = -1;
            MPI_Recv(&next, 1, MPI_INT, 0, kCase, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (next < 0)
                ++ended;
            else
                cases.push_back(next);
        }
        if (cases.empty()) continue;
        const int i = cases.front();
        cases.pop_front();
        try {
            sendText(std::to_string(i) + "\n" + runCampaignCase(plan, i), 0, kResult);
        } catch (const std::exception& e) {
            sendText(e.what(), 0, kFault);
            return;
        } catch (...) {
            sendText("a fault that is no std::exception", 0, kFault);
            return;
        }
    }
}

}  // namespace

bool isStartedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

MpiSession::MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("MPI does not allow threads beside its calls");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int agreeOnStatus(int status) {
    int worst = 0;
    MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return worst;
}

int broadcastStatus(int status) {
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
}

std::vector<std::string> broadcastTexts(const std::vector<std::string>& texts) {
    int count = texts.size();
    MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<std::string> out(count);
    for (int k = 0; k < count; ++k) {
        unsigned long long size = k < static_cast<int>(texts.size()) ? texts[k].size() : 0;
        MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
        out[k] = k < static_cast<int>(texts.size()) ? texts[k] : std::string(size, '\0');
        // In pieces: MPI counts are ints.
        constexpr unsigned long long kPiece = 1ull << 30;
        for (unsigned long long at = 0; at < size; at += kPiece)
            MPI_Bcast(out[k].data() + at, static_cast<int>(std::min(kPiece, size - at)), MPI_CHAR, 0, MPI_COMM_WORLD);
    }
    return out;
}

std::vector<nlohmann::json> runCampaignOnRanks(const MpiSession& mpi, const CampaignPlan& plan, const CaseStore* store,
                                               int threads, const ProgressCallback& progress) {
    if (mpi.getRank() == 0) return dispatch(mpi, plan, *store, threads, progress);
    serve(plan);
    return {};
}

}  // namespace tb
