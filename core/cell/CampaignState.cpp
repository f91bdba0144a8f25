// SPDX-License-Identifier: Apache-2.0
#include "cell/CampaignState.h"

#include "method/AtomicFile.h"
#include "method/Dataset.h"
#include "method/JsonField.h"

#include <nlohmann/json.hpp>

namespace snapid::cell {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr const char* kStateFile = "campaign-state.json";
constexpr const char* kFormat = "snapid-campaign-state";
constexpr int kVersion = 1;
} // namespace

fs::path campaignStateFile(const fs::path& datasetFolder) { return datasetFolder / kStateFile; }

std::set<std::string> loadSkippedTrials(const fs::path& folder) {
    const fs::path file = campaignStateFile(folder);
    std::set<std::string> skipped;
    if (!fs::exists(file)) return skipped;
    const json document = snapid::readJsonFile(file, snapid::formatMessage("file.campaignState"));
    snapid::JsonField root(document, file.string());
    root.requireFormat(kFormat, kVersion);
    for (const snapid::JsonField& entry : root.member("skipped").elements()) {
        const std::string id = entry.text();
        if (!snapid::isValidTrialId(id)) entry.fail(snapid::formatMessage("json.expectedTrialIdGot", {id}));
        skipped.insert(id);
    }
    return skipped;
}

void saveSkippedTrials(const fs::path& folder, const std::set<std::string>& skipped) {
    const json document = {{"format", kFormat}, {"version", kVersion}, {"skipped", skipped}};
    snapid::writeFileAtomically(campaignStateFile(folder), document.dump(2) + "\n");
}

} // namespace snapid::cell
