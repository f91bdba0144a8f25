// SPDX-License-Identifier: Apache-2.0
// The nested held-out estimate of each tree (method.md, "Self-calibrating training"), read off
// the out-of-fold paths of the self-calibration: on each fold the whole training, the search
// included, saw only the other folds, and its tree walked the held-out trials.
#pragma once

#include "method/Model.h"
#include "method/OutOfFold.h"

namespace snapid {

/// Per phase of `model` that has a search block and out-of-fold paths: the share of each fold's
/// held-out trials whose leaf is their state, their mean and spread (n - 1) into model's
/// PhaseSearch. A phase without paths gets a training warning instead.
void addHeldOutEstimates(Model& model, const OutOfFoldPaths& paths);

} // namespace snapid
