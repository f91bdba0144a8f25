// SPDX-License-Identifier: Apache-2.0
// Whether a collection plan holds enough trials of each state to train a model, told before the
// trials are recorded (the CLI's `simulate`/`collect` and the Studio's collection wizard).
#pragma once

#include <map>
#include <string>

namespace snapid {

struct PlanSize {
    std::map<int, int> trialsPerState; ///< state -> trials the plan is expected to record of it
    int folds = 5;                     ///< k of the k-fold split selection
    int components = 2;                ///< p: fPCA scores kept per component
};

/// The verdict and the numbers behind it (so a GUI can word it in its own language).
struct PlanSizeVerdict {
    bool trainable = true;       ///< false only when the plan reaches fewer than two states
    bool fullSettings = true;    ///< every node can use the folds and scores as given
    int stateCount = 0;          ///< states the plan reaches
    int smallStateA = 0;         ///< the two states with the fewest trials (A has the fewest)
    int smallStateB = 0;
    int nodeTrials = 0;          ///< trials of a node holding just those two states
    int fitTrials = 0;           ///< of them, left to fit the fPCA when a fold is held out
    // When !fullSettings, what training does at that node instead (method.md 7.6):
    bool nodeLeaf = false;        ///< too few trials to cross-validate: a leaf of leafState
    int leafState = 0;
    bool nodeLeaveOneOut = false; ///< leave-one-out instead of the folds
    int nodeComponents = 0;       ///< fPCA scores the node can use
    std::string reason;           ///< what goes wrong (English); empty when fullSettings
};

/// Training needs two states. Beyond that, every node of the tree, in every fold of its split
/// selection, needs more trials than fPCA scores (p) to fit them as set. The smallest node a tree
/// can have holds the two states with the fewest trials; the largest fold of a stratified k-fold
/// split of its n trials holds ceil(n / k) of them, leaving n - ceil(n / k). Below that the
/// training still runs, but that node uses fewer scores (or leave-one-out, or becomes a leaf of
/// one state) and the tree is weaker there; `reason` says which.
PlanSizeVerdict checkPlanSize(const PlanSize& size);

} // namespace snapid
