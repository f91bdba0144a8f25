// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/RunRecord.h"
#include "CoreMessageText.h"

#include "cell/StateRule.h"
#include "method/AtomicFile.h"
#include "method/Channel.h"
#include "method/Error.h"
#include "method/JsonField.h"
#include "method/MessageCatalogue.h"
#include "method/State.h"

#include <QDateTime>
#include <QRegularExpression>

#include <algorithm>
#include <stdexcept>

namespace snapid::studio::run {

QString runStatusKey(RunStatus status) {
    switch (status) {
    case RunStatus::Running: return QStringLiteral("running");
    case RunStatus::Identified: return QStringLiteral("identified");
    case RunStatus::Simulated: return QStringLiteral("simulated");
    case RunStatus::Executed: return QStringLiteral("executed");
    case RunStatus::Stopped: return QStringLiteral("stopped");
    case RunStatus::Failed: return QStringLiteral("failed");
    case RunStatus::Discarded: return QStringLiteral("discarded");
    }
    return QStringLiteral("running");
}

namespace {

QString executionOutcome(const snapid::cell::RecoveryRun& e) {
    if (e.end == snapid::cell::PlanExecution::End::Stopped) return QStringLiteral("stopped");
    return e.seated ? QStringLiteral("seated") : QStringLiteral("not seated");
}

nlohmann::json offsetJson(const snapid::cell::PoseOffset& o) {
    return {{"dx_mm", o.dx_mm}, {"dtheta_z_deg", o.dtheta_z_deg}};
}

nlohmann::json stepsJson(const std::vector<snapid::cell::RecoveryStep>& steps) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : steps) out.push_back(snapid::cell::recoveryStepJson(s));
    return out;
}

nlohmann::json executionJson(const snapid::cell::RecoveryRun& e) {
    nlohmann::json decisions = nlohmann::json::array();
    for (const auto& d : e.decisions) decisions.push_back(snapid::cell::decisionJson(d));
    const snapid::cell::PoseOffset correction{.dx_mm = e.finalOffset.dx_mm - e.offset.dx_mm,
                                              .dtheta_z_deg = e.finalOffset.dtheta_z_deg - e.offset.dtheta_z_deg};
    return {{"outcome", executionOutcome(e).toStdString()},
            {"seated", e.seated},
            {"attempts", e.attempts},
            {"correction", offsetJson(correction)},
            {"decisions", decisions},
            {"steps", stepsJson(e.steps)}};
}

nlohmann::json profileJson(const snapid::Profile& p) {
    nlohmann::json j = {{"t", p.t}};
    for (int c = 0; c < snapid::kChannelCount; ++c) j[std::string(snapid::channelInfo(c).key)] = p.channels[c];
    return j;
}

QString compactTimestamp(const QString& iso) {
    QString s = iso;
    s.remove(QLatin1Char('-')).remove(QLatin1Char(':'));
    return s;
}

} // namespace

QString RunRecord::outcome() const {
    if (status == RunStatus::Failed) return QStringLiteral("failed");
    if (status == RunStatus::Stopped) return QStringLiteral("stopped");
    if (execution) return executionOutcome(*execution);
    if (simulation) return executionOutcome(*simulation);
    return {};
}

std::filesystem::path runLogFile(const std::filesystem::path& projectFolder, const RunRecord& run) {
    return projectFolder / "runs" / (compactTimestamp(run.started) + QLatin1Char('-') + run.id + ".json").toStdString();
}

