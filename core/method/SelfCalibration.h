// SPDX-License-Identifier: Apache-2.0
// The identification half of self-calibrating training (method.md, section 14): out-of-fold
// paths of every tree, each tree's calibration fitted on them, then the identification rules
// selected on the calibrated out-of-fold decisions; all of it stored in the model.
#pragma once

#include "method/Dataset.h"
#include "method/Model.h"
#include "method/OutOfFold.h"
#include "method/TreeBuilder.h"

namespace snapid {

/// Calibrates the trees of `model` (trained on `dataset` with model.settings) and chooses its
/// identification rules (PhaseModel::calibration, assembly PhaseModel::identification). When the
/// folds cannot be trained (a training set too small for them), the trees stay uncalibrated and
/// the assembly's IdentificationChoice names the reason in its note (the paper's fixed rule then
/// applies); training never fails for it. `cache` (may be null) holds out-of-fold paths of phases
/// computed before, reused for the phases it has (the probing trees of a t_span sweep), and
/// receives the ones computed here.
void selfCalibrate(Model& model, const Dataset& dataset, const TrainingControl& control = {},
                   OutOfFoldPaths* cache = nullptr);

/// `paths` with each phase's distributions calibrated as `model`'s trees are.
OutOfFoldPaths calibratedPaths(const OutOfFoldPaths& paths, const Model& model);

} // namespace snapid
