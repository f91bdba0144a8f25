// SPDX-License-Identifier: Apache-2.0
#include "cell/Campaign.h"

#include "cell/CampaignState.h"
#include "cell/GaussianSource.h"
#include "cell/SettingsJson.h"
#include "method/AtomicFile.h"
#include "method/Dataset.h"
#include "method/Error.h"
#include "method/Trainer.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <set>
#include <unordered_set>

namespace snapid::cell {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kPlanFile = "campaign.json";
constexpr const char* kFormat = "snapid-campaign";
constexpr int kVersion = 1;

// Our own Fisher-Yates on the raw engine (std::shuffle's algorithm is not specified), so a seed
// gives the same order on every standard library.
template <class T>
void shuffleSeeded(std::vector<T>& v, GaussianSource& random) {
    for (size_t i = v.size(); i > 1; --i) {
        const auto j = static_cast<size_t>(random.uniform() * static_cast<double>(i));
        std::swap(v[i - 1], v[std::min(j, i - 1)]);
    }
}

std::string trialId(size_t index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "t%04zu", index + 1);
    return buf;
}

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

snapid::Dataset campaignHeader(const CampaignPlan& plan) {
    snapid::Dataset header;
    header.name = plan.name;
    header.created = snapid::utcNowIso8601();
    header.sampleRateHz = 100.0;
    header.frame = "sensor";
    header.raw = {{"generator", "snapid campaign runner"}, {"campaign", kPlanFile}};
    return header;
}

/// A trial already in the dataset that the plan does not name means the folder is not this campaign's.
void requireRecordedTrialsPlanned(const snapid::Dataset& dataset, const CampaignPlan& plan, const fs::path& folder) {
    std::unordered_set<std::string> planned;
    for (const auto& t : plan.trials) planned.insert(t.id);
    for (const auto& t : dataset.trials)
        if (!planned.count(t.id))
            throw snapid::DataError((folder / "dataset.json").string() + ": trial '" + t.id + "' is not in " +
                                    (folder / kPlanFile).string());
}

/// What the trial's record keeps of its plan: the seed, and the pose offset when it has more than dx and dθz.
json campaignRecord(const PlannedTrial& planned) {
    json campaign = {{"seed", planned.seed}};
    const PoseOffset& o = planned.offset;
    if (o.dy_mm != 0.0 || o.dtheta_x_deg != 0.0 || o.dtheta_y_deg != 0.0)
        campaign["pose_offset"] = {{"dx_mm", o.dx_mm}, {"dy_mm", o.dy_mm}, {"dtheta_x_deg", o.dtheta_x_deg},
                                   {"dtheta_y_deg", o.dtheta_y_deg}, {"dtheta_z_deg", o.dtheta_z_deg}};
    return campaign;
}

// Committing a trial waits on the disk (two flushes); simulating the next one needs the CPU.
// A writer thread overlaps them. At most kQueued trials are in flight: a crash loses only
// those, and a resume runs them again from their seeds.
class TrialWriter {
public:
    TrialWriter(snapid::DatasetAppender& appender, const CampaignControl& control, CampaignResult& result,
                CampaignProgress& progress, std::chrono::steady_clock::time_point started)
        : _appender(appender), _control(control), _result(result), _progress(progress), _started(started),
          _thread([this] { run(); }) {}
    ~TrialWriter() {
        if (_thread.joinable()) stop();
    }

    /// Queues the trial, waiting while kQueued are in flight; false once a write has failed.
    bool push(RecordedTrial recorded) {
        std::unique_lock<std::mutex> lock(_mutex);
        _changed.wait(lock, [&] { return _queue.size() < kQueued || _writeError; });
        if (_writeError) return false;
        _queue.push_back(std::move(recorded));
        _changed.notify_all();
        return true;
    }

    /// Writes what is queued, ends the thread and rethrows the error of a failed write.
    void finish() {
        stop();
        if (_writeError) std::rethrow_exception(_writeError);
    }

private:
    static constexpr size_t kQueued = 2;

    void stop() {
        {
            std::lock_guard<std::mutex> lock(_mutex);
            _finished = true;
        }
        _changed.notify_all();
        _thread.join();
    }

