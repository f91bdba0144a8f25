// SPDX-License-Identifier: Apache-2.0
#include "method/HeldOutEstimate.h"

#include <cmath>

namespace snapid {

void addHeldOutEstimates(Model& model, const OutOfFoldPaths& paths) {
    for (PhaseModel& pm : model.phases) {
        if (!pm.search) continue;
        PhaseSearch& s = *pm.search;
        s.foldSuccess.clear();
        s.success = s.spread = 0.0;
        if (!paths.phases.count(pm.phase)) {
            pm.trainingWarnings.push_back("phase " + std::string(phaseKey(pm.phase)) +
                                          ": no held-out estimate (the out-of-fold trees could not be trained)");
            continue;
        }
        for (int fold = 0; fold < paths.folds; ++fold) {
            int right = 0, total = 0;
            for (const OutOfFoldTrial& t : paths.trials) {
                if (t.fold != fold) continue;
                const auto it = t.paths.find(pm.phase);
                if (it == t.paths.end()) continue;
                ++total;
                right += it->second.state == t.state ? 1 : 0;
            }
            if (total > 0) s.foldSuccess.push_back(static_cast<double>(right) / total);
        }
        const double n = static_cast<double>(s.foldSuccess.size());
        if (n == 0) continue;
        for (double v : s.foldSuccess) s.success += v / n;
        double squares = 0.0;
        for (double v : s.foldSuccess) squares += (v - s.success) * (v - s.success);
        s.spread = n > 1 ? std::sqrt(squares / (n - 1)) : 0.0;
    }
}

} // namespace snapid
