// SPDX-License-Identifier: Apache-2.0
#include "method/IdentificationSelection.h"

#include "method/Identifier.h"

namespace snapid {

std::vector<IdentifySettings> identificationCandidates() {
    const ProbePolicy policies[] = {ProbePolicy::WeakestNodeAccuracy, ProbePolicy::WeakestNodeScore,
                                    ProbePolicy::Fused};
    std::vector<IdentifySettings> out;
    IdentifySettings never;
    never.probabilityThreshold = 0.0;
    never.useModelChoice = false;
    out.push_back(never);
    IdentifySettings paper;
    paper.useModelChoice = false;
    out.push_back(paper);
    for (ProbePolicy policy : policies) {
        // 1.01: every trial probed.
        for (double t : {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 1.01}) {
            IdentifySettings s = never;
            s.probabilityThreshold = t;
            s.policy = policy;
            out.push_back(s);
        }
        for (double score : {0.1, 0.2, 0.5, 1.0})
            for (double accuracy : {0.0, 0.7, 0.8, 0.85, 0.9}) {
                IdentifySettings s = paper;
                s.scoreThreshold = score;
                s.accuracyThreshold = accuracy;
                s.policy = policy;
                out.push_back(s);
            }
    }
    return out;
}

HeldOutCounts heldOutCounts(const OutOfFoldPaths& paths, const IdentifySettings& settings,
                            std::vector<double>* foldRates) {
    HeldOutCounts c;
    std::vector<int> foldTrials(static_cast<size_t>(paths.folds), 0), foldRight(static_cast<size_t>(paths.folds), 0);
    for (const OutOfFoldTrial& t : paths.trials) {
        const auto a = t.paths.find(Phase::Assembly);
        if (a == t.paths.end()) continue;
        std::optional<PhasePath> px, nx;
        const auto pxIt = t.paths.find(Phase::ProbePx), nxIt = t.paths.find(Phase::ProbeNx);
        if (pxIt != t.paths.end() && nxIt != t.paths.end()) {
            px = pxIt->second;
            nx = nxIt->second;
        }
        const Decision d = decide(a->second, px, nx, settings);
        const bool assemblyOk = d.assemblyState == t.state, finalOk = d.state == t.state;
        ++c.trials;
        c.assemblyCorrect += assemblyOk;
        c.finalCorrect += finalOk;
        if (d.probed) {
            ++c.probed;
            c.improved += !assemblyOk && finalOk;
            c.deteriorated += assemblyOk && !finalOk;
        }
        if (t.fold >= 0 && t.fold < paths.folds) {
            ++foldTrials[static_cast<size_t>(t.fold)];
            foldRight[static_cast<size_t>(t.fold)] += finalOk;
        }
    }
    if (foldRates) {
        foldRates->clear();
        for (size_t k = 0; k < foldTrials.size(); ++k)
            if (foldTrials[k] > 0) foldRates->push_back(double(foldRight[k]) / foldTrials[k]);
    }
    return c;
}

IdentificationChoice selectIdentification(const OutOfFoldPaths& paths) {
    const std::vector<IdentifySettings> candidates = identificationCandidates();
    IdentificationChoice choice;
    choice.folds = paths.folds;
    choice.candidates = static_cast<int>(candidates.size());
    bool first = true;
    for (const IdentifySettings& s : candidates) {
        const HeldOutCounts c = heldOutCounts(paths, s);
        const bool better = c.finalCorrect > choice.chosen.finalCorrect ||
                            (c.finalCorrect == choice.chosen.finalCorrect && c.probed < choice.chosen.probed);
        if (first || better) {
            choice.settings = s;
            choice.chosen = c;
            first = false;
        }
    }
    IdentifySettings paper;
    paper.useModelChoice = false;
    choice.paper = heldOutCounts(paths, paper);
    heldOutCounts(paths, choice.settings, &choice.foldFinalRates);
    return choice;
}

} // namespace snapid
