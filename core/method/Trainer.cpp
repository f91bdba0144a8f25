// SPDX-License-Identifier: Apache-2.0
#include "method/Trainer.h"

#include "method/BuildInfo.h"
#include "method/Error.h"
#include "method/HeldOutEstimate.h"
#include "method/SelfCalibration.h"
#include "method/State.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <set>

namespace snapid {

PhaseTrainingData phaseTrainingData(const Dataset& dataset, Phase phase, double tSpanSeconds,
                                    double rateHz) {
    PhaseTrainingData data;
    data.phase = phase;
    data.dtSeconds = 1.0 / rateHz;
    std::vector<Eigen::MatrixXd> perTrial;
    for (const Trial& trial : dataset.trials) {
        if (!trial.state || !trial.hasPhase(phase)) continue;
        const std::string where = "trial " + trial.id + ", phase " + std::string(phaseKey(phase));
        perTrial.push_back(resampleProfile(trial.phase(phase), tSpanSeconds, rateHz, where));
        data.trialIds.push_back(trial.id);
        data.states.push_back(*trial.state);
    }
    const int n = gridPointCount(tSpanSeconds, rateHz);
    for (int j = 0; j < kChannelCount; ++j) {
        auto& m = data.curves[static_cast<size_t>(j)];
        m.resize(static_cast<Eigen::Index>(perTrial.size()), n);
        for (size_t i = 0; i < perTrial.size(); ++i)
            m.row(static_cast<Eigen::Index>(i)) = perTrial[i].col(j).transpose();
    }
    return data;
}

double shortestPhaseSeconds(const Dataset& dataset, Phase phase) {
    double shortest = 0.0;
    bool any = false;
    for (const Trial& trial : dataset.trials) {
        if (!trial.state || !trial.hasPhase(phase)) continue;
        const double d = trial.phase(phase).durationSeconds();
        shortest = any ? std::min(shortest, d) : d;
        any = true;
    }
    return shortest;
}

double phaseTSpanSeconds(const Dataset& dataset, Phase phase, const TrainingSettings& settings) {
    if (phase == Phase::Assembly) return settings.tSpanSeconds;
    if (settings.probeTSpanSeconds) return *settings.probeTSpanSeconds;
    // The paper uses the whole probing phase (about 1.1 s): the shortest one sets the common
    // length, on the resampling grid and one sample period inside it. The margin is for the
    // recordings identified later: the same motion recorded again (another cell, an emulator, a
    // loaded host) starts and stops on other sample instants and can end up to about one sample
    // period earlier. Holding the last sample instead would feed the tree values never measured,
    // so the model asks for one sample less than the training probes hold.
    const double shortest = std::min(shortestPhaseSeconds(dataset, Phase::ProbePx),
                                     shortestPhaseSeconds(dataset, Phase::ProbeNx));
    const double period = 1.0 / settings.rateHz;
    const double onGrid = std::floor(shortest * settings.rateHz + 1e-9) / settings.rateHz;
    const double withMargin = std::floor((shortest - period) * settings.rateHz + 1e-9) / settings.rateHz;
    return withMargin > 0.0 ? withMargin : onGrid; // a probe of under two samples keeps no margin
}

PhaseModel trainPhase(const PhaseTrainingData& data, double tSpanSeconds, const TrainingSettings& settings,
                      const TrainingControl& control, bool nodeAccuracy,
                      const std::vector<TreeNode>* splits) {
    std::set<int> states(data.states.begin(), data.states.end());
    if (states.size() < 2)
        throw DataError("phase " + std::string(phaseKey(data.phase)) +
                        ": the labelled trials hold " + std::to_string(states.size()) +
                        " state(s); a tree needs at least two");
    PhaseModel pm;
    pm.phase = data.phase;
    pm.tSpanSeconds = tSpanSeconds;
    pm.rateHz = settings.rateHz;
    TreeBuilder builder(data, settings, control);
    builder.setNodeAccuracy(nodeAccuracy);
    pm.globalFpca = builder.globalFpca();
    pm.tree = splits ? builder.buildWithSplits(*splits) : builder.build();
    pm.trainingWarnings = builder.warnings();
    if (settings.search) {
        PhaseSearch search;
        search.scope = settings.searchScope;
        search.walk = settings.walk;
        search.treeSetting = builder.treeSetting();
        if (search.treeSetting) {
            search.guard = settings.searchGuard;
            search.bestSetting = builder.bestTreeSetting();
        }
        pm.search = std::move(search);
    }
    return pm;
}

Model trainModel(const Dataset& dataset, const TrainingSettings& settings,
                 const TrainingControl& control) {
    const auto started = std::chrono::steady_clock::now();
    Model model;
    model.settings = settings;
    std::vector<Phase> phases{Phase::Assembly};
    if (shortestPhaseSeconds(dataset, Phase::ProbePx) > 0 &&
        shortestPhaseSeconds(dataset, Phase::ProbeNx) > 0)
        phases = {Phase::Assembly, Phase::ProbePx, Phase::ProbeNx};
    int labelled = 0;
    for (const Trial& t : dataset.trials)
        if (t.state) ++labelled;
    if (labelled < 2)
        throw DataError("dataset '" + dataset.name + "': " + std::to_string(labelled) +
                        " labelled trial(s); training needs labelled trials (a \"state\" per trial)");
    for (Phase phase : phases) {
        const double tSpan = phaseTSpanSeconds(dataset, phase, settings);
        if (tSpan <= 0)
            throw DataError("phase " + std::string(phaseKey(phase)) + ": t_span must be positive");
        const PhaseTrainingData data = phaseTrainingData(dataset, phase, tSpan, settings.rateHz);
        model.phases.push_back(trainPhase(data, tSpan, settings, control));
    }
    if (model.phases.size() > 1 && !model.settings.probeTSpanSeconds)
        model.settings.probeTSpanSeconds = model.phases[1].tSpanSeconds;
    // The identification half of the self-calibration: calibrated trees, chosen thresholds/policy;
    // its out-of-fold trees (the search nested in each) also give each tree's held-out estimate.
    if (settings.search) {
        OutOfFoldPaths paths;
        selfCalibrate(model, dataset, control, &paths);
        addHeldOutEstimates(model, paths);
    }
    model.metadata.datasetName = dataset.name;
    model.metadata.datasetDigest = datasetDigest(dataset);
    model.metadata.trialCount = labelled;
    model.metadata.createdUtc = utcNowIso8601();
    model.metadata.snapidVersion = snapidVersionString();
    model.metadata.trainingSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return model;
}

std::string utcNowIso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

} // namespace snapid
