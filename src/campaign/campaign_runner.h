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

#include <functional>
#include <string>
#include <vector>

namespace tb {

// One case's record, as text.
std::string runCampaignCase(const CampaignPlan& plan, int index);

struct CampaignProgress {
    int total = 0, stored = 0;  // cases, and those found already stored
    int done = 0, failed = 0;   // finished in this run (failed: diverged or failed)
    double elapsed_s = 0;
};
using ProgressCallback = std::function<void(const CampaignProgress&)>;

// Every record in case order; the cases the store lacks run on `threads`
// threads and are stored as each finishes.
std::vector<nlohmann::json> runCampaign(const CampaignPlan& plan, const CaseStore& store, int threads,
                                        const ProgressCallback& progress);

// The indices of the cases the store lacks, and the records it has.
std::vector<int> findMissingCases(const CampaignPlan& plan, const CaseStore& store,
                                  std::vector<nlohmann::json>& records);

}  // namespace tb
