// SPDX-License-Identifier: Apache-2.0
// Choosing the identification rules on out-of-fold decisions (method.md, section 14): the
// uncertainty trigger and the probing policy that maximise the final decision's held-out success,
// "never probe" always among them, so the choice is never worse than the assembly alone there.
#pragma once

#include "method/IdentifySettings.h"
#include "method/OutOfFold.h"

#include <vector>

namespace snapid {

/// The settings compared, "never probe" first, then the paper's fixed rule: probability
/// thresholds on the calibrated assembly leaf and a grid of the paper's two thresholds, each with
/// the three policies. All have useModelChoice false.
std::vector<IdentifySettings> identificationCandidates();

/// The decisions under `settings` of every trial of `paths` (its assembly path; the probing
/// paths where it has both), counted; `foldRates` (may be null) gets the final success per fold.
HeldOutCounts heldOutCounts(const OutOfFoldPaths& paths, const IdentifySettings& settings,
                            std::vector<double>* foldRates = nullptr);

/// The candidate with the most right final decisions on `paths` (their probabilities as the
/// model's calibrated trees would give them); ties go to the earlier candidate among those that
/// probe least, so "never probe" wins every tie with it.
IdentificationChoice selectIdentification(const OutOfFoldPaths& paths);

} // namespace snapid
