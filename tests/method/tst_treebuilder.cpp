// SPDX-License-Identifier: Apache-2.0
// Algorithm 1: the tree builder finds the tree that synthetic data was built to have, ranks
// candidates, is deterministic for any thread count, rebuilds subtrees and honours locks.
#include "SyntheticData.h"

#include "method/Error.h"
#include "method/Trainer.h"
#include "method/NodeScatter.h"
#include "method/TreeBuilder.h"

#include <QTest>

#include <atomic>

using namespace snapid;
using namespace snapid::testing;

namespace {

// Four states whose information sits in three channels with falling separation: Fz tells 1 from
// the rest (wide margin), Fx tells 2 from {3, 4} (narrower), Tz tells 3 from 4 (narrowest).
// The right tree is therefore, by construction: root Fz {1}|{2,3,4}; node 2 Fx {2}|{3,4};
// node 4 Tz {3}|{4}.
std::array<double, 6> knownAmplitudes(int state) {
    std::array<double, 6> a{0, 0, 10, 0, 0, 0};
    if (state == 1) a[2] = 25;
    if (state == 2) a[0] = 4;
    if (state == 3) a[5] = 0.15;
    if (state == 4) a[5] = -0.15;
    return a;
}

PhaseTrainingData knownData(int trialsPerState, uint64_t seed) {
    SyntheticSpec spec;
    spec.states = {1, 2, 3, 4};
    spec.trialsPerState = trialsPerState;
    spec.probing = false;
    spec.seed = seed;
    spec.noise = {0.3, 0.3, 0.3, 0.01, 0.01, 0.01};
    // Separations in per-trial sigmas: Fz 1 vs rest ~8, Fx 2 vs rest ~3.3, Tz 3 vs 4 ~5 but
    // 3 or 4 vs the others only ~2.5, so the tree must split in the order Fz, Fx, Tz.
    spec.amplitudeSpread = 0.05;
    spec.amplitudeJitter = {1.2, 0.3, 0.5, 0.01, 0.01, 0.06};
    const Dataset d = syntheticDataset(spec, knownAmplitudes);
    return phaseTrainingData(d, Phase::Assembly, 2.0, 100.0);
}

bool sameClassifier(const TreeNode& a, const TreeNode& b) {
    return a.classifier.svm.rho == b.classifier.svm.rho &&
           a.classifier.svm.coefficients == b.classifier.svm.coefficients &&
           a.classifier.sigmoid.A == b.classifier.sigmoid.A && a.classifier.sigmoid.B == b.classifier.sigmoid.B;
}

void compareTrees(const Tree& a, const Tree& b) {
    QCOMPARE(a.nodes.size(), b.nodes.size());
    for (size_t i = 0; i < a.nodes.size(); ++i) {
        const auto& x = a.nodes[i];
        const auto& y = b.nodes[i];
        QCOMPARE(x.states, y.states);
        QCOMPARE(x.component, y.component);
        QCOMPARE(x.positiveStates, y.positiveStates);
        QCOMPARE(x.looAccuracy, y.looAccuracy); // bit-identical, not just close
        QCOMPARE(x.selectionAccuracy, y.selectionAccuracy);
        QVERIFY(sameClassifier(x, y));
        QCOMPARE(x.candidates.size(), y.candidates.size());
        for (size_t c = 0; c < x.candidates.size(); ++c) QCOMPARE(x.candidates[c].eq1, y.candidates[c].eq1);
    }
}

} // namespace

