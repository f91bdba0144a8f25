// SPDX-License-Identifier: Apache-2.0
// The paper's rates from decisions: assembly only, probing only, probing after an uncertain
// assembly (with improved/deteriorated), confusion matrices, per-offset rows, t_span advice (its
// grid and the half split when there is no validation dataset).
#include "SyntheticData.h"

#include "method/Error.h"
#include "method/Evaluation.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QTest>

#include <map>
#include <set>

using namespace snapid;

namespace {

TrialResult result(const std::string& id, int truth, int assembly, std::optional<int> probing, bool probed,
                   Offset offset) {
    TrialResult r;
    r.id = id;
    r.trueState = truth;
    r.offset = offset;
    r.decision.assemblyState = assembly;
    r.decision.probingState = probing;
    r.decision.probed = probed;
    r.decision.uncertain = probed;
    r.decision.state = probed && probing ? *probing : assembly;
    return r;
}

// One phase as its model-file JSON text (to compare trees).
std::string modelToJsonText(const PhaseModel& pm) {
    Model m;
    m.phases = {pm};
    return modelToJson(m)["phases"][0].dump();
}

} // namespace

class TestEvaluation : public QObject {
    Q_OBJECT
private slots:
    void ratesCountEachTable() {
        std::vector<TrialResult> trials{
            result("a", 1, 1, 1, false, {0, 0}),   // right, right
            result("b", 1, 1, 2, false, {0, 0}),   // right, probing wrong but unused
            result("c", 2, 3, 2, true, {2, 0}),    // improved by probing
            result("d", 2, 2, 3, true, {2, 0}),    // deteriorated by probing
            result("e", 7, 7, 7, true, {1.5, -1.5}), // probed, stays right
            result("f", 7, 6, std::nullopt, false, {1.5, -1.5}), // no probing data, wrong
        };
        TrialResult unlabelled = result("g", 1, 1, 1, false, {0, 0});
        unlabelled.trueState.reset();
        trials.push_back(unlabelled);
        const EvaluationReport r = scoreTrials(trials);
        QCOMPARE(r.trials.size(), size_t(7));
        QCOMPARE(r.rates.trials, 6);
        QCOMPARE(r.rates.assemblyCorrect, 4);  // a b d e
        QCOMPARE(r.rates.probingTrials, 5);
        QCOMPARE(r.rates.probingOnlyCorrect, 3); // a c e
        QCOMPARE(r.rates.combinedCorrect, 4);  // a b c e
        QCOMPARE(r.rates.probed, 3);
        QCOMPARE(r.rates.improved, 1);
        QCOMPARE(r.rates.deteriorated, 1);
        QCOMPARE(r.rates.assemblyRate(), 4.0 / 6.0);
        QCOMPARE(r.rates.probingOnlyRate(), 3.0 / 5.0);
        QCOMPARE(r.assemblyConfusion.counts[1][2], 1); // true 2 identified 3 (trial c)
        QCOMPARE(r.combinedConfusion.counts[1][2], 1); // trial d after probing
        QCOMPARE(r.combinedConfusion.counts[6][5], 1); // trial f: 7 as 6
        QCOMPARE(r.perOffset.size(), size_t(3));
        QCOMPARE(r.perOffset[1].state, 2);
        QCOMPARE(r.perOffset[1].trials, 2);
        QCOMPARE(r.perOffset[1].combinedCorrect, 1);
        QCOMPARE(r.perOffset[2].probingTrials, 1);
    }

    // guards: a sweep could not be cancelled while it evaluated
    void evaluationCanBeCancelled() {
        snapid::testing::SyntheticSpec spec;
        spec.trialsPerState = 3;
        spec.states = {1, 2, 3};
        const Dataset d = snapid::testing::syntheticDataset(spec);
        const Model m = trainModel(d, TrainingSettings{});
        std::atomic<bool> cancel{true};
        QVERIFY_THROWS_EXCEPTION(Cancelled, evaluateModel(m, d, IdentifySettings{}, 1, &cancel));
        cancel = false;
        QCOMPARE(evaluateModel(m, d, IdentifySettings{}, 1, &cancel).rates.trials, 9);
    }

    void recommendsTheEarliestTSpanReachingTheTarget() {
        std::vector<SweepPoint> sweep(3);
        const double tSpans[] = {1.8, 1.9, 2.0};
        const int correct[] = {70, 84, 83};
        for (int i = 0; i < 3; ++i) {
            sweep[static_cast<size_t>(i)].tSpanSeconds = tSpans[i];
            sweep[static_cast<size_t>(i)].report.rates.trials = 85;
            sweep[static_cast<size_t>(i)].report.rates.assemblyCorrect = correct[i];
        }
        QCOMPARE(*recommendTSpan(sweep, 0.95), 1.9); // the paper's 98.8 % at 1.9 s
        QCOMPARE(*recommendTSpan(sweep, 0.80), 1.8);
        QVERIFY(!recommendTSpan(sweep, 0.99).has_value());
    }

