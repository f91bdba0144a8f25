// SPDX-License-Identifier: Apache-2.0
// How a tree trained with the search is walked (method.md 10, search.walk): by the sign of each
// node's decision value (the paper's), by the side of P = 1/2 of its Platt sigmoid, the
// probability eq. (1) scored the split with, or (the default) by the sign where the node's
// held-out decisions separate its trials and else by the probability. The known answer: a 3-state
// ladder draw whose chosen point sends nearly every held-out trial to one side of the root by
// sign, while its sigmoid still splits them; the record in the model; --no-search and thread
// counts unaffected.
#include "ModelText.h"
#include "LabelledSets.h"

#include "method/Error.h"
#include "method/Evaluation.h"
#include "method/Identifier.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QTest>

#include <algorithm>

using namespace snapid;

namespace {

// tst_search_guard's draws: replica R of write_labelled_sets' ladder-3, held out: its 200 trials
// per state (testing::ladderReplicaTrain / ladderReplicaValid).
using testing::ladderReplicaTrain;
using testing::ladderReplicaValid;

// As `snapid train --t-span 0.38` (the replicas script's settings.txt).
TrainingSettings ladderSettings(NodeWalk walk) {
    TrainingSettings s;
    s.tSpanSeconds = testing::shapeDurationSeconds(testing::ladderReplicaShape(0));
    s.walk = walk;
    return s;
}

TrainingControl threads(int n) {
    TrainingControl control;
    control.threads = n;
    return control;
}

// The held-out trials the root sends to its positive child.
int positiveAtRoot(const Model& model, const Dataset& valid) {
    int positive = 0;
    for (const Trial& t : valid.trials) {
        const PhasePath path = identifyPhase(*model.phase(Phase::Assembly), t.phase(Phase::Assembly), t.id);
        positive += path.visits.front().positiveSide;
    }
    return positive;
}

double finalSuccess(const Model& model, const Dataset& valid) {
    return evaluateModel(model, valid, IdentifySettings{}, 2).rates.combinedRate();
}

} // namespace

class TestNodeWalk : public QObject {
    Q_OBJECT

private slots:
    // Replica 27 (method.md 14.4): the search's point (p 2, C 0.1, gamma 0.05) gives the root
    // decisions of one sign on nearly every held-out trial, 57.2 % right walked by sign (the Bayes rule:
    // 85.3 %). The same classifier walked by its sigmoid splits the root and identifies as the
    // other draws do. Training is the same either way: only the walk (and what is fitted on the
    // out-of-fold walks: the calibration and the chosen rule) differs.
    void aOneSidedRootIsSplitByTheProbabilityWalk() {
        const Dataset train = ladderReplicaTrain(27);
        const Dataset valid = ladderReplicaValid(27);
        const Model bySign = trainModel(train, ladderSettings(NodeWalk::Sign), threads(2));
        const Model byProbability = trainModel(train, ladderSettings(NodeWalk::Probability), threads(2));
        const TreeNode& root = bySign.phases[0].tree.root();
        const TreeNode& same = byProbability.phases[0].tree.root();
        QCOMPARE(same.positiveStates, root.positiveStates);
        QCOMPARE(same.classifier.svm.C, root.classifier.svm.C);
        QCOMPARE(same.classifier.sigmoid.A, root.classifier.sigmoid.A);
        QCOMPARE(same.classifier.sigmoid.B, root.classifier.sigmoid.B);
        QVERIFY(root.classifier.sigmoid.A < 0.0); // a sigmoid with a slope: it ranks the trials

        const int n = int(valid.trials.size());
        const int signPositive = positiveAtRoot(bySign, valid);
        const int probabilityPositive = positiveAtRoot(byProbability, valid);
        qInfo("replica 27, held-out trials on the root's positive side: by sign %d, by probability %d of %d",
              signPositive, probabilityPositive, n);
        // By sign (nearly) every trial goes to one side: 2 % of them at most.
        QVERIFY(std::min(signPositive, n - signPositive) <= n / 50);
        QVERIFY2(probabilityPositive > n / 5 && probabilityPositive < n - n / 5,
                 qPrintable(QString::number(probabilityPositive)));

        const double signRate = finalSuccess(bySign, valid);
        const double probabilityRate = finalSuccess(byProbability, valid);
        qInfo("replica 27, final decision: by sign %.1f %%, by probability %.1f %%", 100 * signRate,
              100 * probabilityRate);
        QVERIFY(signRate < 0.70);
        QVERIFY(probabilityRate >= 0.80);
    }