nlohmann::json runLogJson(const RunRecord& run) {
    nlohmann::json j = {{"format", "snapid-run"},
                        {"version", 1},
                        {"id", run.id.toStdString()},
                        {"started", run.started.toStdString()},
                        {"cell", run.cell.toStdString()},
                        {"model", run.modelVersion.toStdString()},
                        {"offset", offsetJson(run.offset)},
                        {"seed", run.seed},
                        {"status", runStatusKey(run.status).toStdString()},
                        {"outcome", run.outcome().toStdString()}};
    if (!run.message.isEmpty()) j["message"] = run.message.toStdString();
    if (run.insertion) {
        j["decision"] = snapid::cell::decisionJson(run.insertion->decision);
        j["decision"]["words"] = snapid::stateDescription(run.insertion->decision.state);
        j["depth_mm"] = run.insertion->depth_mm;
        j["identification"] = stepsJson(run.insertion->steps);
        nlohmann::json phases = nlohmann::json::object();
        for (const auto& [phase, profile] : run.insertion->phases) phases[std::string(snapid::phaseKey(phase))] = profileJson(profile);
        j["phases"] = phases;
    }
    if (run.plan) {
        nlohmann::json steps = nlohmann::json::array();
        for (const auto& s : run.plan->steps)
            steps.push_back({{"kind", std::string(snapid::motionKindKey(s.kind))}, {"dx_mm", s.dx_mm}, {"dz_mm", s.dz_mm},
                             {"dtheta_z_deg", s.dthetaZ_deg}, {"speed_mm_s", s.speed_mm_s}, {"description", s.description}});
        j["plan"] = {{"state", run.plan->state}, {"steps", steps}};
    }
    if (run.simulation) {
        j["simulation"] = executionJson(*run.simulation);
        j["simulation"]["cell"] = run.simulatedOnSessionCell ? "the session's virtual cell" : "a virtual replica";
    }
    if (run.execution) j["execution"] = executionJson(*run.execution);
    // What was done before a stop or a failure: every step reported, the last one's move end.
    if ((run.status == RunStatus::Stopped || run.status == RunStatus::Failed) && !run.progress.empty())
        j["steps_done"] = stepsJson(run.progress);
    if (!run.addedAsTrial.isEmpty()) j["dataset_trial"] = run.addedAsTrial.toStdString();
    return j;
}

void writeRunLog(const std::filesystem::path& projectFolder, const RunRecord& run) {
    const auto file = runLogFile(projectFolder, run);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec)
        throw std::runtime_error(snapid::formatMessage("run.cannotCreateFolder", {file.parent_path().string(), snapid::systemErrorText(ec)}));
    snapid::writeFileAtomically(file, runLogJson(run).dump(2) + "\n");
}

std::vector<std::string> loggedRunIds(const std::filesystem::path& projectFolder) {
    std::vector<std::string> ids;
    std::error_code ec;
    const auto folder = projectFolder / "runs";
    if (!std::filesystem::is_directory(folder, ec)) return ids;
    static const QRegularExpression name(QStringLiteral("^[0-9TZ.]+-(r[0-9]+)\\.json$"));
    std::vector<std::pair<std::string, std::string>> found; // file name (timestamp first), id
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const auto match = name.match(QString::fromStdString(entry.path().filename().string()));
        if (match.hasMatch()) found.emplace_back(entry.path().filename().string(), match.captured(1).toStdString());
    }
    std::sort(found.begin(), found.end());
    for (auto& f : found) ids.push_back(std::move(f.second));
    return ids;
}

QString nextRunId(const std::filesystem::path& projectFolder) {
    int highest = 0;
    for (const auto& id : loggedRunIds(projectFolder)) highest = std::max(highest, std::stoi(id.substr(1)));
    return QStringLiteral("r%1").arg(highest + 1, 4, 10, QLatin1Char('0'));
}

double decisionProbability(const snapid::Decision& d) { return d.probability; }

namespace {

/// The product of the visits' probabilities of the path `key` of a logged decision (as
/// decisionProbability does for a Decision).
double loggedPathProbability(const snapid::JsonField& decision, const std::string& key) {
    double p = 1.0;
    for (const snapid::JsonField& visit : decision.object(key).member("visits").elements()) p *= visit.number("probability");
    return p;
}

QString text(const snapid::JsonField& fields, const std::string& key) { return QString::fromStdString(fields.text(key)); }

} // namespace