    void run() {
        for (;;) {
            std::unique_lock<std::mutex> lock(_mutex);
            _changed.wait(lock, [&] { return !_queue.empty() || _finished; });
            if (_queue.empty()) return;
            RecordedTrial recorded = std::move(_queue.front());
            lock.unlock();
            try {
                _appender.append(recorded.trial);
            } catch (...) {
                lock.lock();
                _writeError = std::current_exception();
                _queue.clear();
                _changed.notify_all();
                return;
            }
            if (_control.onTrial) _control.onTrial(recorded);
            lock.lock();
            _queue.pop_front();
            reportWritten(recorded.trial.id);
            _changed.notify_all();
        }
    }

    void reportWritten(const std::string& trialId) {
        ++_result.written;
        _progress.done = _result.resumed + _result.written;
        _progress.elapsed_s = seconds(_started);
        _progress.eta_s = _progress.elapsed_s / _result.written * (_result.total - _progress.done);
        _progress.lastTrialId = trialId;
        if (_control.onProgress) _control.onProgress(_progress);
    }

    snapid::DatasetAppender& _appender;
    const CampaignControl& _control;
    CampaignResult& _result;
    CampaignProgress& _progress;
    const std::chrono::steady_clock::time_point _started;
    std::mutex _mutex;
    std::condition_variable _changed;
    std::deque<RecordedTrial> _queue;
    bool _finished = false;
    std::exception_ptr _writeError;
    std::thread _thread; // last: starts once the members above exist
};

} // namespace

CampaignPlan makeCampaignPlan(const CampaignSettings& s, const PartDescription& part) {
    if (s.patterns.empty()) throw std::invalid_argument("campaign: the offset plan is empty");
    if (s.repeats < 1) throw std::invalid_argument("campaign: repeats must be at least 1");
    if (s.totalTrials < 0) throw std::invalid_argument("campaign: the trial count must not be negative");
    GaussianSource random(mixSeed(s.seed, 0x706c616e)); // "plan"

    const size_t n = s.patterns.size();
    std::vector<size_t> order; // pattern index per trial, round by round
    if (s.totalTrials > 0) {
        const size_t total = static_cast<size_t>(s.totalTrials);
        for (size_t round = 0; round < total / n; ++round)
            for (size_t p = 0; p < n; ++p) order.push_back(p);
        // The remainder: distinct patterns drawn by the seed (the paper: 81 patterns, 131 trials).
        std::vector<size_t> extra(n);
        for (size_t p = 0; p < n; ++p) extra[p] = p;
        shuffleSeeded(extra, random);
        for (size_t k = 0; k < total % n; ++k) order.push_back(extra[k]);
    } else {
        for (int round = 0; round < s.repeats; ++round)
            for (size_t p = 0; p < n; ++p) order.push_back(p);
    }
    if (s.shuffle) shuffleSeeded(order, random);

    CampaignPlan plan;
    plan.name = s.name;
    plan.planDescription = s.planDescription;
    plan.seed = s.seed;
    plan.patternCount = static_cast<int>(n);
    plan.procedure = s.procedure;
    plan.part = partDescriptionJson(part);
    for (size_t k = 0; k < order.size(); ++k)
        plan.trials.push_back({trialId(k), s.patterns[order[k]], mixSeed(s.seed, k + 1)});
    return plan;
}

json campaignPlanJson(const CampaignPlan& plan) {
    json trials = json::array();
    for (const auto& t : plan.trials) {
        json o = {{"id", t.id}, {"dx_mm", t.offset.dx_mm}, {"dtheta_z_deg", t.offset.dtheta_z_deg}, {"seed", t.seed}};
        if (t.offset.dy_mm != 0.0) o["dy_mm"] = t.offset.dy_mm;
        if (t.offset.dtheta_x_deg != 0.0) o["dtheta_x_deg"] = t.offset.dtheta_x_deg;
        if (t.offset.dtheta_y_deg != 0.0) o["dtheta_y_deg"] = t.offset.dtheta_y_deg;
        trials.push_back(std::move(o));
    }
    return {{"format", kFormat},
            {"version", kVersion},
            {"name", plan.name},
            {"plan", plan.planDescription},
            {"seed", plan.seed},
            {"pattern_count", plan.patternCount},
            {"procedure", procedureSettingsJson(plan.procedure)},
            {"part", plan.part},
            {"trials", std::move(trials)}};
}

