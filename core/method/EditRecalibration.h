// SPDX-License-Identifier: Apache-2.0
// After a tree was edited by hand (the Studio's tree editor): the self-calibration fitted again
// for the tree as edited, by the held-out procedure of training (method.md, section 15, item 6),
// or marked stale, with the reason, when it cannot be.
#pragma once

#include "method/Dataset.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <string>

namespace snapid {

/// What recalibrateAfterEdit() did.
struct EditRecalibration {
    bool recalibrated = false; ///< the calibrations and the chosen rule were fitted again
    std::string line;          ///< the line left in the phase's trainingWarnings (empty: not self-calibrated)
    std::string why;           ///< not recalibrated: the reason (also in `line`)
};

/// After `phase`'s tree of `model` was edited by hand: fits again what was fitted on out-of-fold
/// trees. On the same k stratified folds as training, the edited tree's fold trees keep its splits
/// (component and sides of every node) and fit their classifiers, with the search, on each fold's
/// other trials (TreeBuilder::buildWithSplitsOf); the other trees' fold trees are trained as at
/// training (the same paths, so their calibration comes out as it was), except trees edited
/// before (editedAfterCalibration), which keep their splits too. Then every tree's calibration,
/// the identification rule and the held-out estimates are fitted on those paths as selfCalibrate()
/// and addHeldOutEstimates() fit them. One line in the phase's trainingWarnings says what was done.
/// Without `dataset`, with data that are not the trees' training trials, or when a fold cannot be
/// trained, the model only gets markCalibrationStale() with the reason. A model without
/// calibration (`--no-search`) is left alone. Throws Cancelled through `control` (`model` is then
/// unchanged).
EditRecalibration recalibrateAfterEdit(Model& model, const Dataset* dataset, Phase phase,
                                       const TrainingControl& control = {});

/// Marks the self-calibration of `model`'s `phase` tree stale after an edit by hand: its
/// calibration and the chosen rule's out-of-fold figures describe the tree before the edit. They
/// are kept and one line in the phase's trainingWarnings says so, with `reason` when given (it
/// replaces the phase's earlier edit line); a tree without calibration is left alone.
void markCalibrationStale(Model& model, Phase phase, const std::string& reason = {});

/// Whether `pm`'s tree was edited after the self-calibration (it has an edit line of either kind).
bool editedAfterCalibration(const PhaseModel& pm);

} // namespace snapid