LoggedRun readRunLog(const std::filesystem::path& file) {
    const nlohmann::json document = snapid::readJsonFile(file, "the run log");
    const snapid::JsonField f(document, file.string());
    f.requireFormat("snapid-run", 1);
    LoggedRun run;
    run.file = file;
    run.id = text(f, "id");
    run.started = text(f, "started");
    run.cell = QString::fromStdString(f.text("cell", ""));
    run.modelVersion = QString::fromStdString(f.text("model", ""));
    snapid::JsonField offset = f.object("offset");
    run.offset.dx_mm = offset.number("dx_mm");
    run.offset.dtheta_z_deg = offset.number("dtheta_z_deg");
    run.status = text(f, "status");
    run.outcome = QString::fromStdString(f.text("outcome", ""));
    run.message = QString::fromStdString(f.text("message", ""));
    run.datasetTrial = QString::fromStdString(f.text("dataset_trial", ""));
    if (f.has("decision")) {
        snapid::JsonField d = f.object("decision");
        LoggedRun::Decided decided;
        decided.state = d.integer("state");
        decided.assemblyState = d.integer("assembly_state");
        decided.uncertain = d.boolean("uncertain");
        decided.probed = d.boolean("probed");
        const std::string chosen = d.text("chosen_probe", "");
        // Logs since the calibration hold the decision's probability; older ones the paths only.
        decided.probability = d.has("probability") ? d.number("probability")
                                                   : loggedPathProbability(d, decided.probed && !chosen.empty() && d.has(chosen) ? chosen : "assembly");
        run.decision = decided;
    }
    if (f.has("plan")) {
        snapid::JsonField plan = f.object("plan");
        run.planState = plan.integer("state");
        for (const snapid::JsonField& step : plan.member("steps").elements())
            run.planSteps << QString::fromStdString(step.text("description"));
    }
    return run;
}

LoggedRuns readRunLogs(const std::filesystem::path& projectFolder) {
    LoggedRuns out;
    out.projectFolder = projectFolder;
    const auto folder = projectFolder / "runs";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) return out;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
        if (entry.path().extension() == ".json" && entry.is_regular_file(ec)) files.push_back(entry.path());
    if (ec) out.errors << coreMessageText(snapid::formatMessage("file.cannotOpenDirectory", {folder.string(), snapid::systemErrorText(ec)}));
    for (const auto& file : files) {
        try {
            out.runs.push_back(readRunLog(file));
        } catch (const std::exception& e) {
            // DataError names the file already; a file system error may not.
            const QString what = coreMessageText(e); // in the UI's language
            const QString name = QString::fromStdString(file.string());
            out.errors << (what.contains(name) ? what : QStringLiteral("%1: %2").arg(name, what));
        }
    }
    // Newest first: by start time, then by file name (the start time and the id).
    std::sort(out.runs.begin(), out.runs.end(), [](const LoggedRun& a, const LoggedRun& b) {
        if (a.started != b.started) return a.started > b.started;
        return a.file.filename() > b.file.filename();
    });
    std::sort(out.errors.begin(), out.errors.end());
    return out;
}

std::optional<snapid::Trial> runAsTrial(const RunRecord& run, const std::string& trialId) {
    if (!run.insertion || !run.plan) return std::nullopt;
    const snapid::cell::RecoveryRun* done = run.execution ? &*run.execution : run.simulation ? &*run.simulation : nullptr;
    if (!done || done->end != snapid::cell::PlanExecution::End::Completed) return std::nullopt;
    const bool success = run.plan->state == snapid::kSuccessState && done->seated;
    const snapid::Offset offset{run.offset.dx_mm, run.offset.dtheta_z_deg};
    const auto state = snapid::cell::labelState(offset, success);
    if (!state) return std::nullopt;
    snapid::Trial trial;
    trial.id = trialId;
    trial.offset = offset;
    trial.state = state;
    trial.outcome = success ? "success" : "failure";
    trial.phases = run.insertion->phases;
    return trial;
}

} // namespace snapid::studio::run
