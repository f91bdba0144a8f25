// SPDX-License-Identifier: Apache-2.0
// The paper's evaluation (Tables 1-5): success rates, confusion matrices, t_span sweeps.
#pragma once

#include "method/Dataset.h"
#include "method/Identifier.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace snapid {

struct TrialResult {
    std::string id;
    std::optional<int> trueState;
    std::optional<Offset> offset;
    Decision decision;
};

/// Table 2-4 counts. Probing-only counts only trials with both probing phases.
struct SuccessRates {
    int trials = 0;             ///< labelled trials
    int assemblyCorrect = 0;    ///< Table 2: assembly tree alone
    int probingTrials = 0;      ///< labelled trials with both probing results
    int probingOnlyCorrect = 0; ///< Table 3: the policy's probing choice alone
    int combinedCorrect = 0;    ///< Table 4: probing only after an uncertain assembly
    int probed = 0;             ///< trials whose assembly was uncertain and were probed
    int improved = 0;           ///< wrong by assembly, right after probing
    int deteriorated = 0;       ///< right by assembly, wrong after probing

    double assemblyRate() const { return trials ? double(assemblyCorrect) / trials : 0.0; }
    double probingOnlyRate() const { return probingTrials ? double(probingOnlyCorrect) / probingTrials : 0.0; }
    double combinedRate() const { return trials ? double(combinedCorrect) / trials : 0.0; }
};

/// counts[true - 1][predicted - 1].
struct ConfusionMatrix {
    std::array<std::array<int, 9>, 9> counts{};
    void add(int trueState, int predicted);
};

/// Table 5: one row per (state, offset) of the validation set.
struct OffsetRow {
    int state = 0;
    std::optional<Offset> offset;
    int trials = 0;
    int assemblyCorrect = 0;
    int probingTrials = 0;
    int probingOnlyCorrect = 0;
    int combinedCorrect = 0;
};

struct EvaluationReport {
    std::vector<TrialResult> trials;
    SuccessRates rates;
    ConfusionMatrix assemblyConfusion;
    ConfusionMatrix combinedConfusion;
    std::vector<OffsetRow> perOffset;
};

/// Scores decisions already made: the rates, confusion matrices and per-offset rows of the
/// labelled trials among `trials` (which are kept in the report as given).
EvaluationReport scoreTrials(std::vector<TrialResult> trials);

/// Identifies every trial of `dataset` (in parallel over trials; the order of results is the
/// dataset's) and, for labelled trials, scores the decisions.
EvaluationReport evaluateModel(const Model& model, const Dataset& dataset,
                               const IdentifySettings& settings, int threads = 0,
                               const std::atomic<bool>* cancel = nullptr);

/// How well one tree's state probabilities match a labelled dataset (method.md, section 14).
struct TreeReliability {
    Phase phase = Phase::Assembly;
    bool calibrated = false; ///< the tree has a calibration (else `calibratedFit` equals `raw`)
    Reliability raw;         ///< the products of Platt probabilities
    Reliability calibratedFit; ///< as identification uses them
};

/// The reliability of each tree of `model` on the labelled trials of `dataset` that have its
/// phase (in parallel over trials; deterministic).
std::vector<TreeReliability> treeReliability(const Model& model, const Dataset& dataset, int threads = 0,
                                             const std::atomic<bool>* cancel = nullptr);

/// One t_span of a sweep: the model trained at that t_span and its validation report.
struct SweepPoint {
    double tSpanSeconds = 0.0;
    Model model;
    EvaluationReport report;
};

/// Trains on `train` at every t_span in `tSpans` (the probing trees, which do not depend on it,
/// are trained once and shared, with their out-of-fold paths when settings.search) and
/// evaluates on `valid`.
std::vector<SweepPoint> sweepTSpan(const Dataset& train, const Dataset& valid,
                                   const std::vector<double>& tSpans,
                                   const TrainingSettings& settings,
                                   const IdentifySettings& identify,
                                   const TrainingControl& control = {});

/// The assembly tree alone at every t_span (no probing trees, no self-calibration): what a t_span
/// recommendation by the assembly-only success needs, at a fraction of sweepTSpan's cost. The
/// reports' final decisions are the assembly's. `beforeEach(i)` (if set) is called before t_span i
/// is trained (progress).
std::vector<SweepPoint> sweepAssemblyTSpan(const Dataset& train, const Dataset& valid,
                                           const std::vector<double>& tSpans,
                                           const TrainingSettings& settings,
                                           const TrainingControl& control = {},
                                           const std::function<void(size_t index)>& beforeEach = {});

/// The grid a t_span recommendation sweeps: quarter seconds from 0.5 s up to the shortest labelled
/// assembly profile of `train` (at most 4 s). Throws DataError when those profiles are shorter
/// than 0.5 s.
std::vector<double> recommendationTSpanGrid(const Dataset& train);

/// A dataset's labelled trials in two halves, stratified by state (stratifiedFolds with k = 2 and
/// `seed`): one to train on, the other to validate on, when there is no validation dataset.
struct HalfSplit {
    Dataset train; ///< named "<name> (half)"
    Dataset valid; ///< named "<name> (held-out half)"
};
HalfSplit splitLabelledInHalves(const Dataset& data, uint64_t seed);

/// The earliest t_span whose assembly-only success rate reaches `target` (0..1), if any.
std::optional<double> recommendTSpan(const std::vector<SweepPoint>& sweep, double target);

} // namespace snapid
