// SPDX-License-Identifier: Apache-2.0
// The fused decision and the calibrated-probability trigger on constructed paths: every single
// tree wrong and the fused state right; the model's chosen rule applied unless overridden.
#include "method/Identifier.h"

#include <QTest>

using namespace snapid;

namespace {

NodeVisit visit(int id, double score, double probability, double accuracy) {
    NodeVisit v;
    v.nodeId = id;
    v.score = score;
    v.probability = probability;
    v.accuracy = accuracy;
    v.positiveSide = score > 0;
    return v;
}

// A path ending in `leaf` whose tree puts `probabilities` (state, P) on its states.
PhasePath path(Phase phase, int leaf, std::vector<std::pair<int, double>> probabilities,
               std::vector<NodeVisit> visits) {
    PhasePath p;
    p.phase = phase;
    p.state = leaf;
    p.visits = std::move(visits);
    for (auto [s, q] : probabilities) p.probabilities[static_cast<size_t>(s - 1)] = q;
    p.calibrated = true;
    return p;
}

IdentifySettings fixedRule(ProbePolicy policy, std::optional<double> probabilityThreshold) {
    IdentifySettings s;
    s.useModelChoice = false;
    s.policy = policy;
    s.probabilityThreshold = probabilityThreshold;
    return s;
}

} // namespace

class TestFusion : public QObject {
    Q_OBJECT
private slots:
    void fusedStateIsRightWhereEveryLeafIsWrong() {
        // The truth is 3: each tree's second choice, each with a different wrong first choice.
        const PhasePath assembly = path(Phase::Assembly, 2, {{2, 0.50}, {3, 0.45}, {4, 0.05}},
                                        {visit(0, 0.3, 0.55, 0.9), visit(1, -0.1, 0.52, 0.8)});
        const PhasePath px = path(Phase::ProbePx, 9, {{9, 0.50}, {3, 0.45}, {2, 0.05}},
                                  {visit(0, 1.5, 0.8, 0.95), visit(2, 1.2, 0.6, 0.95)});
        const PhasePath nx = path(Phase::ProbeNx, 8, {{8, 0.50}, {3, 0.45}, {2, 0.05}},
                                  {visit(0, 0.4, 0.7, 0.90), visit(2, 0.3, 0.7, 0.90)});

        // The paper's rule takes the probe with the most accurate weakest node: +x, state 9.
        const Decision paper = decide(assembly, px, nx, fixedRule(ProbePolicy::WeakestNodeAccuracy, std::nullopt));
        QVERIFY(paper.probed);
        QCOMPARE(paper.state, 9);
        QCOMPARE(paper.probability, 0.50);

        const Decision fused = decide(assembly, px, nx, fixedRule(ProbePolicy::Fused, 0.6));
        QVERIFY(fused.uncertain && fused.probed);
        QCOMPARE(fused.state, 3);
        QCOMPARE(fused.assemblyState, 2);
        QVERIFY(!fused.chosenProbe.has_value());
        // 0.45^3 against 0.50 * 0.05^2 for state 2; 4, 8 and 9 meet 1e-12 clamps twice.
        const double p3 = 0.45 * 0.45 * 0.45, p2 = 0.50 * 0.05 * 0.05;
        QVERIFY(std::abs(fused.probability - p3 / (p3 + p2)) < 1e-9);
        // Probing only (Table 3) fuses the two probes: 3 again (0.45 * 0.45 beats 0.5 * 1e-12).
        QCOMPARE(*fused.probingState, 3);
    }

    void probabilityTriggerProbesOnlyBelowItsThreshold() {
        const PhasePath sure = path(Phase::Assembly, 5, {{5, 0.92}, {4, 0.08}}, {visit(0, 0.05, 0.92, 0.6)});
        const PhasePath px = path(Phase::ProbePx, 4, {{4, 0.9}, {5, 0.1}}, {visit(0, 1.0, 0.9, 0.9)});
        const PhasePath nx = path(Phase::ProbeNx, 4, {{4, 0.9}, {5, 0.1}}, {visit(0, 1.0, 0.9, 0.9)});
        // The paper's thresholds call it uncertain (|score| 0.05, accuracy 0.6); P 0.92 does not.
        QVERIFY(sure.uncertain(fixedRule(ProbePolicy::WeakestNodeAccuracy, std::nullopt)));
        QVERIFY(!sure.uncertain(fixedRule(ProbePolicy::Fused, 0.9)));
        QVERIFY(sure.uncertain(fixedRule(ProbePolicy::Fused, 0.95)));
        const Decision never = decide(sure, px, nx, fixedRule(ProbePolicy::Fused, 0.0));
        QVERIFY(!never.probed);
        QCOMPARE(never.state, 5);
        QCOMPARE(never.probability, 0.92);
        // Fused and probed: 0.08 * 0.9 * 0.9 = 0.065 against 0.92 * 0.1 * 0.1 = 0.0092.
        const Decision probed = decide(sure, px, nx, fixedRule(ProbePolicy::Fused, 0.95));
        QCOMPARE(probed.state, 4);
    }

    void theModelsChoiceAppliesUnlessTheCallerFixesTheRule() {
        PhasePath assembly = path(Phase::Assembly, 5, {{5, 0.7}, {4, 0.3}}, {visit(0, 0.1, 0.7, 0.95)});
        const PhasePath px = path(Phase::ProbePx, 4, {{4, 0.9}, {5, 0.1}}, {visit(0, 1.0, 0.9, 0.9)});
        const PhasePath nx = path(Phase::ProbeNx, 4, {{4, 0.9}, {5, 0.1}}, {visit(0, 1.0, 0.9, 0.9)});
        assembly.modelChoice = fixedRule(ProbePolicy::Fused, 0.0); // chosen at training: never probe
        const IdentifySettings defaults;                            // useModelChoice true
        QVERIFY(!assembly.uncertain(defaults));
        QVERIFY(!decide(assembly, px, nx, defaults).probed);
        QVERIFY(decide(assembly, px, nx, defaults).policy == ProbePolicy::Fused);
        IdentifySettings paper;
        paper.useModelChoice = false; // |score| 0.1 <= 0.2: uncertain, +x decides
        const Decision d = decide(assembly, px, nx, paper);
        QVERIFY(d.probed);
        QCOMPARE(d.state, 4);
        QVERIFY(d.policy == ProbePolicy::WeakestNodeAccuracy);
    }

    void policyKeysAndRuleText() {
        QVERIFY(probePolicyFromKey("fused") == ProbePolicy::Fused);
        QCOMPARE(QString(probePolicyKey(ProbePolicy::Fused).data()), QStringLiteral("fused"));
        QCOMPARE(QString::fromStdString(identifySettingsText(fixedRule(ProbePolicy::Fused, 0.0))),
                 QStringLiteral("never probe (assembly only)"));
        QCOMPARE(QString::fromStdString(identifySettingsText(fixedRule(ProbePolicy::Fused, 0.6))),
                 QStringLiteral("probe when P(assembly leaf) < 0.60, policy fused"));
    }
};

QTEST_APPLESS_MAIN(TestFusion)
#include "tst_fusion.moc"
