// SPDX-License-Identifier: Apache-2.0
#include "SearchReport.h"

#include <cstdio>
#include <string>

namespace snapid::cli {

namespace {

std::string settingText(int p, double C, double gamma) {
    char line[96];
    std::snprintf(line, sizeof line, "p %d, C %g, gamma %g", p, C, gamma);
    return line;
}

} // namespace

void printSearch(std::ostream& out, const Model& model) {
    char line[200];
    for (const PhaseModel& pm : model.phases) {
        const std::string phase(phaseKey(pm.phase));
        if (pm.search) {
            const PhaseSearch& s = *pm.search;
            std::snprintf(line, sizeof line, "search %s (per %s): ", phase.c_str(),
                          std::string(searchScopeKey(s.scope)).c_str());
            out << line;
            if (s.foldSuccess.empty()) {
                out << "no held-out estimate (no outer fold could be trained)\n";
            } else {
                std::snprintf(line, sizeof line, "held-out success %.1f %% +- %.1f over %zu nested folds\n",
                              100 * s.success, 100 * s.spread, s.foldSuccess.size());
                out << line;
            }
            if (s.treeSetting) {
                out << "  tree: " << settingText(s.treeSetting->components, s.treeSetting->C, s.treeSetting->gamma);
                if (s.guard != SearchGuard::None && s.bestSetting)
                    out << " (guard " << searchGuardKey(s.guard) << "; best score at "
                        << settingText(s.bestSetting->components, s.bestSetting->C, s.bestSetting->gamma) << ")";
                out << "\n";
            } else {
                for (const TreeNode& n : pm.tree.nodes) {
                    if (n.isLeaf()) continue;
                    out << "  node " << n.id << ": "
                        << settingText(pm.fpcaOf(n).componentCount(), n.classifier.svm.C, n.classifier.svm.gamma) << "\n";
                }
            }
            if (s.walk == NodeWalk::Probability) out << "  walk: by probability (each node's side of P = 0.5)\n";
            if (s.walk == NodeWalk::SignElseProbability)
                out << "  walk: by sign where a node's held-out decisions separate it, else by probability\n";
        }
        for (const std::string& w : pm.trainingWarnings) out << "warning: " << w << "\n";
    }
}

nlohmann::json searchSummaryJson(const Model& model) {
    nlohmann::json phases = nlohmann::json::array();
    for (const PhaseModel& pm : model.phases) {
        nlohmann::json j = {{"phase", std::string(phaseKey(pm.phase))}, {"warnings", pm.trainingWarnings}};
        if (pm.search) {
            j["scope"] = std::string(searchScopeKey(pm.search->scope));
            j["held_out_success"] = pm.search->success;
            j["held_out_spread"] = pm.search->spread;
            j["fold_success"] = pm.search->foldSuccess;
            j["guard"] = std::string(searchGuardKey(pm.search->guard));
            j["walk"] = std::string(nodeWalkKey(pm.search->walk));
            nlohmann::json nodes = nlohmann::json::array();
            for (const TreeNode& n : pm.tree.nodes)
                if (!n.isLeaf())
                    nodes.push_back({{"node", n.id},
                                     {"components", pm.fpcaOf(n).componentCount()},
                                     {"C", n.classifier.svm.C},
                                     {"gamma", n.classifier.svm.gamma}});
            j["nodes"] = std::move(nodes);
        }
        phases.push_back(std::move(j));
    }
    return phases;
}

} // namespace snapid::cli
