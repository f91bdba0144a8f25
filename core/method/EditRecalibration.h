// SPDX-License-Identifier: Apache-2.0
// After a tree was edited by hand (the Studio's tree editor): the self-calibration fitted again
// for the tree as edited, by the held-out procedure of training (method.md, section 15, item 6),
// or marked stale, with the reason, when it cannot be.
#pragma once

#include "method/Dataset.h"
#include "method/Model.h"
#include "method/OutOfFold.h"
#include "method/TreeBuilder.h"

#include <string>
#include <vector>

namespace snapid {

/// What recalibrateAfterEdit() did.
struct EditRecalibration {
    bool recalibrated = false; ///< the calibrations and the chosen rule were fitted again
    std::string line;          ///< the line left in the phase's trainingWarnings (empty: not self-calibrated)
    std::string why;           ///< not recalibrated: the reason (also in `line`)
};

/// An edit by hand of a tree: the node edited (by its state set, which the edit keeps) and
/// whether its split was chosen (a candidate used, a state moved) rather than grown again.
struct TreeEdit {
    std::vector<int> nodeStates;
    bool splitChosen = false;
};

/// How recalibrateAfterEdit() sets the identification rule (method.md, section 15, item 6; Keep
/// was measured best on edits of models it was not tuned on). Each keeps item 5's guarantee: on
/// the new out-of-fold decisions the rule is never worse than the assembly alone ("never
/// probe"); a kept rule that would be is replaced by the re-selected one.
enum class RuleAfterEdit {
    Keep,                    ///< the rule the model had (its thresholds and policy)
    KeepUnlessClearlyBetter, ///< re-selected, but the old rule kept unless the new one has more right
                             ///< out-of-fold decisions by more than the standard error of the difference
    Reselect,                ///< chosen again among all candidates (selectIdentification)
};

/// The splits of `tree` (the tree after `edit`) that its fold trees keep: the edited node's
/// ancestors' (they make its state set), its own when chosen, every locked node's and, when the
/// tree was `editedBefore` (those edits are not known), every split but those grown by `edit`.
/// Without `edit`, or when its node is not in `tree`, every internal node's.
std::vector<TreeNode> splitsDecidedByHand(const Tree& tree, const TreeEdit* edit, bool editedBefore);

/// After `phase`'s tree of `model` was edited by hand (`edit`; null: not known): fits again what
/// was fitted on out-of-fold trees, by training's held-out procedure. On the same k stratified
/// folds, each fold's tree of the edited phase is trained as at training but with the splits
/// decided by hand imposed (splitsDecidedByHand; TreeBuilder::buildWithSplits), the rest of it
/// grown, the search included, on the fold's other trials; other trees edited before
/// (editedAfterCalibration) keep all their splits; the rest are trained as at training (the same
/// paths). Then every tree's calibration and the held-out estimates are fitted on those paths as
/// selfCalibrate() and addHeldOutEstimates() fit them, the identification rule set by `rule`
/// (ruleAfterEdit), and one line in the phase's trainingWarnings says so (and whether the rule was kept). Without `dataset`, with data that are not
/// the trees' training trials, or when a fold cannot be trained, the model only gets
/// markCalibrationStale() with the reason. A model without calibration (`--no-search`) is left
/// alone. Throws Cancelled through `control` (`model` is then unchanged).
EditRecalibration recalibrateAfterEdit(Model& model, const Dataset* dataset, Phase phase, const TreeEdit* edit,
                                       const TrainingControl& control = {},
                                       RuleAfterEdit rule = RuleAfterEdit::Keep);

/// The rule `rule` gives after an edit: `reselected` (chosen on `paths`, calibrated as the edited
/// model's trees are) or `before` (the model's rule before the edit) with its counts on `paths`.
IdentificationChoice ruleAfterEdit(const IdentificationChoice& before, const IdentificationChoice& reselected,
                                   const OutOfFoldPaths& paths, RuleAfterEdit rule);

/// Marks the self-calibration of `model`'s `phase` tree stale after an edit by hand: its
/// calibration and the chosen rule's out-of-fold figures describe the tree before the edit. They
/// are kept and one line in the phase's trainingWarnings says so, with `reason` when given (it
/// replaces the phase's earlier edit line); a tree without calibration is left alone.
void markCalibrationStale(Model& model, Phase phase, const std::string& reason = {});

/// Whether `pm`'s tree was edited after the self-calibration (it has an edit line of either kind).
bool editedAfterCalibration(const PhaseModel& pm);

} // namespace snapid
