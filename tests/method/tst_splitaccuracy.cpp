// SPDX-License-Identifier: Apache-2.0
// Eq. (1) as SnapID reads it (probability-weighted balanced accuracy) on hand-computed cases.
#include "method/SplitAccuracy.h"

#include <QTest>

using namespace snapid;

class TestSplitAccuracy : public QObject {
    Q_OBJECT
private slots:
    void handComputedCase() {
        // C: three samples with P(C|x) 0.9, 0.8, 0.4 -> mean 0.7.
        // rest: two samples with P(C|x) 0.3, 0.1 -> P(rest|x) 0.7, 0.9 -> mean 0.8.
        // eq. (1) = (0.7 + 0.8) / 2 = 0.75.
        // Hard: C gets 2 of 3 right (decision 0.5, 0.2, -0.1), rest 2 of 2 -> (2/3 + 1) / 2.
        const SplitAccuracy a = splitAccuracy({+1, +1, +1, -1, -1}, {0.9, 0.8, 0.4, 0.3, 0.1},
                                              {0.5, 0.2, -0.1, -0.4, -1.0});
        QVERIFY(std::abs(a.eq1 - 0.75) < 1e-12);
        QVERIFY(std::abs(a.balanced - (2.0 / 3.0 + 1.0) / 2.0) < 1e-12);
    }

    void balancedNotPlainAccuracy() {
        // Nine of the rest right, the single C sample wrong: plain accuracy 0.9, balanced 0.5.
        std::vector<int> labels{+1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
        std::vector<double> prob(10, 0.2);
        std::vector<double> dec(10, -1.0);
        const SplitAccuracy a = splitAccuracy(labels, prob, dec);
        QVERIFY(std::abs(a.balanced - 0.5) < 1e-12);
        QVERIFY(std::abs(a.eq1 - 0.5 * (0.2 + 0.8)) < 1e-12);
    }

    void perfectAndInverted() {
        const SplitAccuracy good = splitAccuracy({+1, -1}, {1.0, 0.0}, {1.0, -1.0});
        QCOMPARE(good.eq1, 1.0);
        QCOMPARE(good.balanced, 1.0);
        const SplitAccuracy bad = splitAccuracy({+1, -1}, {0.0, 1.0}, {-1.0, 1.0});
        QCOMPARE(bad.eq1, 0.0);
        QCOMPARE(bad.balanced, 0.0);
    }

    void zeroDecisionCountsAsTheRest() {
        const SplitAccuracy a = splitAccuracy({+1, -1}, {0.5, 0.5}, {0.0, 0.0});
        QCOMPARE(a.balanced, 0.5); // the C sample at 0 is a miss, the rest sample a hit
        QCOMPARE(a.eq1, 0.5);
    }

    void sizesMustMatch() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, splitAccuracy({+1}, {0.5, 0.5}, {0.1}));
    }
};

QTEST_APPLESS_MAIN(TestSplitAccuracy)
#include "tst_splitaccuracy.moc"
