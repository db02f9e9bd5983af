// What `campaign` writes, from every case's record in campaign order (so a
// resumed campaign, any number of threads and any number of MPI ranks
// write the same bytes): DIR/cases.csv, one row per case (bridge, train,
// solver, speed, status, every point's peaks, the car bodies' and the
// floors' peaks, the reason of a case that failed); DIR/campaign.json, per
// bridge and output point the envelope of each peak (its value, train and
// speed), each train's dynamic factor against its static influence-line
// response (EN 1991-2 eq. 6.14), the checks against the limits with their
// margins, and the governing case. Field names are read by other tools:
// keep them. Wall times are left out: they differ from run to run.
#pragma once

#include "campaign/campaign_plan.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tb {

nlohmann::json summariseCampaign(const CampaignPlan& plan, const std::vector<nlohmann::json>& records);

// Both files whole or not at all.
void writeCampaignOutputs(const CampaignPlan& plan, const std::vector<nlohmann::json>& records,
                          const nlohmann::json& summary, const std::string& dir);

}  // namespace tb
