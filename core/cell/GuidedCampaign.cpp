// SPDX-License-Identifier: Apache-2.0
#include "cell/GuidedCampaign.h"

#include "cell/CampaignState.h"
#include "cell/StateRule.h"
#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/MessageCatalogue.h"
#include "method/Trainer.h"

#include <algorithm>
#include <system_error>

namespace snapid::cell {

namespace fs = std::filesystem;
using nlohmann::json;

GuidedCampaign::GuidedCampaign(fs::path folder, const CampaignPlan& plan) : _folder(std::move(folder)), _plan(plan) {
    placeCampaignPlan(_folder, plan); // as runCampaign, so the two resume each other
    const fs::path planFile = campaignPlanFile(_folder);
    reopenAppender();
    for (const auto& t : _appender->dataset().trials)
        if (!planned(t.id))
            throw snapid::DataError((_folder / "dataset.json").string() + ": trial '" + t.id + "' is not in " + planFile.string());
    _skipped = loadSkippedTrials(_folder);
}

std::unique_ptr<GuidedCampaign> GuidedCampaign::resume(const fs::path& folder) {
    return std::make_unique<GuidedCampaign>(folder, loadCampaignPlan(folder));
}

bool GuidedCampaign::hasTrialsToRun(const fs::path& folder) {
    std::error_code error;
    if (!fs::exists(campaignPlanFile(folder), error)) return false;
    try {
        const CampaignPlan plan = loadCampaignPlan(folder);
        std::set<std::string> done = loadSkippedTrials(folder);
        if (fs::exists(folder / "dataset.json"))
            for (const auto& t : snapid::loadDataset(folder).trials) done.insert(t.id);
        return std::any_of(plan.trials.begin(), plan.trials.end(), [&](const PlannedTrial& t) { return !done.count(t.id); });
    } catch (const std::exception&) {
        return false;
    }
}

void GuidedCampaign::reopenAppender() {
    snapid::Dataset header;
    header.name = _plan.name;
    header.created = snapid::utcNowIso8601();
    header.sampleRateHz = 100.0;
    header.frame = "sensor";
    header.raw = {{"generator", "snapid guided campaign"}, {"campaign", "campaign.json"}};
    _appender.reset(); // one appender at a time on the folder
    _appender = std::make_unique<snapid::DatasetAppender>(_folder, header);
}

const PlannedTrial* GuidedCampaign::planned(const std::string& id) const {
    for (const auto& t : _plan.trials)
        if (t.id == id) return &t;
    return nullptr;
}

GuidedCampaignStatus GuidedCampaign::status() const {
    std::lock_guard<std::mutex> lock(_mutex);
    GuidedCampaignStatus s;
    s.total = static_cast<int>(_plan.trials.size());
    s.committed = static_cast<int>(_appender->dataset().trials.size());
    for (const auto& id : _skipped)
        if (!_appender->contains(id)) ++s.skipped;
    return s;
}

snapid::Dataset GuidedCampaign::dataset() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _appender->dataset();
}

std::set<std::string> GuidedCampaign::skipped() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _skipped;
}

std::vector<RecordedTrialSummary> GuidedCampaign::recordedTrials() const {
    std::lock_guard<std::mutex> lock(_mutex);
    std::vector<RecordedTrialSummary> result;
    for (const auto& t : _appender->dataset().trials) {
        const PlannedTrial* plan = planned(t.id);
        snapid::Offset offset = t.offset.value_or(snapid::Offset{});
        if (!t.offset && plan) offset = {plan->offset.dx_mm, plan->offset.dtheta_z_deg};
        result.push_back({t.id, offset, t.state});
    }
    return result;
}

bool GuidedCampaign::isCommitted(const std::string& id) const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _appender->contains(id);
}

std::optional<PlannedTrial> GuidedCampaign::nextTrial() const {
    std::lock_guard<std::mutex> lock(_mutex);
    for (const auto& t : _plan.trials)
        if (!_appender->contains(t.id) && !_skipped.count(t.id)) return t;
    return std::nullopt;
}

std::optional<std::string> GuidedCampaign::lastCommittedId() const {
    std::lock_guard<std::mutex> lock(_mutex);
    const auto& trials = _appender->dataset().trials;
    if (trials.empty()) return std::nullopt;
    return trials.back().id;
}

RecordedTrial GuidedCampaign::run(const CellDevices& devices, const PlannedTrial& trial, const std::atomic<bool>* cancel) const {
    return runTrial(devices, trial.id, trial.offset, trial.seed, _plan.procedure, cancel);
}

