// SPDX-License-Identifier: Apache-2.0
// A data-collection campaign: its plan (offsets, repeats, order, seeds, procedure), stored as
// campaign.json in the dataset folder, and the runner that writes the dataset trial by trial and
// resumes an interrupted campaign with no trial lost or duplicated.
#pragma once

#include "cell/CellTrial.h"
#include "cell/PaperCampaigns.h"
#include "cell/PartDescription.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace snapid::cell {

/// What the user asks for; makeCampaignPlan() turns it into the list of trials.
struct CampaignSettings {
    std::string name = "virtual campaign";
    std::string planDescription = "grid";  ///< how the patterns were made, for campaign.json
    std::vector<PoseOffset> patterns;      ///< the offset plan (OffsetPlan.h)
    int repeats = 1;                       ///< every pattern this many times
    int totalTrials = 0;                   ///< > 0: instead of repeats, this many trials: every
                                           ///< pattern floor(total / n) times, the rest drawn by seed
    bool shuffle = true;                   ///< run the trials in a seeded random order
    std::uint64_t seed = 1;                ///< order, extra repeats and every trial's own seed
    TrialProcedureSettings procedure;      ///< probing on/off, force limit, motions
};

/// The whole campaign, fixed before the first trial: trials in execution order, each with its id
/// (t0001, t0002, ... in that order), offset and seed.
struct CampaignPlan {
    std::string name;
    std::string planDescription;
    std::uint64_t seed = 1;
    int patternCount = 0;
    TrialProcedureSettings procedure;
    nlohmann::json part = nlohmann::json::object(); ///< the part description (partDescriptionJson)
    std::vector<PlannedTrial> trials;
};

/// Throws std::invalid_argument for an empty plan, repeats < 1 or totalTrials < 0.
CampaignPlan makeCampaignPlan(const CampaignSettings& settings, const PartDescription& part);

/// campaign.json (format "snapid-campaign", version 1).
nlohmann::json campaignPlanJson(const CampaignPlan& plan);
/// Throws snapid::DataError naming `where` and the field.
CampaignPlan campaignPlanFromJson(const nlohmann::json& document, const std::string& where);

/// The plan file of a dataset folder: FOLDER/campaign.json.
std::filesystem::path campaignPlanFile(const std::filesystem::path& datasetFolder);
/// Reads FOLDER/campaign.json; throws snapid::DataError naming the file.
CampaignPlan loadCampaignPlan(const std::filesystem::path& datasetFolder);
/// Puts `plan` in FOLDER/campaign.json before the first trial (so any resume knows every trial's
/// id, offset and seed), or checks that the folder already holds this plan. Throws
/// snapid::DataError when the folder holds another campaign, a dataset that is not a campaign, or
/// anything a new dataset may not start in.
void placeCampaignPlan(const std::filesystem::path& datasetFolder, const CampaignPlan& plan);

struct CampaignProgress {
    int done = 0;            ///< trials in the dataset (including those found when resuming)
    int total = 0;
    int resumed = 0;         ///< trials that were already in the dataset at the start
    double elapsed_s = 0.0;  ///< wall-clock time of this run
    std::optional<double> eta_s; ///< remaining time, from this run's pace (after its first trial)
    std::string lastTrialId;
};

/// The callbacks run on the runner's writer thread (once at the start: on the calling thread),
/// one at a time.
struct CampaignControl {
    std::function<void(const CampaignProgress&)> onProgress; ///< after each committed trial (and once at the start)
    std::function<void(const RecordedTrial&)> onTrial;       ///< each trial once it is committed
    /// Checked between trials and between the motions of a trial; a cancelled trial is not
    /// written. To stop a paced cell at once, also call RobotArm::stop().
    const std::atomic<bool>* cancel = nullptr;
};

struct CampaignResult {
    int total = 0;
    int written = 0;   ///< trials written by this run
    int resumed = 0;   ///< trials found in the dataset already
    bool cancelled = false;
    double seconds = 0.0;
};

/// Runs `plan` into the dataset folder `folder`. A new folder gets campaign.json (atomic) and
/// dataset.json first; then each trial is appended atomically (snapid::DatasetAppender). A folder
/// The next trial is simulated while the previous one is committed (at most two in flight). A folder
/// that already holds this plan is resumed: the trials listed in its dataset.json are kept and
/// the others run, in plan order. Every trial's data follows from its own seed, so the result is
/// the same as an uninterrupted run. Throws snapid::DataError when the folder holds another plan
/// or a trial the plan does not have.
CampaignResult runCampaign(const CellDevices& devices, const std::filesystem::path& folder,
                           const CampaignPlan& plan, const CampaignControl& control = {});

/// Continues the campaign stored in `folder` (its campaign.json).
CampaignResult resumeCampaign(const CellDevices& devices, const std::filesystem::path& folder,
                              const CampaignControl& control = {});

} // namespace snapid::cell
