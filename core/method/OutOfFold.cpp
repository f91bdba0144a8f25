// SPDX-License-Identifier: Apache-2.0
#include "method/OutOfFold.h"

#include "method/Error.h"
#include "method/Folds.h"
#include "method/Trainer.h"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace snapid {

namespace {

// The rows of `data` outside fold `fold` as training data of their own.
PhaseTrainingData foldTrainingData(const PhaseTrainingData& data, const std::vector<int>& foldOfRow, int fold) {
    PhaseTrainingData out;
    out.phase = data.phase;
    out.dtSeconds = data.dtSeconds;
    std::vector<Eigen::Index> rows;
    for (int r = 0; r < data.trialCount(); ++r)
        if (foldOfRow[static_cast<size_t>(r)] != fold) {
            rows.push_back(r);
            out.trialIds.push_back(data.trialIds[static_cast<size_t>(r)]);
            out.states.push_back(data.states[static_cast<size_t>(r)]);
        }
    for (size_t j = 0; j < data.curves.size(); ++j) {
        out.curves[j].resize(static_cast<Eigen::Index>(rows.size()), data.curves[j].cols());
        for (size_t i = 0; i < rows.size(); ++i) out.curves[j].row(static_cast<Eigen::Index>(i)) = data.curves[j].row(rows[i]);
    }
    return out;
}

Eigen::MatrixXd trialCurves(const PhaseTrainingData& data, int row) {
    Eigen::MatrixXd curves(data.curves[0].cols(), static_cast<Eigen::Index>(data.curves.size()));
    for (size_t j = 0; j < data.curves.size(); ++j) curves.col(static_cast<Eigen::Index>(j)) = data.curves[j].row(row).transpose();
    return curves;
}

} // namespace

void OutOfFoldPaths::drop(Phase phase) {
    phases.erase(phase);
    for (auto& t : trials) t.paths.erase(phase);
}

OutOfFoldPaths outOfFoldPaths(const Model& model, const Dataset& dataset, const TrainingSettings& settings,
                              const std::vector<Phase>& phases, const TrainingControl& control) {
    OutOfFoldPaths out;
    std::unordered_map<std::string, size_t> indexOf;
    std::vector<int> states;
    for (const Trial& t : dataset.trials) {
        if (!t.state || !t.hasPhase(Phase::Assembly)) continue;
        indexOf[t.id] = out.trials.size();
        out.trials.push_back({t.id, *t.state, 0, {}});
        states.push_back(*t.state);
    }
    if (out.trials.size() < 4)
        throw DataError("out-of-fold paths need at least 4 labelled trials, the dataset has " +
                        std::to_string(out.trials.size()));
    out.folds = std::clamp(settings.folds, 2, static_cast<int>(out.trials.size()));
    // Seeded apart from the nodes' folds (TreeBuilder) so that the two do not line up.
    const std::vector<int> foldOf = stratifiedFolds(states, out.folds, settings.seed ^ 0x5EEDF01DC0FFEEull);
    for (size_t i = 0; i < out.trials.size(); ++i) out.trials[i].fold = foldOf[i];

    for (Phase phase : phases) {
        const PhaseModel* pm = model.phase(phase);
        if (!pm) continue;
        out.phases.insert(phase);
        const PhaseTrainingData data = phaseTrainingData(dataset, phase, pm->tSpanSeconds, pm->rateHz);
        std::vector<int> foldOfRow(static_cast<size_t>(data.trialCount()));
        for (int r = 0; r < data.trialCount(); ++r)
            foldOfRow[static_cast<size_t>(r)] = out.trials[indexOf.at(data.trialIds[static_cast<size_t>(r)])].fold;
        for (int fold = 0; fold < out.folds; ++fold) {
            const PhaseTrainingData train = foldTrainingData(data, foldOfRow, fold);
            if (train.trialCount() == data.trialCount()) continue; // nobody of this phase held out
            if (std::set<int>(train.states.begin(), train.states.end()).size() < 2)
                throw DataError("phase " + std::string(phaseKey(phase)) + ", fold " + std::to_string(fold + 1) +
                                ": fewer than two states left to train on");
            const PhaseModel foldModel = trainPhase(train, pm->tSpanSeconds, settings, control, false);
            for (int r = 0; r < data.trialCount(); ++r)
                if (foldOfRow[static_cast<size_t>(r)] == fold)
                    out.trials[indexOf.at(data.trialIds[static_cast<size_t>(r)])].paths[phase] =
                        walkTree(foldModel, trialCurves(data, r));
        }
    }
    return out;
}

} // namespace snapid
