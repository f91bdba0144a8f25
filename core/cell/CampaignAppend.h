// SPDX-License-Identifier: Apache-2.0
// Continuing a campaign's dataset with more offsets (e.g. the "Suggest more" plan): the stored
// plan gains the new plan's trials, their ids continuing after its own, so a resume runs them and
// nothing recorded changes.
#pragma once

#include "cell/Campaign.h"

#include <filesystem>
#include <string>

namespace snapid::cell {

/// `stored` followed by the trials of `more` (in their order, with their seeds), renamed
/// t<N+1>, t<N+2>, ... after the stored plan's N trials (skipping an id the stored plan has).
/// Throws snapid::DataError naming `where` when the procedure or the part differ.
CampaignPlan appendedCampaignPlan(const CampaignPlan& stored, const CampaignPlan& more, const std::string& where);

/// The campaign stored in FOLDER (its campaign.json), to append to. Throws snapid::DataError
/// (catalogue "campaign.noPlanToAppend") when the folder holds none, e.g. a dataset that
/// `snapid simulate` wrote without a campaign or one imported; or the file's own error.
CampaignPlan loadCampaignToAppend(const std::filesystem::path& folder);

/// Replaces FOLDER/campaign.json (atomically) by the stored plan with `more` appended; returns the
/// extended plan, which runCampaign() or GuidedCampaign then resumes. Throws snapid::DataError when
/// the folder holds no campaign.json or the plans cannot be joined.
CampaignPlan appendToCampaign(const std::filesystem::path& folder, const CampaignPlan& more);

} // namespace snapid::cell
