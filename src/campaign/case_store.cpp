#include "campaign/case_store.h"

#include "io/atomic_file.h"

#include <fstream>

namespace tb {

CaseStore::CaseStore(std::string dir) : dir_(std::move(dir) + "/cases") { makeOutputDirectory(dir_); }

std::optional<nlohmann::json> CaseStore::find(const CampaignCase& c) const {
    std::ifstream in(getPath(c));
    if (!in) return std::nullopt;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    // A record of another definition under the same key (a hash collision)
    // or of any damage is recomputed, never trusted.
    if (j.is_discarded() || !j.is_object() || j.value("definition", nlohmann::json()) != c.definition ||
        !j.contains("status"))
        return std::nullopt;
    return j;
}

void CaseStore::store(const CampaignCase& c, const std::string& record_text) const {
    writeFileAtomically(getPath(c), "the case's record", [&](std::ostream& out) { out << record_text; });
}

}  // namespace tb
