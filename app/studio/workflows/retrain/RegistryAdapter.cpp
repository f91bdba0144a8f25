// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/RegistryAdapter.h"

#include "project/AcceptanceGate.h"
#include "project/ModelRegistry.h"
#include "project/ModelValidation.h"
#include "project/RegistryEntry.h"

#include "method/AtomicFile.h"
#include "method/Error.h"
#include "method/ModelFormat.h"

namespace snapid::studio::registry {

using snapid::project::AcceptanceGate;
using snapid::project::ModelRegistry;
using snapid::project::ModelValidation;

namespace {

ModelValidation toValidation(const CandidateCheck& check) {
    ModelValidation v;
    v.method = check.method;
    v.report = check.report;
    v.successRate = check.successRate;
    v.nodeAccuracies = check.nodeAccuracies;
    return v;
}

} // namespace

CandidateCheck checkCandidate(const snapid::Model& model, const snapid::Dataset& training,
                              const snapid::Dataset* validation, const TrainingSettings& settings,
                              const snapid::project::AcceptanceGate& gate, const snapid::TrainingControl& control,
                              const std::function<void(int fold, int folds)>& onFold) {
    snapid::project::ValidationOptions options;
    options.onFold = onFold;
    ModelValidation v = snapid::project::validateModel(model, training, validation, settings, control, options);
    const snapid::project::GateVerdict verdict = snapid::project::checkGate(v, gate);
    CandidateCheck check;
    check.method = std::move(v.method);
    check.report = std::move(v.report);
    check.successRate = v.successRate;
    check.nodeAccuracies = std::move(v.nodeAccuracies);
    check.passed = verdict.passed;
    check.reasons = verdict.reasons;
    return check;
}

std::vector<RegistryVersion> versions(const snapid::project::Project& project) {
    const ModelRegistry registry(project);
    const std::optional<int> active = registry.activeVersion();
    std::vector<RegistryVersion> list;
    for (const snapid::project::RegistryEntry& e : registry.entries()) {
        RegistryVersion v;
        v.version = e.version;
        v.deployedAt = e.deployedAt;
        v.source = e.source;
        v.note = e.note;
        v.active = active && *active == e.version;
        const snapid::project::ReportSummary report =
            snapid::project::reportSummary(e.report, (registry.versionFolder(e.version) / "entry.json").string());
        v.validationSuccess = report.successRate;
        v.validationMethod = report.method.value_or("");
        list.push_back(std::move(v));
    }
    return list;
}

std::optional<int> activeVersion(const snapid::project::Project& project) {
    return ModelRegistry(project).activeVersion();
}

int deploy(snapid::project::Project& project, const snapid::Model& model, const DeployInfo& info) {
    snapid::project::RegistryEntry entry;
    entry.source = info.source;
    entry.note = info.note;
    entry.datasetDigest = info.datasetDigest;
    entry.settings = snapid::trainingSettingsJson(info.settings);
    if (info.check) {
        const ModelValidation v = toValidation(*info.check);
        const AcceptanceGate& gate = info.gate;
        entry.report = snapid::project::validationReportJson(v, gate, snapid::project::checkGate(v, gate));
    }
    // The registry's registry.json is the truth for the active model; Project::activeModel()
    // reads it on every call, so the window's project needs no update.
    return ModelRegistry(project).deploy(model, entry);
}

void activate(snapid::project::Project& project, int version) {
    ModelRegistry(project).activate(version);
}

void setNote(snapid::project::Project& project, int version, const std::string& note) {
    ModelRegistry(project).setNote(version, note); // atomic, under the registry's lock
}

} // namespace snapid::studio::registry