CampaignPlan campaignPlanFromJson(const json& d, const std::string& where) {
    snapid::JsonField root(d, where);
    root.requireFormat(kFormat, kVersion);
    CampaignPlan plan;
    plan.name = root.text("name");
    plan.planDescription = root.text("plan");
    plan.seed = root.unsignedInteger("seed");
    plan.patternCount = root.integer("pattern_count");
    plan.procedure = procedureSettingsFromJson(root.object("procedure"), TrialProcedureSettings{}, true);
    plan.part = root.member("part").value();
    std::unordered_set<std::string> ids;
    for (const snapid::JsonField& t : root.member("trials").elements()) {
        PlannedTrial p;
        p.id = t.text("id");
        if (!snapid::isValidTrialId(p.id)) t.fail("id", snapid::formatMessage("json.expectedTrialId"));
        if (!ids.insert(p.id).second) t.fail("id", snapid::formatMessage("campaign.idTwice", {p.id}));
        p.offset.dx_mm = t.number("dx_mm");
        p.offset.dtheta_z_deg = t.number("dtheta_z_deg");
        p.offset.dy_mm = t.number("dy_mm", 0.0);
        p.offset.dtheta_x_deg = t.number("dtheta_x_deg", 0.0);
        p.offset.dtheta_y_deg = t.number("dtheta_y_deg", 0.0);
        p.seed = t.unsignedInteger("seed");
        plan.trials.push_back(std::move(p));
    }
    if (plan.trials.empty()) root.fail("trials", snapid::formatMessage("campaign.noTrials"));
    return plan;
}

fs::path campaignPlanFile(const fs::path& datasetFolder) { return datasetFolder / kPlanFile; }

CampaignPlan loadCampaignPlan(const fs::path& folder) {
    const fs::path file = campaignPlanFile(folder);
    return campaignPlanFromJson(snapid::readJsonFile(file, snapid::formatMessage("file.campaignPlan")), file.string());
}

void placeCampaignPlan(const fs::path& folder, const CampaignPlan& plan) {
    const fs::path planFile = campaignPlanFile(folder);
    const json document = campaignPlanJson(plan);
    if (fs::exists(planFile)) {
        if (campaignPlanJson(loadCampaignPlan(folder)) != document)
            throw snapid::DataError(planFile.string() + ": the folder holds another campaign (resume it with its own plan)");
        return;
    }
    if (fs::exists(folder / "dataset.json"))
        throw snapid::DataError(folder.string() + ": holds a dataset that is not a campaign (no campaign.json)");
    snapid::requireFolderForNewDataset(folder); // no plan left behind in a folder the dataset refuses
    const bool existed = fs::exists(folder);
    fs::create_directories(folder);
    if (!existed) snapid::syncDirectory(fs::absolute(folder).parent_path());
    snapid::writeFileAtomically(planFile, document.dump(2) + "\n");
}

CampaignResult runCampaign(const CellDevices& devices, const fs::path& folder, const CampaignPlan& plan,
                           const CampaignControl& control) {
    const auto started = std::chrono::steady_clock::now();
    placeCampaignPlan(folder, plan);
    snapid::DatasetAppender appender(folder, campaignHeader(plan));
    requireRecordedTrialsPlanned(appender.dataset(), plan, folder);

    CampaignResult result;
    result.total = static_cast<int>(plan.trials.size());
    result.resumed = static_cast<int>(appender.dataset().trials.size());
    CampaignProgress progress;
    progress.total = result.total;
    progress.resumed = result.resumed;
    progress.done = result.resumed;
    if (control.onProgress) control.onProgress(progress);

    const std::set<std::string> skipped = loadSkippedTrials(folder); // the operator's skips (CampaignState.h)
    TrialWriter writer(appender, control, result, progress, started);
    std::exception_ptr runError;
    for (const auto& planned : plan.trials) {
        if (appender.contains(planned.id) || skipped.count(planned.id)) continue;
        if (control.cancel && control.cancel->load()) {
            result.cancelled = true;
            break;
        }
        RecordedTrial recorded;
        try {
            recorded = runTrial(devices, planned.id, planned.offset, planned.seed, plan.procedure, control.cancel);
        } catch (const snapid::Cancelled&) {
            result.cancelled = true;
            break;
        } catch (...) {
            runError = std::current_exception();
            break;
        }
        recorded.trial.raw = {{"campaign", campaignRecord(planned)}};
        if (!writer.push(std::move(recorded))) break;
    }
    writer.finish();
    if (runError) std::rethrow_exception(runError);
    result.seconds = seconds(started);
    return result;
}

CampaignResult resumeCampaign(const CellDevices& devices, const fs::path& folder, const CampaignControl& control) {
    return runCampaign(devices, folder, loadCampaignPlan(folder), control);
}

} // namespace snapid::cell
