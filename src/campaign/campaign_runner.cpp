#include "campaign/campaign_runner.h"

#include "common/units.h"
#include "io/input_error.h"
#include "output/run_outputs.h"
#include "scenario/scenario_run.h"

#include <chrono>
#include <mutex>
#include <thread>

namespace tb {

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
        const Results r = runScenario(s, s.solver, t.train, b.modal);
        record["summary"] = summariseRun(r, calcBridgeHistories(r, b.modal, s.output), s.output);
        record["status"] = "ok";
    } catch (const SimulationDiverged& e) {
        record["status"] = "diverged";
        record["reason"] = e.what();
    } catch (const std::exception& e) {
        // Bad settings for this one case, or a fault: recorded with its
        // reason, so that one case does not end a campaign of thousands.
        record["status"] = "failed";
        record["reason"] = e.what();
    }
    return record.dump() + "\n";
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
    p_.total = plan.cases.size();
    p_.stored = p_.total - missing_.size();
}

int CaseLedger::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return next_ < missing_.size() && !fault_ ? missing_[next_++] : -1;
}

void CaseLedger::finish(int index, const std::string& record_text) {
    store_.store(plan_.cases[index], record_text);
    nlohmann::json record = nlohmann::json::parse(record_text);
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

void CaseLedger::work(const CampaignPlan& plan) {
    try {
        for (int i; (i = take()) >= 0;) finish(i, runCampaignCase(plan, i));
    } catch (...) {
        // A store that cannot be written ends the campaign once the running cases
        // end.
        fault(std::current_exception());
    }
}

std::vector<nlohmann::json> CaseLedger::release() {
    if (fault_) std::rethrow_exception(fault_);
    return std::move(records_);
}

std::vector<nlohmann::json> runCampaign(const CampaignPlan& plan, const CaseStore& store, int threads,
                                        const ProgressCallback& progress) {
    CaseLedger ledger(plan, store, progress);
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k) pool.emplace_back([&] { ledger.work(plan); });
    ledger.work(plan);
    for (std::thread& t : pool) t.join();
    return ledger.release();
}

}  // namespace tb
