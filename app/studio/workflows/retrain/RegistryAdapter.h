// SPDX-License-Identifier: Apache-2.0
// The retrain workflow's only door to the model registry (core/project/ModelRegistry.h): the
// rest of the workflow uses these types, so a change of the registry's API stays in one file.
#pragma once

#include "project/ProjectSettings.h"

#include "method/Dataset.h"
#include "method/Evaluation.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"
#include "project/Project.h"

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace snapid::studio {

/// How a candidate model did on validation, and the gate's verdict.
struct CandidateCheck {
    std::string method;               ///< "validation dataset 'NAME'" or "5-fold cross-validation"
    snapid::EvaluationReport report;  ///< Tables 2-5 and the confusion matrices
    double successRate = 0.0;         ///< combined (assembly + probing) success on validation
    std::vector<std::pair<std::string, double>> nodeAccuracies; ///< "assembly node 3" -> eq. (1)
    bool passed = false;
    std::vector<std::string> reasons; ///< why the gate failed
};

/// One version in the registry, as the registry dock lists it.
struct RegistryVersion {
    int version = 0;
    std::string deployedAt;           ///< ISO 8601 UTC
    std::string source;               ///< "trained", "edited", "imported"
    std::string note;
    std::optional<double> validationSuccess;
    std::string validationMethod;
    bool active = false;
};

/// What the registry keeps with a deployed model besides the model.
struct DeployInfo {
    std::string source = "trained";
    std::string note;
    std::string datasetDigest;
    TrainingSettings settings;
    snapid::project::AcceptanceGate gate;
    const CandidateCheck* check = nullptr; ///< the validation summary, when validated
};

namespace registry {

/// Validates `model` (on `validation`, else by cross-validation over `training`) and applies the
/// gate. Worker thread; throws snapid::Cancelled when control.cancel is set.
CandidateCheck checkCandidate(const snapid::Model& model, const snapid::Dataset& training,
                              const snapid::Dataset* validation, const TrainingSettings& settings,
                              const snapid::project::AcceptanceGate& gate, const snapid::TrainingControl& control,
                              const std::function<void(int fold, int folds)>& onFold = {});

/// Oldest first. Throws snapid::DataError naming the file when the registry cannot be read.
std::vector<RegistryVersion> versions(const snapid::project::Project& project);
std::optional<int> activeVersion(const snapid::project::Project& project);

/// Writes the model as a new version and makes it active (atomic); `project` (the window's copy)
/// is updated to match. Returns the version.
int deploy(snapid::project::Project& project, const snapid::Model& model, const DeployInfo& info);
/// Makes `version` the active one (rollback, atomic); `project` is updated to match.
void activate(snapid::project::Project& project, int version);
/// Replaces the note of `version`.
void setNote(snapid::project::Project& project, int version, const std::string& note);

} // namespace registry
} // namespace snapid::studio
