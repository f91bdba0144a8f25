// SPDX-License-Identifier: Apache-2.0
// Trains a whole model from a dataset: features per phase, one tree per phase, metadata.
#pragma once

#include "method/Dataset.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"

namespace snapid {

/// The labelled trials of `dataset` that have `phase`, resampled onto [0, tSpan] at rateHz.
/// Throws DataError naming the trial and phase of a profile shorter than tSpan.
PhaseTrainingData phaseTrainingData(const Dataset& dataset, Phase phase, double tSpanSeconds,
                                    double rateHz);

/// Length (s) of the shortest `phase` profile among the labelled trials; 0 when none has it.
double shortestPhaseSeconds(const Dataset& dataset, Phase phase);

/// The t_span used for a phase under `settings` (probe phases: the setting, else the shortest
/// probing phase of the data less one sample period, floored to the grid, so that a later
/// recording up to a sample shorter still covers it).
double phaseTSpanSeconds(const Dataset& dataset, Phase phase, const TrainingSettings& settings);

/// Trains the assembly tree, and the probing trees where the labelled data has both probing
/// phases. Throws DataError when the data cannot be trained on (too few trials or states).
Model trainModel(const Dataset& dataset, const TrainingSettings& settings,
                 const TrainingControl& control = {});

/// Trains one phase of a model: the tree and its feature extraction, searched as the settings say
/// (TreeBuilder); the small-data fallbacks taken are in trainingWarnings. nodeAccuracy false skips
/// the nodes' leave-one-out accuracy (a tree that is only walked). With `splits`, those are imposed
/// (TreeBuilder::buildWithSplits).
PhaseModel trainPhase(const PhaseTrainingData& data, double tSpanSeconds, const TrainingSettings& settings,
                      const TrainingControl& control = {}, bool nodeAccuracy = true,
                      const std::vector<TreeNode>* splits = nullptr);

/// Current UTC time as ISO 8601 ("2026-12-14T10:00:00Z").
std::string utcNowIso8601();

} // namespace snapid
