#include "campaign/campaign_runner.h"

#include "common/units.h"
#include "io/input_error.h"
#include "output/run_outputs.h"
#include "scenario/scenario_run.h"

#include <atomic>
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

std::vector<int> findMissingCases(const CampaignPlan& plan, const CaseStore& store,
                                  std::vector<nlohmann::json>& records) {
    records.assign(plan.cases.size(), nlohmann::json());
    std::vector<int> missing;
    for (int i = 0; i < static_cast<int>(plan.cases.size()); ++i) {
        std::optional<nlohmann::json> r = store.find(plan.cases[i]);
        if (r)
            records[i] = std::move(*r);
        else
            missing.push_back(i);
    }
    return missing;
}

std::vector<nlohmann::json> runCampaign(const CampaignPlan& plan, const CaseStore& store, int threads,
                                        const ProgressCallback& progress) {
    std::vector<nlohmann::json> records;
    const std::vector<int> missing = findMissingCases(plan, store, records);
    const auto start = std::chrono::steady_clock::now();
    CampaignProgress p;
    p.total = plan.cases.size();
    p.stored = p.total - missing.size();
    std::mutex mutex;  // guards records, p and the progress callback
    std::atomic<size_t> next{0};
    std::exception_ptr fault;  // a store that cannot be written ends the campaign, after the running cases
    auto work = [&] {
        for (size_t n; (n = next++) < missing.size();) try {
            const int i = missing[n];
            const std::string text = runCampaignCase(plan, i);
            store.store(plan.cases[i], text);
            nlohmann::json record = nlohmann::json::parse(text);
            std::lock_guard<std::mutex> lock(mutex);
            ++p.done;
            if (record["status"] != "ok") ++p.failed;
            records[i] = std::move(record);
            p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (progress) progress(p);
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!fault) fault = std::current_exception();
            next = missing.size();
        }
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (fault) std::rethrow_exception(fault);
    return records;
}

}  // namespace tb
