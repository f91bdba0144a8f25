// SPDX-License-Identifier: Apache-2.0
// What a campaign's operator decided besides the recorded trials: the trials skipped on purpose,
// kept in FOLDER/campaign-state.json beside campaign.json so that a resume (the Studio's wizard
// or `snapid collect --resume`) does not offer them again.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace snapid::cell {

/// FOLDER/campaign-state.json (format "snapid-campaign-state", version 1).
std::filesystem::path campaignStateFile(const std::filesystem::path& datasetFolder);

/// The skipped trial ids; empty when the folder has no state file. Throws snapid::DataError naming
/// the file and the field.
std::set<std::string> loadSkippedTrials(const std::filesystem::path& datasetFolder);

/// Writes the state file atomically.
void saveSkippedTrials(const std::filesystem::path& datasetFolder, const std::set<std::string>& skipped);

} // namespace snapid::cell
