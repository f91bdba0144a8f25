// SPDX-License-Identifier: Apache-2.0
// Online identification rules: uncertainty from score and accuracy thresholds, both probing
// policies on constructed paths, and the walk of a trained tree.
#include "SyntheticData.h"

#include "method/Error.h"
#include "method/Identifier.h"
#include "method/Profile.h"
#include "method/Trainer.h"

#include <QTest>

using namespace snapid;
using namespace snapid::testing;

namespace {

NodeVisit visit(int id, double score, double accuracy) {
    NodeVisit v;
    v.nodeId = id;
    v.score = score;
    v.accuracy = accuracy;
    v.positiveSide = score > 0;
    return v;
}

PhasePath path(Phase phase, int state, std::vector<NodeVisit> visits) {
    PhasePath p;
    p.phase = phase;
    p.state = state;
    p.visits = std::move(visits);
    return p;
}

} // namespace

class TestIdentifier : public QObject {
    Q_OBJECT
private slots:
    void uncertaintyFollowsBothThresholds() {
        IdentifySettings s; // 0.2 and 0.85
        QVERIFY(!path(Phase::Assembly, 2, {visit(0, 1.5, 0.95), visit(2, -0.9, 0.9)}).uncertain(s));
        QVERIFY(path(Phase::Assembly, 2, {visit(0, 1.5, 0.95), visit(2, -0.2, 0.9)}).uncertain(s)); // |score| <= 0.2
        QVERIFY(path(Phase::Assembly, 2, {visit(0, 1.5, 0.95), visit(2, 0.21, 0.9)}).uncertain(s) == false);
        QVERIFY(path(Phase::Assembly, 2, {visit(0, 1.5, 0.85), visit(2, -0.9, 0.9)}).uncertain(s)); // acc <= 0.85
        s.accuracyThreshold = 0.8;
        QVERIFY(!path(Phase::Assembly, 2, {visit(0, 1.5, 0.85), visit(2, -0.9, 0.9)}).uncertain(s));
    }

    void weakestNodeAccuracyTakesTheMostAccurateWeakestNode() {
        // +x: weakest accuracy 0.80 but large margins; -x: weakest 0.90 with a small margin.
        const PhasePath px = path(Phase::ProbePx, 6, {visit(0, 2.0, 0.95), visit(2, 1.5, 0.80)});
        const PhasePath nx = path(Phase::ProbeNx, 7, {visit(0, 0.3, 0.92), visit(1, -0.25, 0.90)});
        QCOMPARE(chooseProbe(px, nx, ProbePolicy::WeakestNodeAccuracy).state, 7);
        // The Japanese draft's rule looks at the margins instead and takes +x.
        QCOMPARE(chooseProbe(px, nx, ProbePolicy::WeakestNodeScore).state, 6);
    }

    void decisionProbesOnlyWhenUncertain() {
        IdentifySettings s;
        const PhasePath certain = path(Phase::Assembly, 3, {visit(0, -1.2, 0.97), visit(2, 0.9, 0.95)});
        const PhasePath unsure = path(Phase::Assembly, 3, {visit(0, -1.2, 0.97), visit(2, 0.1, 0.95)});
        const PhasePath px = path(Phase::ProbePx, 9, {visit(0, 1.0, 0.95)});
        const PhasePath nx = path(Phase::ProbeNx, 8, {visit(0, 1.0, 0.90)});
        Decision a = decide(certain, px, nx, s);
        QCOMPARE(a.state, 3);
        QVERIFY(!a.probed);
        QCOMPARE(*a.probingState, 9); // still reported, for the probing-only rate
        Decision b = decide(unsure, px, nx, s);
        QVERIFY(b.uncertain);
        QVERIFY(b.probed);
        QCOMPARE(b.state, 9);
        QCOMPARE(b.assemblyState, 3);
        QVERIFY(*b.chosenProbe == Phase::ProbePx);
        // Without probing results the assembly decision stands even when uncertain.
        Decision c = decide(unsure, std::nullopt, std::nullopt, s);
        QCOMPARE(c.state, 3);
        QVERIFY(c.uncertain && !c.probed);
    }

