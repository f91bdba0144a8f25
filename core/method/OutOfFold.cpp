// SPDX-License-Identifier: Apache-2.0
#include "method/OutOfFold.h"

#include "method/Error.h"
#include "method/Folds.h"
#include "method/Parallel.h"
#include "method/Trainer.h"

#include <algorithm>
#include <exception>
#include <mutex>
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

// One phase's training data and the out-of-fold fold of each of its rows.
struct PhaseRows {
    Phase phase;
    double tSpanSeconds, rateHz;
    PhaseTrainingData data;
    std::vector<int> foldOfRow;
    const std::vector<TreeNode>* splits = nullptr; ///< the splits imposed on the fold trees, if any
};

// The tree of `pr.phase` trained without fold `fold`, walked by that fold's trials:
// (trial index, path) pairs, none when the phase has no trial in the fold.
std::vector<std::pair<size_t, PhasePath>> heldOutPaths(const PhaseRows& pr, int fold, const TrainingSettings& settings,
                                                       const TrainingControl& control,
                                                       const std::unordered_map<std::string, size_t>& indexOf) {
    std::vector<std::pair<size_t, PhasePath>> paths;
    const PhaseTrainingData train = foldTrainingData(pr.data, pr.foldOfRow, fold);
    if (train.trialCount() == pr.data.trialCount()) return paths; // nobody of this phase held out
    if (std::set<int>(train.states.begin(), train.states.end()).size() < 2)
        throw DataError("phase " + std::string(phaseKey(pr.phase)) + ", fold " + std::to_string(fold + 1) +
                        ": fewer than two states left to train on");
    const PhaseModel foldModel = trainPhase(train, pr.tSpanSeconds, settings, control, false, pr.splits);
    for (int r = 0; r < pr.data.trialCount(); ++r)
        if (pr.foldOfRow[static_cast<size_t>(r)] == fold)
            paths.emplace_back(indexOf.at(pr.data.trialIds[static_cast<size_t>(r)]),
                               walkTree(foldModel, trialCurves(pr.data, r)));
    return paths;
}

} // namespace

void OutOfFoldPaths::drop(Phase phase) {
    phases.erase(phase);
    for (auto& t : trials) t.paths.erase(phase);
}

OutOfFoldPaths outOfFoldPaths(const Model& model, const Dataset& dataset, const TrainingSettings& settings,
                              const std::vector<Phase>& phases, const TrainingControl& control,
                              const std::map<Phase, std::vector<TreeNode>>& imposed) {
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

    // One task per (phase, fold): whole trainings side by side, so that the serial parts of one
    // (small nodes, the node classifiers) overlap with the others. Each task writes only its own
    // slot, and the first error in task order is the one reported: the result and the message
    // are those of the tasks run one after the other, for any thread count.
    std::vector<PhaseRows> phaseRows;
    for (Phase phase : phases) {
        const PhaseModel* pm = model.phase(phase);
        if (!pm) continue;
        out.phases.insert(phase);
        PhaseRows pr{phase, pm->tSpanSeconds, pm->rateHz, phaseTrainingData(dataset, phase, pm->tSpanSeconds, pm->rateHz), {}};
        for (int r = 0; r < pr.data.trialCount(); ++r)
            pr.foldOfRow.push_back(out.trials[indexOf.at(pr.data.trialIds[static_cast<size_t>(r)])].fold);
        if (auto it = imposed.find(phase); it != imposed.end()) pr.splits = &it->second;
        phaseRows.push_back(std::move(pr));
    }
    struct TaskResult {
        std::vector<std::pair<size_t, PhasePath>> paths; // (trial index, path)
        std::exception_ptr error;
    };
    const int tasks = static_cast<int>(phaseRows.size()) * out.folds;
    std::vector<TaskResult> results(static_cast<size_t>(tasks));
    TrainingControl inner = control;
    inner.threads = std::max(1, resolveThreadCount(control.threads) / std::max(1, tasks));
    std::mutex progressMutex;
    if (control.onProgress)
        inner.onProgress = [&](const TrainingProgress& p) {
            std::lock_guard lock(progressMutex);
            control.onProgress(p);
        };
    parallelFor(tasks, control.threads, [&](int task) {
        const PhaseRows& pr = phaseRows[static_cast<size_t>(task / out.folds)];
        const int fold = task % out.folds;
        TaskResult& result = results[static_cast<size_t>(task)];
        try {
            result.paths = heldOutPaths(pr, fold, settings, inner, indexOf);
        } catch (...) {
            result.error = std::current_exception();
        }
    }, control.cancel);
    for (const TaskResult& result : results)
        if (result.error) std::rethrow_exception(result.error);
    for (int task = 0; task < tasks; ++task)
        for (auto& [trial, path] : results[static_cast<size_t>(task)].paths)
            out.trials[trial].paths[phaseRows[static_cast<size_t>(task / out.folds)].phase] = std::move(path);
    return out;
}

} // namespace snapid
