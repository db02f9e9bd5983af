#include "campaign/campaign_runner.h"

#include "common/units.h"
#include "io/input_error.h"
#include "output/run_outputs.h"
#include "scenario/scenario_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

namespace tb {

namespace {

// The first output peak that is not a finite number, empty if none.
std::string findNonFinitePeak(const nlohmann::json& summary) {
    for (const char* group : {"points", "strains", "studs"})
        for (const auto& [name, fields] : summary[group].items())
            for (const auto& [field, value] : fields.items())
                if (value.is_null() || (value.is_number() && !std::isfinite(value.get<double>())))
                    return name + " " + field;
    return "";
}

}  // namespace

std::string runCampaignCase(const CampaignPlan& plan, int index) {
    const CampaignCase& k = plan.cases[index];
    const PlannedBridge& b = plan.bridges[k.bridge];
    const PlannedTrain& t = plan.trains[k.train];
    Scenario s = b.scenario;
    s.solver = t.solver;
    s.run.placement.speed_m_s = kmhToMs(k.speed_kmh);
    s.run.irregularity = plan.irregularity[k.bridge][k.train];
    nlohmann::json record = {{"definition", k.definition}};
    try {
        const ModalBridge& modal = b.getModal(t.solver);
        const Results r = runScenario(s, s.solver, t.train, modal);
        nlohmann::json summary = summariseRun(r, calcBridgeHistories(r, modal, s.output), s.output);
        const std::string bad = findNonFinitePeak(summary);
        if (bad.empty()) {
            record["summary"] = std::move(summary);
            record["status"] = "ok";
        } else {
            record["status"] = "diverged";
            record["reason"] = "the peak of " + bad + " is not a finite number";
        }
    } catch (const ResultError& e) {  // a run that diverged, a modal solve that failed
        record["status"] = "diverged";
        record["reason"] = e.what();
    } catch (const InputError& e) {
        // Settings this one case cannot use: the same on every rerun.
        record["status"] = "failed";
        record["reason"] = e.what();
    } catch (const std::exception& e) {
        // A fault (memory, a bug): recorded, so that one case does not end a
        // campaign of thousands, but not stored, so that a rerun tries again.
        record["status"] = kUnstoredStatus;
        record["reason"] = e.what();
    }
    return record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

CaseLedger::CaseLedger(const CampaignPlan& plan, const CaseStore& store, ProgressCallback progress)
    : plan_(plan), store_(store), progress_(std::move(progress)), records_(plan.cases.size()) {
    for (int i = 0; i < static_cast<int>(plan.cases.size()); ++i) {
        std::optional<nlohmann::json> r = store.find(plan.cases[i]);
        if (r)
            records_[i] = std::move(*r);
        else
            missing_.push_back(i);
    }
    // Longest first; ties in case order, so that the order is the same on every run.
    std::stable_sort(missing_.begin(), missing_.end(), [&](int a, int b) {
        return plan.cases[a].simulated_s > plan.cases[b].simulated_s;
    });
    p_.total = plan.cases.size();
    p_.stored = p_.total - missing_.size();
    if (progress_) progress_(p_);  // what is left before the first case
}

int CaseLedger::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return next_ < missing_.size() && !fault_ ? missing_[next_++] : -1;
}

void CaseLedger::finish(int index, const std::string& record_text) {
    nlohmann::json record = nlohmann::json::parse(record_text);
    if (record["status"] != kUnstoredStatus) store_.store(plan_.cases[index], record_text);
    std::lock_guard<std::mutex> lock(mutex_);
    ++p_.done;
    if (record["status"] != "ok") ++p_.failed;
    records_[index] = std::move(record);
    p_.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (progress_) progress_(p_);
}

void CaseLedger::fault(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fault_) fault_ = e;
}

void CaseLedger::work() {
    try {
        for (int i; (i = take()) >= 0;) finish(i, runCampaignCase(plan_, i));
    } catch (...) {
        // A store that cannot be written ends the campaign once the running cases
        // end.
        fault(std::current_exception());
    }
}

WorkerThreads::WorkerThreads(CaseLedger& ledger, int count) {
    try {
        for (int k = 0; k < count; ++k) threads_.emplace_back([&ledger] { ledger.work(); });
    } catch (...) {
        ledger.fault(std::current_exception());  // the running threads end at their next case
    }
}

WorkerThreads::~WorkerThreads() {
    for (std::thread& t : threads_) t.join();
}

std::vector<nlohmann::json> CaseLedger::release() {
    if (fault_) std::rethrow_exception(fault_);
    return std::move(records_);
}

std::vector<nlohmann::json> runCampaign(const CampaignPlan& plan, const CaseStore& store, int threads,
                                        const ProgressCallback& progress) {
    CaseLedger ledger(plan, store, progress);
    {
        const WorkerThreads pool(ledger, threads - 1);
        ledger.work();
    }
    return ledger.release();
}

}  // namespace tb
