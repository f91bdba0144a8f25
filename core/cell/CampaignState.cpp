// SPDX-License-Identifier: Apache-2.0
#include "cell/CampaignState.h"

#include "method/AtomicFile.h"
#include "method/Dataset.h"
#include "method/JsonFields.h"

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
    const json document = snapid::readJsonFile(file, "the campaign state");
    snapid::JsonFields root(document, file.string());
    root.requireFormat(kFormat, kVersion);
    const json& list = root.value("skipped");
    if (!list.is_array()) root.fail("skipped", "expected an array of trial ids");
    for (size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_string() || !snapid::isValidTrialId(list[i].get<std::string>()))
            root.fail("skipped", "entry " + std::to_string(i) + " is not a trial id");
        skipped.insert(list[i].get<std::string>());
    }
    return skipped;
}

void saveSkippedTrials(const fs::path& folder, const std::set<std::string>& skipped) {
    const json document = {{"format", kFormat}, {"version", kVersion}, {"skipped", skipped}};
    snapid::writeFileAtomically(campaignStateFile(folder), document.dump(2) + "\n");
}

} // namespace snapid::cell
