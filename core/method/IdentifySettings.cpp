// SPDX-License-Identifier: Apache-2.0
#include "method/IdentifySettings.h"

#include <cstdio>

namespace snapid {

std::string_view probePolicyKey(ProbePolicy p) {
    switch (p) {
    case ProbePolicy::WeakestNodeAccuracy: return "weakest-node-accuracy";
    case ProbePolicy::WeakestNodeScore: return "weakest-node-score";
    case ProbePolicy::Fused: return "fused";
    }
    return "weakest-node-accuracy";
}

std::optional<ProbePolicy> probePolicyFromKey(std::string_view key) {
    if (key == "weakest-node-accuracy") return ProbePolicy::WeakestNodeAccuracy;
    if (key == "weakest-node-score") return ProbePolicy::WeakestNodeScore;
    if (key == "fused") return ProbePolicy::Fused;
    return std::nullopt;
}

std::string identifySettingsText(const IdentifySettings& s) {
    char text[160];
    if (s.probabilityThreshold && *s.probabilityThreshold <= 0.0) return "never probe (assembly only)";
    if (s.probabilityThreshold)
        std::snprintf(text, sizeof text, "probe when P(assembly leaf) < %.2f, policy %s", *s.probabilityThreshold,
                      std::string(probePolicyKey(s.policy)).c_str());
    else
        std::snprintf(text, sizeof text, "probe when |score| <= %.2f or accuracy <= %.2f, policy %s",
                      s.scoreThreshold, s.accuracyThreshold, std::string(probePolicyKey(s.policy)).c_str());
    return text;
}

} // namespace snapid