class TestTreeBuilder : public QObject {
    Q_OBJECT
private slots:
    void findsTheKnownTree() {
        const PhaseTrainingData data = knownData(12, 3);
        TrainingSettings s;
        TreeBuilder builder(data, s);
        const Tree tree = builder.build();
        QCOMPARE(tree.nodes.size(), size_t(7));
        QCOMPARE(tree.internalNodeCount(), 3);
        const auto& root = tree.node(0);
        QCOMPARE(root.states, (std::vector<int>{1, 2, 3, 4}));
        QCOMPARE(root.component, 2); // Fz
        QCOMPARE(root.positiveStates, (std::vector<int>{1}));
        QCOMPARE(root.positiveChild, 1);
        QCOMPARE(root.negativeChild, 2);
        QVERIFY(tree.node(1).isLeaf());
        QCOMPARE(tree.node(1).leafState(), 1);
        const auto& n2 = tree.node(2);
        QCOMPARE(n2.component, 0); // Fx
        QCOMPARE(n2.positiveStates, (std::vector<int>{2}));
        QCOMPARE(n2.negativeStates, (std::vector<int>{3, 4}));
        QCOMPARE(n2.positiveChild, 3);
        QCOMPARE(n2.negativeChild, 4);
        const auto& n4 = tree.node(4);
        QCOMPARE(n4.component, 5); // Tz
        QCOMPARE(n4.positiveStates, (std::vector<int>{3}));
        QCOMPARE(tree.node(5).leafState(), 3);
        QCOMPARE(tree.node(6).leafState(), 4);
        // Separable by construction: the reported LOO accuracies are high, and the sample counts
        // follow the routing of the training labels.
        QVERIFY(root.looAccuracy > 0.9);
        QVERIFY(n4.looAccuracy > 0.8);
        QCOMPARE(root.sampleCount(), 48);
        QCOMPARE(n2.sampleCount(), 36);
        QCOMPARE(n4.sampleCount(), 24);
        // Candidates are ranked by eq. (1), the chosen split first, and each unordered split
        // appears once per component: 6 x (2^3 - 1) = 42 at the root.
        QCOMPARE(root.candidates.front().component, root.component);
        QCOMPARE(root.candidates.front().positiveStates, root.positiveStates);
        for (size_t i = 1; i < root.candidates.size(); ++i)
            QVERIFY(root.candidates[i - 1].eq1 >= root.candidates[i].eq1);
        QCOMPARE(builder.rankCandidates(std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
                                                         16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28,
                                                         29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41,
                                                         42, 43, 44, 45, 46, 47})
                     .size(),
                 size_t(42));
    }

    void identicalForAnyThreadCountAndRun() {
        const PhaseTrainingData data = knownData(10, 5);
        TrainingSettings s;
        TrainingControl one;
        one.threads = 1;
        TrainingControl four;
        four.threads = 4;
        const Tree a = TreeBuilder(data, s, one).build();
        const Tree b = TreeBuilder(data, s, four).build();
        const Tree c = TreeBuilder(data, s, four).build();
        compareTrees(a, b);
        compareTrees(b, c);
    }

    void globalScopeAndLooSelectionWork() {
        const PhaseTrainingData data = knownData(8, 11);
        TrainingSettings s;
        s.scope = FpcaScope::Global;
        s.selection = Selection::LeaveOneOut;
        TreeBuilder builder(data, s);
        const Tree tree = builder.build();
        for (const auto& fit : builder.globalFpca()) QVERIFY(fit.has_value());
        QCOMPARE(tree.node(0).component, 2);
        QVERIFY(!tree.node(0).fpca.has_value()); // uses the phase's fit
        // Under LOO selection the selection accuracy is the LOO accuracy.
        QCOMPARE(tree.node(0).selectionAccuracy, tree.node(0).looAccuracy);
    }

    void forcedSplitAndLockedNodesSurviveARebuild() {
        const PhaseTrainingData data = knownData(10, 13);
        TrainingSettings s;
        TreeBuilder builder(data, s);
        Tree tree = builder.build();
        // Force the root onto Tx with C = {1, 2}: a worse split, but the editor asked for it.
        ForcedSplit forced;
        forced.component = 3;
        forced.positiveStates = std::vector<int>{1, 2};
        const Tree edited = builder.rebuildSubtree(tree, 0, forced);
        QCOMPARE(edited.node(0).component, 3);
        QCOMPARE(edited.node(0).positiveStates, (std::vector<int>{1, 2}));
        QCOMPARE(edited.node(edited.node(0).positiveChild).states, (std::vector<int>{1, 2}));
        QCOMPARE(edited.nodes.size(), size_t(7));
        for (size_t i = 0; i < edited.nodes.size(); ++i) QCOMPARE(edited.nodes[i].id, int(i));
        // Lock node 4 ({3,4} on Tz) and force it onto Fy: a rebuild from the root keeps the lock.
        tree.nodes[4].locked = true;
        ForcedSplit fy;
        fy.component = 1;
        Tree rebuilt = builder.rebuildSubtree(tree, 2, fy);
        const auto it = std::find_if(rebuilt.nodes.begin(), rebuilt.nodes.end(),
                                     [](const TreeNode& n) { return n.states == std::vector<int>{3, 4}; });
        if (it != rebuilt.nodes.end()) {
            QVERIFY(it->locked);
            QCOMPARE(it->component, 5);
        }
        QCOMPARE(rebuilt.node(2).component, 1);
        // A rebuild without edits reproduces the original tree exactly.
        compareTrees(builder.rebuildSubtree(builder.build(), 0), builder.build());
    }

    void nodeScatterGivesTheStudioItsPoints() {
        const PhaseTrainingData data = knownData(10, 29);
        TrainingSettings s;
        PhaseModel pm;
        pm.phase = Phase::Assembly;
        pm.tSpanSeconds = 2.0;
        TreeBuilder builder(data, s);
        pm.tree = builder.build();
        const TreeNode& n2 = pm.tree.node(2); // {2,3,4} split on Fx
        const NodeScatter own = nodeScatter(pm, n2, data, n2.component, s);
        QCOMPARE(int(own.trialIds.size()), 30);
        QVERIFY(own.isSplitComponent && own.classifier == &n2.classifier);
        QCOMPARE(own.scores.cols(), Eigen::Index(n2.fpca->componentCount()));
        // The stored classifier separates the stored scores: the side of each point matches its
        // label for nearly all training trials.
        int agree = 0;
        for (size_t i = 0; i < own.labels.size(); ++i)
            agree += (own.classifier->decisionValue(own.scores.row(static_cast<Eigen::Index>(i)).transpose()) > 0) ==
                     (own.labels[i] > 0);
        QVERIFY(agree >= 28);
        const NodeScatter other = nodeScatter(pm, n2, data, 3, s);
        QVERIFY(!other.isSplitComponent && other.classifier == nullptr);
        QCOMPARE(other.scores.rows(), Eigen::Index(30));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, nodeScatter(pm, pm.tree.node(1), data, 0, s));
    }

    void cancellationStopsTraining() {
        const PhaseTrainingData data = knownData(8, 17);
        std::atomic<bool> cancel{true};
        TrainingControl control;
        control.cancel = &cancel;
        TrainingSettings s;
        QVERIFY_THROWS_EXCEPTION(Cancelled, TreeBuilder(data, s, control).build());
    }

    void progressReachesEveryNode() {
        const PhaseTrainingData data = knownData(6, 19);
        TrainingSettings s;
        std::vector<int> finished;
        TrainingControl control;
        control.onProgress = [&](const TrainingProgress& p) {
            if (p.candidatesDone == p.candidatesTotal && p.candidatesTotal > 1) finished.push_back(p.nodeId);
        };
        TreeBuilder(data, s, control).build();
        QCOMPARE(finished, (std::vector<int>{0, 2, 4}));
    }

    // One trial per state no longer stops training (method.md 7.6): the nodes fall back to
    // leave-one-out and fewer scores, the smallest become leaves, each said in a warning.
    void tooFewTrialsFallBackWithWarnings() {
        const PhaseTrainingData data = knownData(1, 23);
        TrainingSettings s;
        TreeBuilder builder(data, s);
        const Tree tree = builder.build();
        QVERIFY(!builder.warnings().empty());
        for (const std::string& w : builder.warnings()) QVERIFY2(QString::fromStdString(w).contains("phase assembly, node"), w.c_str());
        for (const TreeNode& n : tree.nodes)
            if (!n.isLeaf()) QCOMPARE(n.states.size(), n.positiveStates.size() + n.negativeStates.size());
        QVERIFY_THROWS_EXCEPTION(DataError, TreeBuilder(PhaseTrainingData{}, s)); // no trials at all
    }
};

QTEST_APPLESS_MAIN(TestTreeBuilder)
#include "tst_treebuilder.moc"
