// SPDX-License-Identifier: Apache-2.0
#include "TextReport.h"

#include "method/Channel.h"
#include "method/State.h"

#include <cstdio>

namespace snapid::cli {

std::string percent(int num, int den) {
    if (den == 0) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * num / den);
    return buf;
}

std::string statesText(const std::vector<int>& states) {
    std::string s = "{";
    for (size_t i = 0; i < states.size(); ++i) s += (i ? "," : "") + std::to_string(states[i]);
    return s + "}";
}

void printTree(std::ostream& out, const PhaseModel& pm) {
    char line[256];
    std::snprintf(line, sizeof line, "phase %s: t_span %.2f s, %d trials, %d internal nodes\n",
                  std::string(phaseKey(pm.phase)).c_str(), pm.tSpanSeconds,
                  pm.tree.nodes.empty() ? 0 : pm.tree.root().sampleCount(), pm.tree.internalNodeCount());
    out << line;
    std::snprintf(line, sizeof line, "  %-4s %-4s %-22s %-22s %9s %9s %5s  %s\n", "node", "comp",
                  "positive states", "negative states", "LOO eq.1", "balanced", "n", "children");
    out << line;
    for (const auto& n : pm.tree.nodes) {
        if (n.isLeaf()) continue;
        std::snprintf(line, sizeof line, "  %-4d %-4s %-22s %-22s %8.1f%% %8.1f%% %5d  %d, %d\n", n.id,
                      std::string(channelInfo(n.component).label).c_str(), statesText(n.positiveStates).c_str(),
                      statesText(n.negativeStates).c_str(), 100 * n.looAccuracy, 100 * n.looBalancedAccuracy,
                      n.sampleCount(), n.positiveChild, n.negativeChild);
        out << line;
    }
    out << "  leaves:";
    for (const auto& n : pm.tree.nodes)
        if (n.isLeaf()) out << " " << n.id << "=" << n.leafState();
    out << "\n";
}

void printRates(std::ostream& out, const SuccessRates& r) {
    out << "success rates over " << r.trials << " labelled trials:\n"
        << "  assembly only:                        " << r.assemblyCorrect << "/" << r.trials << "  "
        << percent(r.assemblyCorrect, r.trials) << "\n"
        << "  probing only:                         " << r.probingOnlyCorrect << "/" << r.probingTrials << "  "
        << percent(r.probingOnlyCorrect, r.probingTrials) << "\n"
        << "  probing after an uncertain assembly:  " << r.combinedCorrect << "/" << r.trials << "  "
        << percent(r.combinedCorrect, r.trials) << "  (probed " << r.probed << ", improved " << r.improved
        << ", deteriorated " << r.deteriorated << ")\n";
}

void printConfusion(std::ostream& out, const ConfusionMatrix& c, const char* title) {
    out << title << " (rows: true state, columns: identified state)\n      ";
    for (int s = 1; s <= 9; ++s) out << "    " << s;
    out << "\n";
    for (int t = 1; t <= 9; ++t) {
        int rowSum = 0;
        for (int p = 0; p < 9; ++p) rowSum += c.counts[static_cast<size_t>(t - 1)][static_cast<size_t>(p)];
        if (rowSum == 0) continue;
        char buf[16];
        std::snprintf(buf, sizeof buf, "  %3d ", t);
        out << buf;
        for (int p = 1; p <= 9; ++p) {
            std::snprintf(buf, sizeof buf, "%5d", c.counts[static_cast<size_t>(t - 1)][static_cast<size_t>(p - 1)]);
            out << buf;
        }
        out << "\n";
    }
}

void printPerOffset(std::ostream& out, const std::vector<OffsetRow>& rows) {
    auto fixed2 = [](double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.2f", v);
        return std::string(b);
    };
    char line[200];
    std::snprintf(line, sizeof line, "  %-5s %8s %10s %6s %10s %10s %12s\n", "state", "dx mm", "dth deg",
                  "trials", "assembly", "probing", "after uncert.");
    out << line;
    for (const auto& r : rows) {
        std::snprintf(line, sizeof line, "  (%d)   %8s %10s %6d %10s %10s %12s\n", r.state,
                      r.offset ? fixed2(r.offset->dx_mm).c_str() : "-",
                      r.offset ? fixed2(r.offset->dtheta_z_deg).c_str() : "-", r.trials,
                      percent(r.assemblyCorrect, r.trials).c_str(),
                      percent(r.probingOnlyCorrect, r.probingTrials).c_str(),
                      percent(r.combinedCorrect, r.trials).c_str());
        out << line;
    }
}

} // namespace snapid::cli
