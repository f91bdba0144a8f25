// SPDX-License-Identifier: Apache-2.0
// RecoveryBelief: the first attempt decides as its identification; later attempts are weighed
// with the earlier ones at their corrected offsets.
#include "cell/RecoveryBelief.h"

#include <QtTest>

using snapid::cell::RecoveryBelief;

namespace {

snapid::StateDistribution only(std::initializer_list<std::pair<int, double>> states) {
    snapid::StateDistribution p{};
    for (const auto& [s, v] : states) p[static_cast<size_t>(s - 1)] = v;
    return p;
}

snapid::Offset shift(double dx, double dth) { return {dx, dth}; }

} // namespace

class TestCellRecoveryBelief : public QObject {
    Q_OBJECT
private slots:
    void theFirstAttemptDecidesAsItsIdentification() {
        // Every state in turn the most probable of an uneven distribution.
        for (int top = 1; top <= 9; ++top) {
            RecoveryBelief belief;
            snapid::StateDistribution p{};
            for (int s = 1; s <= 9; ++s) p[static_cast<size_t>(s - 1)] = s == top ? 0.3 : 0.7 / 8.0 + 0.001 * s;
            belief.observe(p, shift(0, 0));
            QCOMPARE(belief.mostProbableState(shift(0, 0), 1), top);
            QVERIFY(std::abs(belief.statesAt(shift(0, 0))[static_cast<size_t>(top - 1)] - 0.3) < 0.02);
        }
    }

    void aRetryThatContradictsTheFirstAttemptIsWeighed() {
        // dtheta_z < -0.75 (state 5, sure), then +1 deg: dtheta_z < 0.25, so state 4 (> 0.75) can
        // only hold if the first attempt was wrong. A retry saying 4 over 5 at 0.6 / 0.4 does not
        // outweigh it; said alone, it would.
        RecoveryBelief belief;
        belief.observe(only({{5, 0.9}, {1, 0.05}, {4, 0.05}}), shift(0, 0));
        const snapid::StateDistribution retry = only({{4, 0.6}, {5, 0.4}});
        belief.observe(retry, shift(0, 1.0));
        const snapid::StateDistribution p = belief.statesAt(shift(0, 1.0));
        QVERIFY2(p[4] > p[3], qPrintable(QString("P(5) %1, P(4) %2").arg(p[4]).arg(p[3])));
        QCOMPARE(belief.mostProbableError(shift(0, 1.0), 4), 5);
        RecoveryBelief fresh;
        fresh.observe(retry, shift(0, 0));
        QCOMPARE(fresh.mostProbableState(shift(0, 0), 1), 4);
    }

    void aCorrectionMovesTheStates() {
        // Sure of dx in (0.75, 2] (state 2 in a +-2 mm box): after -2 mm dx is in (-1.25, 0], below
        // -0.75 for 0.5 of those 1.25 mm (state 3), else in the dead zone (state 1). The other
        // states keep the floor's weight (8 x 0.01 against 1) and move too.
        RecoveryBelief belief;
        belief.observe(only({{2, 1.0}}), shift(0, 0));
        const snapid::StateDistribution p = belief.statesAt(shift(-2.0, 0));
        QVERIFY2(p[2] > 0.33 && p[2] < 0.45, qPrintable(QString::number(p[2])));
        QVERIFY2(p[0] > 0.5 && p[0] < 0.6, qPrintable(QString::number(p[0])));
        QVERIFY(p[1] < 0.01);
    }

    void badSettingsAreRefused() {
        snapid::cell::RecoveryBeliefSettings s;
        s.resolution = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, RecoveryBelief{s});
    }
};

QTEST_APPLESS_MAIN(TestCellRecoveryBelief)
#include "tst_cell_recovery_belief.moc"
