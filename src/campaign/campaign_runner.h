// Running a campaign's cases: each case alone (its record), and all that the
// store lacks on threads that share the plan read-only. A record is the
// case's definition, its status ("ok", "diverged", "failed") and either the
// run's summary (output/run_outputs.h) or the reason; a case that fails is
// recorded and the others go on. Records are exchanged as text and read
// back from it, so results do not depend on where or when a case ran.
#pragma once

#include "campaign/campaign_plan.h"
#include "campaign/case_store.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

namespace tb {

// One case's record, as text. A case that fails by a fault rather than by
// its inputs (memory, a bug) has this status: counted, not stored.
inline constexpr const char* kUnstoredStatus = "error";
std::string runCampaignCase(const CampaignPlan& plan, int index);

struct CampaignProgress {
    int total = 0, stored = 0;  // cases, and those found already stored
    int done = 0, failed = 0;   // finished in this run (failed: diverged or failed)
    double elapsed_s = 0;
};
using ProgressCallback = std::function<void(const CampaignProgress&)>;

// The cases the store lacks, handed out one at a time (to threads, or to
// MPI ranks: campaign/campaign_mpi.h), each record stored and kept as it
// comes back. Thread-safe.
class CaseLedger {
public:
    CaseLedger(const CampaignPlan& plan, const CaseStore& store, ProgressCallback progress);

    int take();  // the next case to run, -1 when none is left (or after a fault)
    void finish(int index, const std::string& record_text);
    void fault(std::exception_ptr e);  // no case is handed out after it
    // Runs cases on this thread until none is left.
    void work();
    // Every record in case order; rethrows a fault.
    std::vector<nlohmann::json> release();

private:
    const CampaignPlan& plan_;
    const CaseStore& store_;
    ProgressCallback progress_;
    std::mutex mutex_;
    std::vector<nlohmann::json> records_;
    std::vector<int> missing_;
    size_t next_ = 0;
    std::exception_ptr fault_;
    CampaignProgress p_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Threads that each run the ledger's cases, joined when it goes.
class WorkerThreads {
public:
    WorkerThreads(CaseLedger& ledger, int count);
    ~WorkerThreads();
    WorkerThreads(const WorkerThreads&) = delete;
    WorkerThreads& operator=(const WorkerThreads&) = delete;

private:
    std::vector<std::thread> threads_;
};

// Every record in case order; the cases the store lacks run on `threads`
// threads and are stored as each finishes.
std::vector<nlohmann::json> runCampaign(const CampaignPlan& plan, const CaseStore& store, int threads,
                                        const ProgressCallback& progress);

}  // namespace tb
