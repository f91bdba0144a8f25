// SPDX-License-Identifier: Apache-2.0
// Seeded permutations and stratified folds: counts, determinism, clamping and a pinned order.
#include "method/Folds.h"

#include <QTest>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

using namespace snapid;

namespace {

std::vector<int> interleavedClasses()
{
    // 10 samples of class 0, 7 of class 1 and 3 of class 2, mixed.
    std::vector<int> classes;
    for (int i = 0; i < 10; ++i) {
        classes.push_back(0);
        if (i < 7)
            classes.push_back(1);
        if (i < 3)
            classes.push_back(2);
    }
    return classes;
}

} // namespace

class TestFolds : public QObject {
    Q_OBJECT
private slots:
    void permutationIsAPermutation() {
        for (int n : {0, 1, 2, 17}) {
            std::vector<int> order = seededPermutation(n, 7);
            QCOMPARE(int(order.size()), n);
            std::sort(order.begin(), order.end());
            for (int i = 0; i < n; ++i)
                QCOMPARE(order[std::size_t(i)], i);
        }
    }

    // Pins std::mt19937_64 (whose output the C++ standard fixes) together with our own rejection
    // draw and Fisher-Yates order: if this changes, saved folds and trained models change too.
    // Computed once with this implementation (GCC 12 / libstdc++).
    void permutationIsPinned() {
        const std::vector<int> expected{1, 7, 9, 0, 3, 8, 4, 2, 5, 6};
        QCOMPARE(seededPermutation(10, 42), expected);
    }

    void permutationIsUniform() {
        // All 3! orders of 3 elements over 6000 seeds: each about 1000 (sd ~ 29). A biased shuffle
        // (e.g. drawing j from 0..n-1 at every step) misses this by far more.
        std::map<std::vector<int>, int> counts;
        for (uint64_t seed = 0; seed < 6000; ++seed)
            ++counts[seededPermutation(3, seed)];
        QCOMPARE(int(counts.size()), 6);
        for (const auto& [order, count] : counts) {
            QVERIFY2(count > 850 && count < 1150, qPrintable(QString::number(count)));
        }
    }

    void foldsAreStratified() {
        const std::vector<int> classes = interleavedClasses();
        const int k = 4;
        const std::vector<int> folds = stratifiedFolds(classes, k, 2024);
        QCOMPARE(folds.size(), classes.size());
        std::map<int, std::vector<int>> perClass; // class -> count per fold
        std::vector<int> foldSize(k, 0);
        for (std::size_t i = 0; i < folds.size(); ++i) {
            QVERIFY(folds[i] >= 0 && folds[i] < k);
            ++foldSize[std::size_t(folds[i])];
            perClass[classes[i]].resize(k, 0);
            ++perClass[classes[i]][std::size_t(folds[i])];
        }
        for (int size : foldSize)
            QCOMPARE(size, 5); // 20 samples / 4 folds, dealt on across classes
        for (const auto& [cls, counts] : perClass) {
            const auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
            QVERIFY2(*hi - *lo <= 1, qPrintable(QStringLiteral("class %1").arg(cls)));
        }
        // Class 2 (3 samples) starts where class 1 ended (17 % 4 = 1): folds 1, 2, 3 once each.
        QCOMPARE(perClass[2], (std::vector<int>{0, 1, 1, 1}));
    }

    void foldsAreDeterministic() {
        const std::vector<int> classes = interleavedClasses();
        QCOMPARE(stratifiedFolds(classes, 5, 99), stratifiedFolds(classes, 5, 99));
        QVERIFY(stratifiedFolds(classes, 5, 99) != stratifiedFolds(classes, 5, 100));
        const std::vector<int> expected{1, 0, 2, 2, 1, 1, 0, 1, 0, 0, 2, 2, 0, 1, 2, 0, 1, 1, 0, 2};
        QCOMPARE(stratifiedFolds(classes, 3, 5), expected);
    }

    void foldCountIsClamped() {
        const std::vector<int> classes = interleavedClasses();
        for (int k : {-3, 0, 1}) {
            const std::vector<int> folds = stratifiedFolds(classes, k, 1);
            QCOMPARE(std::set<int>(folds.begin(), folds.end()), (std::set<int>{0, 1}));
        }
        const std::vector<int> five{1, 0, 1, 0, 1};
        std::vector<int> folds = stratifiedFolds(five, 100, 3);
        std::sort(folds.begin(), folds.end());
        QCOMPARE(folds, (std::vector<int>{0, 1, 2, 3, 4})); // k = n: leave-one-out
        QVERIFY(stratifiedFolds({}, 5, 3).empty());
    }
};

QTEST_APPLESS_MAIN(TestFolds)
#include "tst_folds.moc"
