#include "method/HeldOutEstimate.h"

#include "method/Error.h"
#include "method/Folds.h"
#include "method/Identifier.h"
#include "method/Trainer.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace snapid {

PhaseTrainingData selectTrials(const PhaseTrainingData& data, const std::vector<int>& rows) {
    PhaseTrainingData out;
    out.phase = data.phase;
    out.dtSeconds = data.dtSeconds;
    for (int r : rows) {
        out.trialIds.push_back(data.trialIds[static_cast<size_t>(r)]);
        out.states.push_back(data.states[static_cast<size_t>(r)]);
    }
    for (size_t j = 0; j < data.curves.size(); ++j) {
        out.curves[j].resize(static_cast<Eigen::Index>(rows.size()), data.curves[j].cols());
        for (size_t i = 0; i < rows.size(); ++i)
            out.curves[j].row(static_cast<Eigen::Index>(i)) = data.curves[j].row(rows[i]);
    }
    return out;
}

Eigen::MatrixXd trialCurves(const PhaseTrainingData& data, int row) {
    Eigen::MatrixXd c(data.curves[0].cols(), static_cast<Eigen::Index>(data.curves.size()));
    for (size_t j = 0; j < data.curves.size(); ++j)
        c.col(static_cast<Eigen::Index>(j)) = data.curves[j].row(row).transpose();
    return c;
}

std::vector<OuterFoldTree> outerFoldTrees(const PhaseTrainingData& data, double tSpanSeconds,
                                          const TrainingSettings& settings, const TrainingControl& control,
                                          std::vector<std::string>& warnings) {
    // Its own seed, so that the outer folds never coincide with a node's selection folds.
    const uint64_t seed = settings.seed ^ 0xD1B54A32D192ED03ull;
    const std::vector<int> foldOf = stratifiedFolds(data.states, settings.estimateFolds, seed);
    const int k = data.trialCount() == 0 ? 0 : *std::max_element(foldOf.begin(), foldOf.end()) + 1;
    TrainingControl quiet;
    quiet.threads = control.threads;
    quiet.cancel = control.cancel;
    std::vector<OuterFoldTree> out;
    for (int fold = 0; fold < k; ++fold) {
        std::vector<int> train, test;
        for (int i = 0; i < data.trialCount(); ++i) (foldOf[static_cast<size_t>(i)] == fold ? test : train).push_back(i);
        const PhaseTrainingData part = selectTrials(data, train);
        const std::set<int> states(part.states.begin(), part.states.end());
        const std::string at = "phase " + std::string(phaseKey(data.phase)) + ", held-out estimate, fold " +
                               std::to_string(fold + 1) + " of " + std::to_string(k) + ": ";
        if (states.size() < 2 || part.trialCount() < 2) {
            warnings.push_back(at + "fewer than two states to train on; fold left out");
            continue;
        }
        try {
            out.push_back({test, growPhase(part, tSpanSeconds, settings, quiet, false)});
        } catch (const DataError& e) {
            warnings.push_back(at + e.what() + "; fold left out");
        }
    }
    return out;
}

PhaseSearch heldOutSuccess(const std::vector<OuterFoldTree>& folds, const PhaseTrainingData& data) {
    PhaseSearch s;
    for (const OuterFoldTree& f : folds) {
        if (f.heldOutRows.empty()) continue;
        int right = 0;
        for (int r : f.heldOutRows)
            if (walkTree(f.model, trialCurves(data, r)).state == data.states[static_cast<size_t>(r)]) ++right;
        s.foldSuccess.push_back(static_cast<double>(right) / static_cast<double>(f.heldOutRows.size()));
    }
    const double n = static_cast<double>(s.foldSuccess.size());
    if (n == 0) return s;
    for (double v : s.foldSuccess) s.success += v / n;
    double squares = 0.0;
    for (double v : s.foldSuccess) squares += (v - s.success) * (v - s.success);
    s.spread = n > 1 ? std::sqrt(squares / (n - 1)) : 0.0;
    return s;
}

} // namespace snapid
