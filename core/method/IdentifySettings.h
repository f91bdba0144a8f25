// SPDX-License-Identifier: Apache-2.0
// The online rules' settings (method.md, section 10): when an assembly is uncertain and how the
// probing results are used; and the record of the settings training chose for a model.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snapid {

enum class ProbePolicy {
    WeakestNodeAccuracy, ///< the English text: the result whose weakest visited node is most accurate
    WeakestNodeScore,    ///< the Japanese draft: the direction whose smallest |score| is largest
    Fused,               ///< the state best supported by all three trees (sum of calibrated log-probabilities)
};

/// "weakest-node-accuracy" | "weakest-node-score" | "fused"
std::string_view probePolicyKey(ProbePolicy p);
std::optional<ProbePolicy> probePolicyFromKey(std::string_view key);

struct IdentifySettings {
    double scoreThreshold = 0.2;     ///< |decision value| at or below it is uncertain
    double accuracyThreshold = 0.85; ///< a visited node's LOO eq. (1) at or below it is uncertain
    /// When set, replaces the two thresholds: the assembly is uncertain when the (calibrated)
    /// probability of its leaf is below it; 0 never probes.
    std::optional<double> probabilityThreshold;
    ProbePolicy policy = ProbePolicy::WeakestNodeAccuracy;
    /// Use the settings chosen at training (IdentificationChoice) when the model has them;
    /// false keeps exactly the values above (the paper's fixed rule by default).
    bool useModelChoice = true;
};

/// "p < 0.60, fused" or "|score| <= 0.2 or accuracy <= 0.85, weakest-node-accuracy"; "never probe".
std::string identifySettingsText(const IdentifySettings& s);

/// Counts of decisions made on held-out (out-of-fold) paths of the training set.
struct HeldOutCounts {
    int trials = 0;
    int assemblyCorrect = 0;
    int finalCorrect = 0;
    int probed = 0;
    int improved = 0;
    int deteriorated = 0;

    double assemblyRate() const { return trials ? double(assemblyCorrect) / trials : 0.0; }
    double finalRate() const { return trials ? double(finalCorrect) / trials : 0.0; }
};

/// What self-calibrating training chose for the identification rules, and why (method.md, 14).
struct IdentificationChoice {
    IdentifySettings settings;          ///< the chosen trigger and policy (useModelChoice false)
    int folds = 0;                      ///< of the out-of-fold decisions
    int candidates = 0;                 ///< settings compared
    HeldOutCounts chosen;               ///< out-of-fold decisions under `settings`
    HeldOutCounts paper;                ///< the same paths under the paper's fixed rule
    std::vector<double> foldFinalRates; ///< final success of `settings` per fold (its spread)
    std::string note;                   ///< non-empty: the selection did not run, and why

    bool applies() const { return note.empty(); }
};

} // namespace snapid
