// SPDX-License-Identifier: Apache-2.0
#include "method/SelfCalibration.h"

#include "method/Error.h"
#include "method/IdentificationSelection.h"

namespace snapid {

namespace {

// The phases of `model` that `cache` lacks, computed and merged in.
void fillCache(OutOfFoldPaths& cache, const Model& model, const Dataset& dataset, const TrainingControl& control) {
    std::vector<Phase> missing;
    for (const PhaseModel& pm : model.phases)
        if (!cache.phases.count(pm.phase)) missing.push_back(pm.phase);
    if (missing.empty()) return;
    OutOfFoldPaths fresh = outOfFoldPaths(model, dataset, model.settings, missing, control);
    if (cache.phases.empty()) {
        cache = std::move(fresh);
        return;
    }
    // The same labelled trials and folds (the same dataset and seed): merge phase by phase.
    for (size_t i = 0; i < fresh.trials.size(); ++i)
        for (auto& [phase, path] : fresh.trials[i].paths) cache.trials[i].paths[phase] = std::move(path);
    cache.phases.insert(fresh.phases.begin(), fresh.phases.end());
}

} // namespace

OutOfFoldPaths calibratedPaths(const OutOfFoldPaths& paths, const Model& model) {
    OutOfFoldPaths out = paths;
    for (auto& t : out.trials)
        for (auto& [phase, path] : t.paths) {
            const PhaseModel* pm = model.phase(phase);
            if (!pm || !pm->calibration || path.calibrated) continue;
            path.probabilities = calibrated(path.probabilities, pm->tree.root().states, pm->calibration->parameters);
            path.calibrated = true;
        }
    return out;
}

void selfCalibrate(Model& model, const Dataset& dataset, const TrainingControl& control, OutOfFoldPaths* cache) {
    PhaseModel* assembly = model.phase(Phase::Assembly);
    if (!assembly) return;
    OutOfFoldPaths local;
    OutOfFoldPaths& paths = cache ? *cache : local;
    try {
        fillCache(paths, model, dataset, control);
    } catch (const DataError& e) {
        for (PhaseModel& pm : model.phases) pm.calibration.reset();
        IdentificationChoice skipped;
        skipped.settings.useModelChoice = false;
        skipped.note = std::string("not self-calibrated (the paper's fixed rule applies): ") + e.what();
        assembly->identification = skipped;
        return;
    }
    for (PhaseModel& pm : model.phases) {
        std::vector<StateDistribution> raw;
        std::vector<int> truth;
        for (const auto& t : paths.trials)
            if (auto it = t.paths.find(pm.phase); it != t.paths.end()) {
                raw.push_back(it->second.probabilities);
                truth.push_back(t.state);
            }
        pm.calibration = calibrateTree(raw, truth, pm.tree.root().states, paths.folds);
    }
    assembly->identification = selectIdentification(calibratedPaths(paths, model));
}

} // namespace snapid
