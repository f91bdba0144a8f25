// A trained SnapID model: one tree per phase, its feature extraction, settings and metadata.
#pragma once

#include "method/Fpca.h"
#include "method/IdentifySettings.h"
#include "method/Phase.h"
#include "method/Tree.h"
#include "method/TrainingSettings.h"
#include "method/TreeCalibration.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace snapid {

constexpr int kModelSchemaVersion = 1;

/// The tree of one phase and how its features are extracted.
struct PhaseModel {
    Phase phase = Phase::Assembly;
    double tSpanSeconds = 2.0;
    double rateHz = 100.0;
    /// Scope global: one fPCA per component (all six present); scope node: empty, each
    /// internal node holds its own.
    std::array<std::optional<FpcaFit>, 6> globalFpca;
    Tree tree;
    /// The tree's calibration fitted on out-of-fold paths; none (models before it, `--no-search`):
    /// the raw products of the Platt probabilities.
    std::optional<TreeCalibrationRecord> calibration;
    /// Assembly phase of a self-calibrated model: the identification rules chosen for it.
    std::optional<IdentificationChoice> identification;

    /// The fPCA that a node uses for its component.
    const FpcaFit& fpcaOf(const TreeNode& node) const;
};

struct ModelMetadata {
    std::string datasetName;
    std::string datasetDigest;   ///< SHA-256 of the training data (datasetDigest())
    int trialCount = 0;
    std::string createdUtc;      ///< ISO 8601
    std::string snapidVersion;
    double trainingSeconds = 0.0;
    std::string note;
};

struct Model {
    int schemaVersion = kModelSchemaVersion;
    TrainingSettings settings;
    std::vector<PhaseModel> phases;   ///< assembly first; probing phases where the data had them
    ModelMetadata metadata;

    const PhaseModel* phase(Phase p) const;
    PhaseModel* phase(Phase p);
    bool hasProbing() const { return phase(Phase::ProbePx) && phase(Phase::ProbeNx); }
};

} // namespace snapid
