// SPDX-License-Identifier: Apache-2.0
// "Suggest more": after a first campaign and a first model, the start offsets worth collecting
// next — where the model is least sure of its trials (small margins, disagreeing phases,
// wrong decisions) and where the success boundary is sparsely covered.
#pragma once

#include "method/Dataset.h"
#include "method/Identifier.h"
#include "method/Model.h"

#include <string>
#include <vector>

namespace snapid {

struct OffsetSuggestionSettings {
    int count = 12;                   ///< offsets to propose
    double rangeX_mm = 2.0;           ///< candidates in [-range, range] ...
    double rangeTheta_deg = 2.0;
    double candidateStepX_mm = 0.25;  ///< ... on this grid (half the paper's step)
    double candidateStepTheta_deg = 0.25;
    /// One unit of distance in the offset plane: the paper's grid step. Neighbours count with a
    /// Gaussian weight of one unit's width.
    double unitX_mm = 0.5;
    double unitTheta_deg = 0.5;
    /// Proposals keep at least this far (units) from each other, so they spread.
    double minSeparation = 0.7;
    /// How much a sparsely covered stretch of the success boundary counts against uncertainty.
    double boundaryWeight = 0.5;
    IdentifySettings identify;
};

/// How unsure the model is about one recorded trial, in [0, 2.5].
struct TrialUncertainty {
    std::string id;
    Offset offset;
    double margin = 0.0;     ///< 2 (1 - p) of the least sure assembly node: 0 sure, 1 a coin toss
    bool wrong = false;      ///< the decision differs from the label
    bool disagree = false;   ///< probing ran and chose another state than the assembly tree
    double value() const { return margin + (wrong ? 1.0 : 0.0) + (disagree ? 0.5 : 0.0); }
};

struct SuggestedOffset {
    Offset offset;
    double score = 0.0;          ///< what ranked it (higher: more worth collecting)
    double uncertainty = 0.0;    ///< the weighted uncertainty of the trials around it
    double boundary = 0.0;       ///< > 0 near the success boundary where trials are sparse
    std::string reason;          ///< one line for the user
};

/// The uncertainty of each labelled trial of `dataset` that has an offset (identified with
/// `model`, probing when the assembly is uncertain, as online).
std::vector<TrialUncertainty> trialUncertainties(const Model& model, const Dataset& dataset,
                                                 const IdentifySettings& settings = {});

/// Throws std::invalid_argument for a non-positive step, unit or count, a negative or non-finite
/// range, or a range / step giving more than 2001 candidates on an axis.
void checkSuggestionSettings(const OffsetSuggestionSettings& settings);

/// Up to settings.count offsets, best first. Throws DataError when `dataset` has no labelled
/// trial with an offset, std::invalid_argument for a non-positive step, unit or count.
std::vector<SuggestedOffset> suggestOffsets(const Model& model, const Dataset& dataset,
                                            const OffsetSuggestionSettings& settings = {});

/// The same ranking from uncertainties already computed (for tests and the Studio's preview).
std::vector<SuggestedOffset> rankOffsets(const std::vector<TrialUncertainty>& trials,
                                         const std::vector<std::pair<Offset, int>>& labelledOffsets,
                                         const OffsetSuggestionSettings& settings = {});

} // namespace snapid