    // sign-else-probability: the root of draw 27, whose leave-one-out decisions do not separate
    // its trials (hard balanced accuracy 1/2), is walked by probability; a draw whose nodes all
    // separate is walked, and decided, exactly as by sign.
    void theSignIsKeptWhereItSeparates() {
        const Dataset valid = ladderReplicaValid(27);
        const Model hybrid = trainModel(ladderReplicaTrain(27), ladderSettings(NodeWalk::SignElseProbability), threads(2));
        QVERIFY(hybrid.phases[0].tree.root().looBalancedAccuracy <= 0.5);
        const int n = int(valid.trials.size());
        const int positive = positiveAtRoot(hybrid, valid);
        QVERIFY2(positive > n / 5 && positive < n - n / 5, qPrintable(QString::number(positive)));
        const double rate = finalSuccess(hybrid, valid);
        qInfo("replica 27, final decision: sign where it separates, else by probability %.1f %%", 100 * rate);
        QVERIFY(rate >= 0.80);

        const Model sign = trainModel(ladderReplicaTrain(3), ladderSettings(NodeWalk::Sign), threads(2));
        const Model kept = trainModel(ladderReplicaTrain(3), ladderSettings(NodeWalk::SignElseProbability), threads(2));
        for (const TreeNode* node : sign.phases[0].tree.internalNodes()) QVERIFY(node->looBalancedAccuracy > 0.5);
        const auto a = evaluateModel(sign, ladderReplicaValid(3), IdentifySettings{}, 2);
        const auto b = evaluateModel(kept, ladderReplicaValid(3), IdentifySettings{}, 2);
        for (size_t i = 0; i < a.trials.size(); ++i) QCOMPARE(b.trials[i].decision.state, a.trials[i].decision.state);
    }

    // Walked by probability, the side taken is the more probable one at every node, and the
    // visit's score (the decision value less the sigmoid's boundary) is positive exactly there.
    void theSideTakenIsTheMoreProbable() {
        const Model m = trainModel(ladderReplicaTrain(27), ladderSettings(NodeWalk::Probability), threads(2));
        const Dataset valid = ladderReplicaValid(27);
        for (const Trial& t : valid.trials) {
            const PhasePath path = identifyPhase(*m.phase(Phase::Assembly), t.phase(Phase::Assembly), t.id);
            for (const NodeVisit& v : path.visits) {
                QVERIFY(v.probability >= 0.5 - 1e-12);
                QCOMPARE(v.positiveSide, v.score > 0.0);
            }
        }
    }

    // The settings and each phase's search block keep the walk; files written before it (no key)
    // walk by the sign; an unknown walk is refused naming the field.
    void theModelRecordsTheWalk() {
        const Model m = trainModel(ladderReplicaTrain(3), ladderSettings(NodeWalk::Probability), threads(2));
        const nlohmann::json j = modelToJson(m);
        QCOMPARE(j["settings"]["search"]["walk"].get<std::string>(), std::string("probability"));
        QCOMPARE(j["phases"][0]["search"]["walk"].get<std::string>(), std::string("probability"));
        const Model back = modelFromJson(j, "m.json");
        QVERIFY(modelToJson(back) == j);
        QCOMPARE(back.settings.walk, NodeWalk::Probability);
        QCOMPARE(back.phases[0].search->walk, NodeWalk::Probability);
        nlohmann::json old = j;
        old["settings"]["search"].erase("walk");
        old["phases"][0]["search"].erase("walk");
        const Model older = modelFromJson(old, "old.json");
        QCOMPARE(older.settings.walk, NodeWalk::Sign);
        QCOMPARE(older.phases[0].search->walk, NodeWalk::Sign);
        nlohmann::json bad = j;
        bad["phases"][0]["search"]["walk"] = "majority";
        try {
            modelFromJson(bad, "bad.json");
            QFAIL("an unknown walk was accepted");
        } catch (const DataError& e) {
            QVERIFY2(QString(e.what()).contains("walk"), e.what());
        }
    }

    // --no-search keeps the paper's fixed training and walk whatever the setting says.
    void withoutTheSearchTheWalkIsTheSign() {
        TrainingSettings sign = ladderSettings(NodeWalk::Sign), probability = ladderSettings(NodeWalk::Probability);
        sign.search = probability.search = false;
        const Model a = trainModel(ladderReplicaTrain(27), sign, threads(2));
        const Model b = trainModel(ladderReplicaTrain(27), probability, threads(2));
        QVERIFY(!b.phases[0].search.has_value());
        QCOMPARE(testing::modelTextWithoutTimes(b), testing::modelTextWithoutTimes(a));
    }

    // The default (sign-else-probability) walks draw 27's root by probability, the rest by sign.
    void theWalkIsIdenticalForAnyThreadCount() {
        TrainingSettings s = ladderSettings(NodeWalk::Sign);
        s.walk = TrainingSettings{}.walk;
        QCOMPARE(s.walk, NodeWalk::SignElseProbability);
        for (NodeWalk walk : {NodeWalk::SignElseProbability, NodeWalk::Probability}) {
            s.walk = walk;
            QCOMPARE(testing::modelTextWithoutTimes(trainModel(ladderReplicaTrain(27), s, threads(1))),
                     testing::modelTextWithoutTimes(trainModel(ladderReplicaTrain(27), s, threads(2))));
        }
    }
};

QTEST_GUILESS_MAIN(TestNodeWalk)
#include "tst_node_walk.moc"