    void walksATrainedTreeToTheTrueState() {
        SyntheticSpec spec;
        spec.trialsPerState = 10;
        spec.seed = 31;
        spec.amplitudeJitter = {0.4, 0.4, 1.0, 0.01, 0.015, 0.015};
        const Dataset train = syntheticDataset(spec);
        spec.seed = 32;
        spec.trialsPerState = 3;
        const Dataset valid = syntheticDataset(spec);
        TrainingSettings s;
        const Model model = trainModel(train, s);
        QVERIFY(model.hasProbing());
        int correct = 0;
        for (const Trial& t : valid.trials) {
            const Decision d = identifyTrial(model, t.phases, IdentifySettings{}, t.id);
            // The path is a real walk: it starts at the root and follows the sign of each score.
            const Tree& tree = model.phase(Phase::Assembly)->tree;
            QCOMPARE(d.assembly.visits.front().nodeId, 0);
            for (size_t k = 0; k + 1 < d.assembly.visits.size(); ++k) {
                const auto& node = tree.node(d.assembly.visits[k].nodeId);
                QCOMPARE(d.assembly.visits[k + 1].nodeId,
                         d.assembly.visits[k].score > 0 ? node.positiveChild : node.negativeChild);
                QVERIFY(d.assembly.visits[k].probability > 0 && d.assembly.visits[k].probability < 1);
            }
            correct += d.state == *t.state;
        }
        // Synthetic data with overlapping classes: well above chance (1/9), not necessarily perfect.
        QVERIFY2(correct >= int(0.7 * valid.trials.size()), qPrintable(QString::number(correct)));
    }

    void shortProfileNamesTrialAndPhase() {
        SyntheticSpec spec;
        spec.trialsPerState = 4;
        spec.states = {1, 2};
        spec.probing = false;
        const Dataset train = syntheticDataset(spec);
        const Model model = trainModel(train, TrainingSettings{});
        std::map<Phase, Profile> phases;
        Profile p;
        for (int k = 0; k <= 150; ++k) p.append(k * 0.01, {0, 0, 0, 0, 0, 0});
        phases[Phase::Assembly] = p;
        try {
            identifyTrial(model, phases, IdentifySettings{}, "x17");
            QFAIL("expected a DataError");
        } catch (const std::exception& e) {
            QVERIFY2(QString(e.what()).contains("trial x17, phase assembly"), e.what());
        }
    }

    void probeRecordingAFewMsShortStillIdentifies() {
        // A probe recorded again (another cell, an emulator, a loaded host) can end a few ms
        // before the training probes did. The derived probe t_span keeps one sample period
        // inside the shortest training probe, so a probe 3 ms shorter still covers it.
        SyntheticSpec spec;
        spec.trialsPerState = 4;
        spec.states = {1, 2, 3};
        spec.seed = 41;
        const Dataset train = syntheticDataset(spec);
        const Model model = trainModel(train, TrainingSettings{});
        QVERIFY(model.hasProbing());
        const double shortest_s = std::min(shortestPhaseSeconds(train, Phase::ProbePx),
                                           shortestPhaseSeconds(train, Phase::ProbeNx));
        QVERIFY(model.settings.probeTSpanSeconds.has_value());
        const double probeTSpan_s = *model.settings.probeTSpanSeconds;
        QVERIFY2(probeTSpan_s <= shortest_s - 0.01 + 1e-9 && probeTSpan_s > shortest_s - 0.02,
                 qPrintable(QString("probe t_span %1 s, shortest probe %2 s").arg(probeTSpan_s).arg(shortest_s)));
        QCOMPARE(model.phase(Phase::ProbePx)->tSpanSeconds, probeTSpan_s);

        Trial trial = train.trials.front();
        const double shortened_s = 0.003;
        for (Phase phase : {Phase::ProbePx, Phase::ProbeNx}) {
            Profile& probe = trial.phases[phase];
            const double scale = (shortest_s - shortened_s) / probe.t.back(); // a slightly faster clock
            for (double& t : probe.t) t *= scale;
            QVERIFY(probe.t.back() < shortest_s - 0.0029);
            // Floored to the grid of the shortest probe alone (the old rule), it would be refused.
            QVERIFY_THROWS_EXCEPTION(DataError, resampleProfile(probe, shortest_s, model.settings.rateHz, "x"));
        }
        IdentifySettings always;
        always.useModelChoice = false;
        always.scoreThreshold = 1e9; // every assembly is uncertain: the probes are walked
        const Decision d = identifyTrial(model, trial.phases, always, trial.id);
        QVERIFY(d.probed);
        QVERIFY(d.probingState.has_value());
    }

    void policyKeysRoundTrip() {
        QVERIFY(probePolicyFromKey("weakest-node-score") == ProbePolicy::WeakestNodeScore);
        QCOMPARE(QString(probePolicyKey(ProbePolicy::WeakestNodeAccuracy).data()), QStringLiteral("weakest-node-accuracy"));
        QVERIFY(!probePolicyFromKey("best").has_value());
    }
};

QTEST_APPLESS_MAIN(TestIdentifier)
#include "tst_identifier.moc"
