// SPDX-License-Identifier: Apache-2.0
#include "cell/CampaignAppend.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/MessageCatalogue.h"

#include <cstdio>
#include <set>

namespace snapid::cell {

namespace fs = std::filesystem;

CampaignPlan appendedCampaignPlan(const CampaignPlan& stored, const CampaignPlan& more, const std::string& where) {
    const nlohmann::json storedJson = campaignPlanJson(stored);
    const nlohmann::json moreJson = campaignPlanJson(more);
    // One procedure and one part per dataset: trials recorded otherwise would not train together.
    for (const char* field : {"procedure", "part"})
        if (storedJson.value(field, nlohmann::json()) != moreJson.value(field, nlohmann::json()))
            throw snapid::DataError(where + ": " + field + ": the new plan's differs from the campaign's (append with the same " + field + ")");
    CampaignPlan joined = stored;
    joined.planDescription = stored.planDescription + " + " + more.planDescription;
    joined.patternCount = stored.patternCount + more.patternCount;
    std::set<std::string> ids;
    for (const PlannedTrial& t : stored.trials) ids.insert(t.id);
    std::size_t number = stored.trials.size();
    for (PlannedTrial trial : more.trials) {
        char id[32];
        do std::snprintf(id, sizeof id, "t%04zu", ++number);
        while (ids.count(id));
        trial.id = id;
        ids.insert(trial.id);
        joined.trials.push_back(std::move(trial));
    }
    return joined;
}

CampaignPlan loadCampaignToAppend(const fs::path& folder) {
    if (!fs::exists(campaignPlanFile(folder)))
        throw snapid::DataError(snapid::formatMessage("campaign.noPlanToAppend", {folder.string()}));
    return loadCampaignPlan(folder);
}

CampaignPlan appendToCampaign(const fs::path& folder, const CampaignPlan& more) {
    const fs::path file = campaignPlanFile(folder);
    const CampaignPlan joined = appendedCampaignPlan(loadCampaignToAppend(folder), more, file.string());
    snapid::writeFileAtomically(file, campaignPlanJson(joined).dump(2) + "\n");
    return joined;
}

} // namespace snapid::cell
