// SPDX-License-Identifier: Apache-2.0
// The trial procedure of the paper on the virtual cell: phases, outcomes on the grid, state labels.
#include "VirtualTrialRun.h"
#include "method/State.h"

#include <QTest>

#include <cmath>

using namespace snapid::cell;
using namespace snapid::protocol;
using snapid::Phase;

namespace {
void checkTimes(const snapid::Profile& p, double covers_s) {
    QVERIFY(!p.empty());
    QVERIFY(p.t.front() >= 0.0 && p.t.front() < 0.012);
    for (size_t i = 1; i < p.size(); ++i) QVERIFY(p.t[i] > p.t[i - 1]);
    QVERIFY2(p.t.back() >= covers_s, qPrintable(QString::number(p.t.back())));
    for (const auto& c : p.channels) QCOMPARE(c.size(), p.t.size());
}
} // namespace

class TestCellTrial : public QObject {
    Q_OBJECT
private slots:
    void trialRecordsThePaperPhases() {
        VirtualCell cell;
        const auto r = runVirtualTrial(cell, "p001", {0.5, 0.0, 0.0, 0.0, -0.5}, 3);
        QCOMPARE(QString::fromStdString(r.trial().id), QStringLiteral("p001"));
        QCOMPARE(r.trial().offset->dx_mm, 0.5);
        QCOMPARE(r.trial().offset->dtheta_z_deg, -0.5);
        QCOMPARE(QString::fromStdString(*r.trial().outcome), QStringLiteral("success"));
        QCOMPARE(*r.trial().state, 1);
        checkTimes(r.trial().phases.at(Phase::Assembly), 2.0);
        QVERIFY(r.trial().phases.at(Phase::Assembly).t.back() < 2.2); // stopped at assemblyStop_s
        checkTimes(r.trial().phases.at(Phase::ProbePx), 1.1);
        checkTimes(r.trial().phases.at(Phase::ProbeNx), 1.1);
        QVERIFY(!r.recorded.completion.empty());
        // the assembly phase ends before the snap-through
        QVERIFY(*r.snap_s > r.trial().phases.at(Phase::Assembly).t.back());
    }
    void withoutProbingTheWholeAssemblyIsRecorded() {
        VirtualCell cell;
        TrialProcedureSettings s;
        s.probing = false;
        const auto r = runVirtualTrial(cell, "a", {}, 4, s);
        QCOMPARE(int(r.trial().phases.size()), 1);
        const auto& a = r.phase(Phase::Assembly);
        checkTimes(a, 2.5);
        QVERIFY(r.recorded.seated);
        QVERIFY(*r.snap_s < a.t.back());
    }
    // On the paper's grid (+-2 mm / +-2 deg in 0.5 steps), with the placement scatter off, the inner
    // +-0.5 offsets succeed and every other offset fails, with its state from the signs outside the
    // dead zone. With the default scatter (grasp, robot, vise) the +-0.5 / +-1.0 neighbours of the
    // boundary are sometimes the other way, but most inner offsets succeed, the outer ring
    // (|dx| or |dtheta| >= 1.5) always fails, and every state follows the dead-zone rule.
    void gridOutcomesAndStates() {
        VirtualCellSettings exact;
        TrialVariationSettings& v = exact.variation;
        v.startRepeatability_mm = v.startRepeatability_deg = 0.0;
        v.graspOffsetX_mm = v.graspOffsetY_mm = v.graspYaw_deg = 0.0;
        v.fixtureOffsetX_mm = v.fixtureOffsetY_mm = v.fixtureYaw_deg = 0.0;
        for (bool scatter : {false, true}) {
            VirtualCell cell(PartDescription::fourHookBox(), scatter ? VirtualCellSettings{} : exact);
            TrialProcedureSettings s;
            s.probing = false;
            int index = 0, innerSuccesses = 0, inners = 0;
            for (int ix = -4; ix <= 4; ++ix) {
                for (int it = -4; it <= 4; ++it) {
                    const double dx = 0.5 * ix, dtheta = 0.5 * it;
                    const auto run = runVirtualTrial(cell, "g", {dx, 0.0, 0.0, 0.0, dtheta}, mixSeed(9, index++), s);
                    const RecordedTrial& r = run.recorded;
                    const bool inner = std::abs(ix) <= 1 && std::abs(it) <= 1;
                    const bool outer = std::abs(ix) >= 3 || std::abs(it) >= 3;
                    const QString where = QString("scatter %1 dx %2 dth %3").arg(scatter).arg(dx).arg(dtheta);
                    if (!scatter) QVERIFY2(r.seated == inner, qPrintable(where));
                    if (outer) QVERIFY2(!r.seated, qPrintable(where));
                    inners += inner;
                    innerSuccesses += inner && r.seated;
                    if (dx == 0.0 && dtheta == 0.0 && !r.seated) {
                        QVERIFY(!r.trial.state.has_value());
                        continue;
                    }
                    QCOMPARE(r.trial.state, labelState({dx, dtheta}, r.seated));
                }
            }
            QVERIFY2(innerSuccesses >= (scatter ? 7 : 9), qPrintable(QString::number(innerSuccesses)));
            QCOMPARE(inners, 9);
        }
    }
    void deadZoneRule() {
        QCOMPARE(*labelState({1.5, -2.0}, true), 1);
        QCOMPARE(*labelState({1.0, 0.5}, false), 2);
        QCOMPARE(*labelState({-1.0, 0.0}, false), 3);
        QCOMPARE(*labelState({0.5, 1.0}, false), 4);
        QCOMPARE(*labelState({-0.5, -1.5}, false), 5);
        QCOMPARE(*labelState({1.0, 1.0}, false), 6);
        QCOMPARE(*labelState({2.0, -0.75}, false), 7); // 0.75 is outside the dead zone (|v| < dz counts 0)
        QCOMPARE(*labelState({-1.0, 2.0}, false), 8);
        QCOMPARE(*labelState({-2.0, -2.0}, false), 9);
        QCOMPARE(*labelState({0.5, -0.25}, false), 7); // both inside: the plain signs decide
        QCOMPARE(*labelState({0.0, -0.5}, false), 5);
        QVERIFY(!labelState({0.0, 0.0}, false).has_value());
        QCOMPARE(*labelState({1.0, 0.5}, false, StateDeadZone{0.25, 0.25}), 6);
    }
    void worldStreamsAtTheSensorRate() {
        VirtualCellWorld world(PartDescription::fourHookBox());
        int samples = 0;
        double last = -1.0;
        bool increasing = true;
        world.setSampleCallback([&](const SensorSample& s) {
            ++samples;
            increasing = increasing && s.t_s > last;
            last = s.t_s;
        });
        world.advance(1.0);
        QCOMPARE(samples, 100);
        QVERIFY(increasing);
    }
};

QTEST_APPLESS_MAIN(TestCellTrial)
#include "tst_cell_trial.moc"
