// SPDX-License-Identifier: Apache-2.0
#include "method/Evaluation.h"

#include "method/Error.h"
#include "method/Folds.h"
#include "method/Parallel.h"
#include "method/SelfCalibration.h"
#include "method/Trainer.h"

#include <algorithm>
#include <cmath>

namespace snapid {

void ConfusionMatrix::add(int trueState, int predicted) {
    if (trueState >= 1 && trueState <= 9 && predicted >= 1 && predicted <= 9)
        ++counts[static_cast<size_t>(trueState - 1)][static_cast<size_t>(predicted - 1)];
}

namespace {

bool sameOffset(const std::optional<Offset>& a, const std::optional<Offset>& b) {
    if (!a || !b) return !a && !b;
    return std::abs(a->dx_mm - b->dx_mm) < 1e-9 && std::abs(a->dtheta_z_deg - b->dtheta_z_deg) < 1e-9;
}

} // namespace

EvaluationReport evaluateModel(const Model& model, const Dataset& dataset,
                               const IdentifySettings& settings, int threads,
                               const std::atomic<bool>* cancel) {
    std::vector<TrialResult> results(dataset.trials.size());
    parallelFor(static_cast<int>(dataset.trials.size()), threads, [&](int i) {
        const Trial& trial = dataset.trials[static_cast<size_t>(i)];
        TrialResult& r = results[static_cast<size_t>(i)];
        r.id = trial.id;
        r.trueState = trial.state;
        r.offset = trial.offset;
        r.decision = identifyTrial(model, trial.phases, settings, trial.id);
    }, cancel);
    return scoreTrials(std::move(results));
}

std::vector<TreeReliability> treeReliability(const Model& model, const Dataset& dataset, int threads,
                                             const std::atomic<bool>* cancel) {
    std::vector<TreeReliability> out;
    for (const PhaseModel& pm : model.phases) {
        PhaseModel raw = pm;
        raw.calibration.reset();
        std::vector<const Trial*> trials;
        for (const Trial& t : dataset.trials)
            if (t.state && t.hasPhase(pm.phase)) trials.push_back(&t);
        std::vector<StateDistribution> rawP(trials.size()), calP(trials.size());
        std::vector<int> truth(trials.size());
        parallelFor(static_cast<int>(trials.size()), threads, [&](int i) {
            const Trial& t = *trials[static_cast<size_t>(i)];
            const std::string where = "trial " + t.id + ", phase " + std::string(phaseKey(pm.phase));
            rawP[static_cast<size_t>(i)] = identifyPhase(raw, t.phase(pm.phase), where).probabilities;
            calP[static_cast<size_t>(i)] = pm.calibration ? calibrated(rawP[static_cast<size_t>(i)], pm.tree.root().states,
                                                                       pm.calibration->parameters)
                                                          : rawP[static_cast<size_t>(i)];
            truth[static_cast<size_t>(i)] = *t.state;
        }, cancel);
        out.push_back({pm.phase, pm.calibration.has_value(), reliabilityOf(rawP, truth), reliabilityOf(calP, truth)});
    }
    return out;
}

EvaluationReport scoreTrials(std::vector<TrialResult> trials) {
    EvaluationReport report;
    report.trials = std::move(trials);
    auto& rates = report.rates;
    for (const TrialResult& r : report.trials) {
        if (!r.trueState) continue;
        const int truth = *r.trueState;
        const Decision& d = r.decision;
        ++rates.trials;
        const bool assemblyOk = d.assemblyState == truth;
        const bool combinedOk = d.state == truth;
        rates.assemblyCorrect += assemblyOk;
        rates.combinedCorrect += combinedOk;
        if (d.probed) {
            ++rates.probed;
            rates.improved += !assemblyOk && combinedOk;
            rates.deteriorated += assemblyOk && !combinedOk;
        }
        const bool hasProbing = d.probingState.has_value();
        if (hasProbing) {
            ++rates.probingTrials;
            rates.probingOnlyCorrect += *d.probingState == truth;
        }
        report.assemblyConfusion.add(truth, d.assemblyState);
        report.combinedConfusion.add(truth, d.state);

        OffsetRow* row = nullptr;
        for (auto& existing : report.perOffset)
            if (existing.state == truth && sameOffset(existing.offset, r.offset)) row = &existing;
        if (!row) {
            report.perOffset.push_back({truth, r.offset, 0, 0, 0, 0, 0});
            row = &report.perOffset.back();
        }
        ++row->trials;
        row->assemblyCorrect += assemblyOk;
        row->combinedCorrect += combinedOk;
        if (hasProbing) {
            ++row->probingTrials;
            row->probingOnlyCorrect += *d.probingState == truth;
        }
    }
    return report;
}

std::vector<SweepPoint> sweepTSpan(const Dataset& train, const Dataset& valid,
                                   const std::vector<double>& tSpans,
                                   const TrainingSettings& settings,
                                   const IdentifySettings& identify,
                                   const TrainingControl& control) {
    std::vector<SweepPoint> sweep;
    std::optional<Model> first;
    OutOfFoldPaths outOfFold; // the probing trees' out-of-fold paths, shared like the trees
    for (double tSpan : tSpans) {
        TrainingSettings s = settings;
        s.tSpanSeconds = tSpan;
        SweepPoint point;
        point.tSpanSeconds = tSpan;
        if (!first) {
            point.model = trainModel(train, s, control);
            first = point.model;
        } else {
            // Only the assembly tree depends on t_span; the probing trees are shared.
            point.model = *first;
            point.model.settings.tSpanSeconds = tSpan;
            const PhaseTrainingData data =
                phaseTrainingData(train, Phase::Assembly, tSpan, s.rateHz);
            *point.model.phase(Phase::Assembly) = trainPhase(data, tSpan, s, control);
            if (s.search) {
                // The new assembly tree gets its own calibration and identification rules.
                outOfFold.drop(Phase::Assembly);
                selfCalibrate(point.model, train, control, &outOfFold);
            }
        }
        point.report = evaluateModel(point.model, valid, identify, control.threads, control.cancel);
        sweep.push_back(std::move(point));
    }
    return sweep;
}

std::vector<SweepPoint> sweepAssemblyTSpan(const Dataset& train, const Dataset& valid,
                                           const std::vector<double>& tSpans,
                                           const TrainingSettings& settings,
                                           const TrainingControl& control,
                                           const std::function<void(size_t index)>& beforeEach) {
    std::vector<SweepPoint> sweep;
    for (size_t i = 0; i < tSpans.size(); ++i) {
        if (beforeEach) beforeEach(i);
        const double tSpan = tSpans[i];
        SweepPoint point;
        point.tSpanSeconds = tSpan;
        point.model.settings = settings;
        point.model.settings.tSpanSeconds = tSpan;
        const PhaseTrainingData data = phaseTrainingData(train, Phase::Assembly, tSpan, settings.rateHz);
        point.model.phases.push_back(trainPhase(data, tSpan, point.model.settings, control));
        point.report = evaluateModel(point.model, valid, IdentifySettings{}, control.threads, control.cancel);
        sweep.push_back(std::move(point));
    }
    return sweep;
}

std::vector<double> recommendationTSpanGrid(const Dataset& train) {
    constexpr double kFirst_s = 0.5, kStep_s = 0.25, kLast_s = 4.0;
    const double longest_s = std::min(kLast_s, shortestPhaseSeconds(train, Phase::Assembly));
    std::vector<double> tSpans;
    for (double t = kFirst_s; t <= longest_s + 1e-9; t += kStep_s) tSpans.push_back(t);
    if (tSpans.empty()) throw DataError("the assembly profiles of '" + train.name + "' are shorter than 0.5 s");
    return tSpans;
}

HalfSplit splitLabelledInHalves(const Dataset& data, uint64_t seed) {
    std::vector<const Trial*> labelled;
    std::vector<int> states;
    for (const Trial& t : data.trials)
        if (t.state) {
            labelled.push_back(&t);
            states.push_back(*t.state);
        }
    const std::vector<int> half = stratifiedFolds(states, 2, seed);
    HalfSplit split;
    split.train.name = data.name + " (half)";
    split.valid.name = data.name + " (held-out half)";
    for (size_t i = 0; i < labelled.size(); ++i) (half[i] == 0 ? split.train : split.valid).trials.push_back(*labelled[i]);
    return split;
}

std::optional<double> recommendTSpan(const std::vector<SweepPoint>& sweep, double target) {
    std::optional<double> best;
    for (const auto& p : sweep)
        if (p.report.rates.assemblyRate() + 1e-12 >= target && (!best || p.tSpanSeconds < *best))
            best = p.tSpanSeconds;
    return best;
}

} // namespace snapid