InsertionOutcome GuidedCampaign::suggestOutcome(const RecordedTrial& recorded, bool virtualCell) const {
    if (virtualCell) {
        InsertionOutcome truth;
        truth.seated = recorded.seated;
        truth.peakFz_N = recorded.peakFz_N;
        truth.reason = snapid::formatMessage(recorded.seated ? "outcome.virtualSeated" : "outcome.virtualNotSeated");
        return truth;
    }
    InsertionOutcomeSettings settings;
    settings.forceLimit_N = _plan.procedure.forceLimit_N;
    const snapid::Profile& insertion =
        _plan.procedure.probing ? recorded.completion : recorded.trial.phase(snapid::Phase::Assembly);
    return classifyInsertion(insertion, settings);
}

void GuidedCampaign::commit(const RecordedTrial& recorded, bool seated, const std::string& note,
                            const std::string& snapshotJpeg, std::optional<bool> suggested) {
    std::lock_guard<std::mutex> lock(_mutex);
    const std::string& id = recorded.trial.id;
    const PlannedTrial* plan = planned(id);
    const std::string where = "cannot commit to " + (_folder / "dataset.json").string();
    if (!plan) throw snapid::DataError(where + ": trial '" + id + "' is not in the campaign plan");
    if (_appender->contains(id)) throw snapid::DataError(where + ": trial '" + id + "' is already recorded");

    snapid::Trial trial = recorded.trial;
    trial.offset = snapid::Offset{plan->offset.dx_mm, plan->offset.dtheta_z_deg};
    trial.outcome = seated ? "success" : "failure";
    trial.state = labelState(*trial.offset, seated, _plan.procedure.deadZone);
    // The same "campaign" object as runCampaign writes, plus what the operator decided.
    json campaign = {{"seed", plan->seed}, {"confirmed", true}};
    const PoseOffset& o = plan->offset;
    if (o.dy_mm != 0.0 || o.dtheta_x_deg != 0.0 || o.dtheta_y_deg != 0.0)
        campaign["pose_offset"] = {{"dx_mm", o.dx_mm}, {"dy_mm", o.dy_mm}, {"dtheta_x_deg", o.dtheta_x_deg},
                                   {"dtheta_y_deg", o.dtheta_y_deg}, {"dtheta_z_deg", o.dtheta_z_deg}};
    if (suggested) campaign["suggested_outcome"] = *suggested ? "success" : "failure";
    trial.raw = {{"campaign", campaign}};
    if (!note.empty()) trial.raw["note"] = note;

    // The snapshot first: it names no trial until dataset.json lists one, and an interrupted
    // commit's image is overwritten when the trial runs again.
    const fs::path image = _folder / snapid::trialSnapshotFile(id);
    if (!snapshotJpeg.empty()) {
        fs::create_directories(image.parent_path());
        snapid::writeFileAtomically(image, snapshotJpeg);
    }
    try {
        _appender->append(trial);
    } catch (...) {
        std::error_code ignored;
        if (!snapshotJpeg.empty()) fs::remove(image, ignored);
        throw;
    }
    if (_skipped.erase(id)) saveSkippedTrials(_folder, _skipped);
}

void GuidedCampaign::skip(const std::string& id) {
    std::lock_guard<std::mutex> lock(_mutex);
    if (!planned(id)) throw snapid::DataError(campaignStateFile(_folder).string() + ": cannot skip '" + id + "': not in the plan");
    if (_appender->contains(id) || _skipped.count(id)) return;
    std::set<std::string> next = _skipped;
    next.insert(id);
    saveSkippedTrials(_folder, next);
    _skipped = std::move(next);
}

void GuidedCampaign::unskip(const std::string& id) {
    std::lock_guard<std::mutex> lock(_mutex);
    if (!_skipped.count(id)) return;
    std::set<std::string> next = _skipped;
    next.erase(id);
    saveSkippedTrials(_folder, next);
    _skipped = std::move(next);
}

std::optional<PlannedTrial> GuidedCampaign::redoLast() {
    std::lock_guard<std::mutex> lock(_mutex);
    snapid::Dataset dataset = _appender->dataset();
    if (dataset.trials.empty()) return std::nullopt;
    const snapid::Trial removed = dataset.trials.back();
    const PlannedTrial* plan = planned(removed.id);
    if (!plan) return std::nullopt;
    dataset.trials.pop_back();
    // The commit point: dataset.json without the trial, in one atomic replace. Its files are
    // then unlisted (a crash here leaves them for the redo to overwrite).
    snapid::writeFileAtomically(_folder / "dataset.json", snapid::datasetJson(dataset).dump(2) + "\n");
    std::error_code ignored;
    for (const auto& entry : removed.phases) fs::remove(_folder / snapid::trialPhaseFile(removed, entry.first), ignored);
    fs::remove(_folder / snapid::trialSnapshotFile(removed.id), ignored);
    reopenAppender();
    return *plan;
}

} // namespace snapid::cell
