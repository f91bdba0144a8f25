// SPDX-License-Identifier: Apache-2.0
// A campaign run one step at a time by an operator (the Studio's collection wizard): the next
// trial of the plan, run it, a suggested outcome, commit it with the operator's confirmed outcome
// and note (atomically, with its snapshot), skip a trial, redo the last one. The same folder
// (campaign.json + the dataset) as runCampaign, so the wizard and `snapid collect --resume`
// resume each other's campaigns.
#pragma once

#include "cell/Campaign.h"
#include "cell/InsertionOutcome.h"
#include "method/Dataset.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace snapid::cell {

/// How far a campaign is.
struct GuidedCampaignStatus {
    int total = 0;
    int committed = 0;
    int skipped = 0;
    int remaining() const { return total - committed - skipped; }
};

/// One recorded trial, without its samples (for counts and coverage).
struct RecordedTrialSummary {
    std::string id;
    snapid::Offset offset;
    std::optional<int> state;
};

class GuidedCampaign {
public:
    /// Starts `plan` in `folder` (campaign.json and dataset.json are written first) or, when the
    /// folder already holds this plan, resumes it. Throws snapid::DataError when the folder holds
    /// another plan, a dataset that is not a campaign, or a trial the plan does not have.
    GuidedCampaign(std::filesystem::path folder, const CampaignPlan& plan);
    /// Continues the campaign stored in `folder` (its campaign.json).
    static std::unique_ptr<GuidedCampaign> resume(const std::filesystem::path& folder);
    /// True when `folder` holds a campaign.json with trials neither recorded nor skipped; false
    /// for any folder that cannot be read as a campaign.
    static bool hasTrialsToRun(const std::filesystem::path& folder);

    GuidedCampaign(const GuidedCampaign&) = delete;
    GuidedCampaign& operator=(const GuidedCampaign&) = delete;

    const std::filesystem::path& folder() const { return _folder; }
    const CampaignPlan& plan() const { return _plan; }
    /// Every member below may be called from any thread (one mutex).
    GuidedCampaignStatus status() const;
    snapid::Dataset dataset() const;
    std::set<std::string> skipped() const;
    /// The recorded trials in dataset order (cheap: no samples are copied).
    std::vector<RecordedTrialSummary> recordedTrials() const;
    bool isCommitted(const std::string& id) const;
    /// The first trial in plan order neither recorded nor skipped.
    std::optional<PlannedTrial> nextTrial() const;
    /// The trial a redo replaces: the one appended last to the dataset.
    std::optional<std::string> lastCommittedId() const;

    /// Runs `trial` with the plan's procedure (CellTrial.h runTrial). Touches no state of the
    /// campaign: call it on the cell's thread.
    RecordedTrial run(const CellDevices& devices, const PlannedTrial& trial, const std::atomic<bool>* cancel = nullptr) const;

    /// What the trial's data suggests: on the virtual cell the fixture's truth (recorded.seated);
    /// on a real cell classifyInsertion() of the insertion that should seat the part.
    InsertionOutcome suggestOutcome(const RecordedTrial& recorded, bool virtualCell) const;

    /// Appends the trial with the operator's outcome (its state from the offset, StateRule.h) and
    /// optional note; `snapshotJpeg` (the encoded image, may be empty) becomes trials/<id>.jpg,
    /// written atomically before dataset.json (the commit point) names the trial. Throws
    /// snapid::DataError for a trial that is not planned or already recorded.
    void commit(const RecordedTrial& recorded, bool seated, const std::string& note = {},
                const std::string& snapshotJpeg = {}, std::optional<bool> suggested = std::nullopt);
    /// Records `id` as skipped (campaign-state.json): a resume does not offer it again.
    void skip(const std::string& id);
    /// Takes back a skip (the trial is offered again).
    void unskip(const std::string& id);
    /// Removes the last recorded trial (one atomic rewrite of dataset.json, then its files) so
    /// that it runs again under its own id; returns it. Nothing else changes.
    std::optional<PlannedTrial> redoLast();

private:
    const PlannedTrial* planned(const std::string& id) const;
    void reopenAppender();

    std::filesystem::path _folder;
    CampaignPlan _plan;
    mutable std::mutex _mutex;
    std::unique_ptr<snapid::DatasetAppender> _appender;
    std::set<std::string> _skipped;
};

} // namespace snapid::cell