    void everyTSpanOfASweepGetsItsOwnCalibrationAndRule() {
        snapid::testing::SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.states = {1, 2, 3};
        spec.seed = 91;
        const Dataset train = snapid::testing::syntheticDataset(spec);
        spec.seed = 92;
        const Dataset valid = snapid::testing::syntheticDataset(spec);
        const auto sweep = sweepTSpan(train, valid, {1.2, 2.0}, TrainingSettings{}, IdentifySettings{});
        QCOMPARE(sweep.size(), size_t(2));
        for (const SweepPoint& p : sweep) {
            const PhaseModel& assembly = *p.model.phase(Phase::Assembly);
            QCOMPARE(assembly.tSpanSeconds, p.tSpanSeconds);
            QVERIFY(assembly.calibration.has_value());
            QVERIFY(assembly.identification && assembly.identification->applies());
            QCOMPARE(assembly.identification->chosen.trials, 18);
            // The decisions are the stored rule's, on the model of that t_span.
            const EvaluationReport again = evaluateModel(p.model, valid, IdentifySettings{}, 1);
            QCOMPARE(again.rates.combinedCorrect, p.report.rates.combinedCorrect);
        }
        // The probing trees (and their calibration) are shared; the assembly trees are not.
        QCOMPARE(modelToJsonText(*sweep[0].model.phase(Phase::ProbePx)), modelToJsonText(*sweep[1].model.phase(Phase::ProbePx)));
        QVERIFY(sweep[0].model.phase(Phase::Assembly)->tSpanSeconds != sweep[1].model.phase(Phase::Assembly)->tSpanSeconds);

        // The assembly-only sweep: one tree per t_span, the same assembly trees, final = assembly.
        std::vector<size_t> steps;
        const auto quick = sweepAssemblyTSpan(train, valid, {1.2, 2.0}, TrainingSettings{}, {},
                                              [&](size_t i) { steps.push_back(i); });
        QCOMPARE(steps, (std::vector<size_t>{0, 1}));
        for (size_t i = 0; i < quick.size(); ++i) {
            QCOMPARE(quick[i].model.phases.size(), size_t(1));
            QCOMPARE(quick[i].report.rates.assemblyCorrect, sweep[i].report.rates.assemblyCorrect);
            QCOMPARE(quick[i].report.rates.combinedCorrect, quick[i].report.rates.assemblyCorrect);
        }
    }

    void recommendationGridIsQuarterSecondsUpToTheShortestAssembly() {
        snapid::testing::SyntheticSpec spec;
        spec.trialsPerState = 2;
        spec.states = {1, 2};
        spec.probing = false;
        const Dataset d = snapid::testing::syntheticDataset(spec);
        const double shortest = shortestPhaseSeconds(d, Phase::Assembly);
        const std::vector<double> grid = recommendationTSpanGrid(d);
        QCOMPARE(grid.front(), 0.5);
        for (size_t i = 1; i < grid.size(); ++i) QCOMPARE(grid[i] - grid[i - 1], 0.25);
        QVERIFY(grid.back() <= shortest + 1e-9);
        QVERIFY(grid.back() + 0.25 > shortest);
        QCOMPARE(grid.back(), 2.0); // profiles of about 2.2 s

        spec.durationSeconds = 6.0; // capped at 4 s
        QCOMPARE(recommendationTSpanGrid(snapid::testing::syntheticDataset(spec)).back(), 4.0);
        spec.durationSeconds = 0.4; // too short for the first t_span
        QVERIFY_THROWS_EXCEPTION(DataError, recommendationTSpanGrid(snapid::testing::syntheticDataset(spec)));
    }

    void halvesSplitTheLabelledTrialsByState() {
        snapid::testing::SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.states = {1, 2, 3};
        Dataset d = snapid::testing::syntheticDataset(spec);
        d.name = "campaign";
        Trial unlabelled = d.trials.front();
        unlabelled.id = "unlabelled";
        unlabelled.state.reset();
        d.trials.push_back(unlabelled);

        const HalfSplit split = splitLabelledInHalves(d, 5);
        QCOMPARE(split.train.name, std::string("campaign (half)"));
        QCOMPARE(split.valid.name, std::string("campaign (held-out half)"));
        QCOMPARE(split.train.trials.size() + split.valid.trials.size(), size_t(18));
        std::map<int, int> trainPerState, validPerState;
        std::set<std::string> ids;
        for (const Trial& t : split.train.trials) {
            QVERIFY(t.state.has_value());
            ++trainPerState[*t.state];
            ids.insert(t.id);
        }
        for (const Trial& t : split.valid.trials) {
            QVERIFY(t.state.has_value());
            ++validPerState[*t.state];
            QVERIFY2(!ids.count(t.id), t.id.c_str()); // no trial in both halves
        }
        for (int state : spec.states) {
            QCOMPARE(trainPerState[state], 3);
            QCOMPARE(validPerState[state], 3);
        }
        // The seed decides the split; the same seed gives the same one.
        const HalfSplit again = splitLabelledInHalves(d, 5);
        for (size_t i = 0; i < split.train.trials.size(); ++i) QCOMPARE(again.train.trials[i].id, split.train.trials[i].id);
    }

    void reliabilityBinsCountEveryTrialOnce() {
        snapid::testing::SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.states = {1, 2, 3};
        const Dataset d = snapid::testing::syntheticDataset(spec);
        const Model m = trainModel(d, TrainingSettings{});
        for (const TreeReliability& t : treeReliability(m, d, 2)) {
            int binned = 0;
            for (const auto& b : t.calibratedFit.bins) {
                binned += b.count;
                QVERIFY(b.observed >= 0 && b.observed <= 1);
                if (b.count) QVERIFY(b.meanPredicted >= b.from - 1e-12 && b.meanPredicted <= b.to + 1e-12);
            }
            QCOMPARE(binned, 18);
            QVERIFY(t.raw.brier >= 0 && t.raw.brier <= 2 && t.calibratedFit.brier >= 0 && t.calibratedFit.brier <= 2);
        }
    }
};

QTEST_APPLESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
