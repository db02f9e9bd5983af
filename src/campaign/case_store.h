// Finished cases, one file each, DIR/cases/KEY.json, written atomically as
// each finishes: a campaign stopped at any moment (SIGKILL included) keeps
// every case it finished and nothing half-written, and a case whose inputs
// changed has a new key, so its old record is not read.
#pragma once

#include "campaign/campaign_plan.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace tb {

class CaseStore {
public:
    explicit CaseStore(std::string dir);  // creates DIR/cases; InputError when it cannot

    // The stored record of the case: present, whole and of the same definition.
    std::optional<nlohmann::json> find(const CampaignCase& c) const;
    // Stores the record's text (as it will be read back).
    void store(const CampaignCase& c, const std::string& record_text) const;

private:
    std::string getPath(const CampaignCase& c) const { return dir_ + "/" + c.key + ".json"; }
    std::string dir_;
};

}  // namespace tb
