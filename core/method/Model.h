// SPDX-License-Identifier: Apache-2.0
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

/// 2: t_span is stored once, in the settings (schema 1 files also held it in every phase).
constexpr int kModelSchemaVersion = 2;

/// What the self-calibrating search chose for a phase's tree, and its nested held-out estimate
/// (method.md, "Self-calibrating training"). The per-node choices live in the nodes themselves
/// (their fPCA's p, their SVM's C and gamma).
struct PhaseSearch {
    SearchScope scope = SearchScope::Node;
    std::optional<ClassifierSetting> treeSetting; ///< scope tree: the tree's one p, C, gamma
    SearchGuard guard = SearchGuard::None;        ///< how treeSetting was chosen
    /// Scope tree: the point of the best per-tree score (treeSetting unless the guard stepped
    /// back to a simpler one); empty in models written before the guard existed.
    std::optional<ClassifierSetting> bestSetting;
    /// How the tree is walked (Identifier.cpp); models written before the key: by the sign.
    NodeWalk walk = NodeWalk::Sign;
    std::vector<double> foldSuccess;  ///< per outer fold: share of held-out trials identified right
    double success = 0.0;             ///< mean of foldSuccess
    double spread = 0.0;              ///< standard deviation of foldSuccess (n - 1)
};

/// The tree of one phase and how its features are extracted.
struct PhaseModel {
    Phase phase = Phase::Assembly;
    /// The span of the phase's grid. A model file stores it once, in the settings: the assembly
    /// phase's as settings.t_span_s, the probing phases' as settings.probe_t_span_s (saveModel
    /// refuses a phase whose value differs from its settings').
    double tSpanSeconds = 2.0;
    double rateHz = 100.0;
    /// Scope global: one fPCA per component (all six present); scope node: empty, each
    /// internal node holds its own.
    std::array<std::optional<FpcaFit>, 6> globalFpca;
    Tree tree;
    // Own block of the self-calibrating search (ident-search); empty in --no-search models.
    std::optional<PhaseSearch> search;
    std::vector<std::string> trainingWarnings; ///< small-data fallbacks taken (TreeBuilder::warnings)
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
