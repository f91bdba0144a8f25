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
    bool trainable = true;
    int stateCount = 0;          ///< states the plan reaches
    int smallStateA = 0;         ///< the two states with the fewest trials (A has the fewest)
    int smallStateB = 0;
    int nodeTrials = 0;          ///< trials of a node holding just those two states
    int fitTrials = 0;           ///< of them, left to fit the fPCA when a fold is held out
    std::string reason;          ///< why it cannot train (English); empty when trainable
};

/// Training needs two states, and at every node of the tree, in every fold of its split
/// selection, more trials than fPCA scores (p) to fit. The smallest node a tree can have holds
/// the two states with the fewest trials; the largest fold of a stratified k-fold split of its n
/// trials holds ceil(n / k) of them, leaving n - ceil(n / k). A plan below that fails to train
/// today ("only 2 trials left to fit 2 fPCA components").
PlanSizeVerdict checkPlanSize(const PlanSize& size);

} // namespace snapid
