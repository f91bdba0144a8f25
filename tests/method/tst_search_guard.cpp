// SPDX-License-Identifier: Apache-2.0
// The per-tree search's guard against selection noise (method.md 7.5, search.guard one-se) and
// its repeated fold splits (search.fold_repeats): the trials' shares add up to eq. (1), the
// simplicity order, the one-standard-error rules and the separating rule on constructed scores,
// the guards on 3-state ladder draws where the unguarded choice is poor (more scores than the one
// the data carry; decisions that send every trial to one side), determinism for any thread count,
// and the model's record of the guard.
#include "ModelText.h"
#include "LabelledSets.h"

#include "method/Error.h"
#include "method/ModelFormat.h"
#include "method/NodeSearch.h"
#include "method/SearchGuard.h"
#include "method/SplitAccuracy.h"
#include "method/Trainer.h"

#include <QTest>

#include <random>

using namespace snapid;
using namespace snapid::detail;

namespace {

// Two points, p 1 and p 2 (C and gamma fixed), scored by one node of `n` trials: p 1's shares
// are 0.8 each, p 2's are 0.8 + gain + noise x (alternately +1, -1).
std::vector<NodeGridTable> twoPointTable(int n, double gain, double noise) {
    NodeGridTable t;
    for (int r = 0; r < n; ++r) t.rows.push_back(r);
    t.scores.resize(2);
    t.shares.assign(2, std::vector<double>(static_cast<size_t>(n), 0.8));
    for (int r = 0; r < n; ++r) t.shares[1][static_cast<size_t>(r)] += gain + (r % 2 ? noise : -noise);
    for (size_t i = 0; i < 2; ++i) {
        double sum = 0.0;
        for (double v : t.shares[i]) sum += v;
        t.scores[i].eq1 = sum / n;
    }
    return {t};
}

SearchGrid twoPointGrid() { return SearchGrid{{1, 2}, {1.0}, {0.5}}; }

// The 3-state ladder draws (states 1/3/8, 40 trials each, 20 samples): replica R of
// write_labelled_sets (testing::ladderReplicaTrain), trained as `snapid train --t-span 0.38`.
using testing::ladderReplicaTrain;

TrainingSettings ladderSettings(SearchGuard guard) {
    TrainingSettings s;
    s.tSpanSeconds = testing::shapeDurationSeconds(testing::ladderReplicaShape(0));
    s.searchGuard = guard;
    return s;
}

TrainingControl twoThreads() {
    TrainingControl control;
    control.threads = 2;
    return control;
}

} // namespace

class TestSearchGuard : public QObject {
    Q_OBJECT

private slots:
    void sharesAverageToEq1() {
        std::mt19937_64 engine(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int positives : {0, 3, 7}) {
            std::vector<int> labels;
            std::vector<double> p, decisions;
            for (int i = 0; i < 10; ++i) {
                labels.push_back(i < positives ? 1 : -1);
                p.push_back(u(engine));
                decisions.push_back(p.back() - 0.5);
            }
            const std::vector<double> shares = eq1Shares(labels, p);
            double mean = 0.0;
            for (double s : shares) mean += s / 10.0;
            QVERIFY(std::abs(mean - splitAccuracy(labels, p, decisions).eq1) < 1e-12);
        }
    }

    void simplerMeansFewerScoresThenSmallerGammaThenSmallerC() {
        const SearchGrid grid{{1, 2}, {0.1, 10.0}, {0.05, 2.0}};
        std::vector<ClassifierSetting> ordered;
        for (size_t i : simplestFirst(grid)) ordered.push_back(grid.at(i));
        QCOMPARE(int(ordered.size()), 8);
        QCOMPARE(ordered[0].components, 1);
        QCOMPARE(ordered[0].gamma, 0.05);
        QCOMPARE(ordered[0].C, 0.1);
        QCOMPARE(ordered[1].C, 10.0); // C varies fastest
        QCOMPARE(ordered[2].gamma, 2.0);
        QCOMPARE(ordered[4].components, 2);
    }

    // A gain smaller than its noise is stepped back from; a consistent one is kept; without the
    // guard the best point wins either way.
    void theGuardStepsBackOnlyFromAGainWithinOneStandardError() {
        const SearchGrid grid = twoPointGrid();
        const auto noisy = twoPointTable(40, 0.01, 0.2);
        TreePointChoice c = chooseTreePoint(noisy, grid, SearchGuard::OneSe, 40);
        QCOMPARE(int(c.best), 1);
        QCOMPARE(int(c.chosen), 0);
        QCOMPARE(int(chooseTreePoint(noisy, grid, SearchGuard::None, 40).chosen), 1);
        const auto clear = twoPointTable(40, 0.05, 0.02);
        c = chooseTreePoint(clear, grid, SearchGuard::OneSe, 40);
        QCOMPARE(int(c.best), 1);
        QCOMPARE(int(c.chosen), 1);
    }

    // p 1 at C 0.1 and C 1 both within one standard error of the best (p 2), C 1 the better:
    // one-se takes the simplest point (C 0.1), one-se-scores the best point with fewer scores.
    void fewerScoresTakesTheBestPointOfTheSmallerP() {
        const SearchGrid grid{{1, 2}, {0.1, 1.0}, {0.5}}; // indices: p1 C0.1, p1 C1, p2 C0.1, p2 C1
        NodeGridTable t;
        const int n = 40;
        for (int r = 0; r < n; ++r) t.rows.push_back(r);
        const std::vector<double> mean{0.78, 0.80, 0.79, 0.81};
        t.scores.resize(4);
        t.shares.resize(4);
        for (size_t i = 0; i < 4; ++i) {
            for (int r = 0; r < n; ++r) t.shares[i].push_back(mean[i] + (i == 3 ? (r % 2 ? 0.3 : -0.3) : 0.0));
            t.scores[i].eq1 = mean[i];
        }
        const TreePointChoice simplest = chooseTreePoint({t}, grid, SearchGuard::OneSe, n);
        QCOMPARE(int(simplest.best), 3);
        QCOMPARE(int(simplest.chosen), 0);
        QCOMPARE(int(chooseTreePoint({t}, grid, SearchGuard::OneSeScores, n).chosen), 1);
    }

    // The best eq. (1) at a point whose held-out decisions send a node's every trial to one side
    // (hard balanced accuracy 1/2): Platt's sigmoid ranks them, the tree's walk by sign cannot.
    void separatingSkipsAPointWhoseDecisionsDoNotSeparate() {
        const SearchGrid grid = twoPointGrid();
        auto tables = twoPointTable(40, 0.05, 0.0);
        tables[0].scores[0].balanced = 0.7;
        tables[0].scores[1].balanced = 0.5;
        TreePointChoice c = chooseTreePoint(tables, grid, SearchGuard::Separating, 40);
        QCOMPARE(int(c.best), 1);
        QCOMPARE(int(c.chosen), 0);
        tables[0].scores[1].balanced = 0.6; // both separate: the best
        QCOMPARE(int(chooseTreePoint(tables, grid, SearchGuard::Separating, 40).chosen), 1);
        tables[0].scores[0].balanced = tables[0].scores[1].balanced = 0.5; // neither: the best
        QCOMPARE(int(chooseTreePoint(tables, grid, SearchGuard::Separating, 40).chosen), 1);
    }

    // The ladder's information is one amplitude (method.md 14.4). On replica 3 the best per-tree
    // score is at p 2 (fold noise); one-se-scores takes one score and records the best point.
    void onALadderTheGuardTakesOneScore() {
        const Dataset d = ladderReplicaTrain(3);
        const Model plain = trainModel(d, ladderSettings(SearchGuard::None), twoThreads());
        const Model guarded = trainModel(d, ladderSettings(SearchGuard::OneSeScores), twoThreads());
        const PhaseSearch& p = *plain.phases[0].search;
        const PhaseSearch& g = *guarded.phases[0].search;
        QVERIFY(p.treeSetting->components >= 2);
        QCOMPARE(g.guard, SearchGuard::OneSeScores);
        QCOMPARE(g.treeSetting->components, 1);
        QCOMPARE(g.bestSetting->components, p.treeSetting->components);
        QCOMPARE(g.bestSetting->C, p.treeSetting->C);
        QCOMPARE(g.bestSetting->gamma, p.treeSetting->gamma);
        // The guard changes only the classifiers' setting: the tree's splits are the same.
        QCOMPARE(guarded.phases[0].tree.nodes.size(), plain.phases[0].tree.nodes.size());
        for (size_t i = 0; i < plain.phases[0].tree.nodes.size(); ++i)
            QCOMPARE(guarded.phases[0].tree.nodes[i].states, plain.phases[0].tree.nodes[i].states);
    }

    // Replica 27: the unguarded best point (p 2, C 0.1, gamma 0.05) sends every trial at the root
    // to one side (its leave-one-out hard balanced accuracy is 1/2; 57.2 % of the held-out trials
    // right, method.md 14.4); separating takes a point whose decisions split the root.
    void onALadderSeparatingAvoidsAOneSidedRoot() {
        const Dataset d = ladderReplicaTrain(27);
        const Model plain = trainModel(d, ladderSettings(SearchGuard::None), twoThreads());
        const Model guarded = trainModel(d, ladderSettings(SearchGuard::Separating), twoThreads());
        QVERIFY(plain.phases[0].tree.root().looBalancedAccuracy <= 0.5 + 1e-9);
        QVERIFY(guarded.phases[0].tree.root().looBalancedAccuracy > 0.8);
        const PhaseSearch& g = *guarded.phases[0].search;
        QCOMPARE(g.bestSetting->C, plain.phases[0].search->treeSetting->C);
        QVERIFY(g.treeSetting->C != g.bestSetting->C || g.treeSetting->gamma != g.bestSetting->gamma ||
                g.treeSetting->components != g.bestSetting->components);
    }

    void guardAndRepeatsAreIdenticalForAnyThreadCount() {
        const Dataset d = ladderReplicaTrain(3);
        TrainingSettings s = ladderSettings(SearchGuard::OneSeScores);
        s.searchFoldRepeats = 2;
        TrainingControl one, two;
        one.threads = 1;
        two.threads = 2;
        QCOMPARE(testing::modelTextWithoutTimes(trainModel(d, s, one)), testing::modelTextWithoutTimes(trainModel(d, s, two)));
    }

    // The settings and each phase's search block keep the guard and the best point; files written
    // before the guard existed (neither key) load as the unguarded best point on one split.
    void theModelRecordsTheGuard() {
        TrainingSettings s = ladderSettings(SearchGuard::OneSe);
        s.searchFoldRepeats = 2;
        const Model m = trainModel(ladderReplicaTrain(3), s);
        const nlohmann::json j = modelToJson(m);
        QCOMPARE(j["settings"]["search"]["guard"].get<std::string>(), std::string("one-se"));
        QCOMPARE(j["settings"]["search"]["fold_repeats"].get<int>(), 2);
        QCOMPARE(j["phases"][0]["search"]["guard"].get<std::string>(), std::string("one-se"));
        QVERIFY(j["phases"][0]["search"]["best_setting"].is_object());
        const Model back = modelFromJson(j, "m.json");
        QVERIFY(modelToJson(back) == j);
        QCOMPARE(back.settings.searchGuard, SearchGuard::OneSe);
        QCOMPARE(back.settings.searchFoldRepeats, 2);
        nlohmann::json old = j;
        old["settings"]["search"].erase("guard");
        old["settings"]["search"].erase("fold_repeats");
        old["phases"][0]["search"].erase("guard");
        old["phases"][0]["search"].erase("best_setting");
        const Model older = modelFromJson(old, "old.json");
        QCOMPARE(older.settings.searchGuard, SearchGuard::None);
        QCOMPARE(older.settings.searchFoldRepeats, 1);
        QCOMPARE(older.phases[0].search->guard, SearchGuard::None);
        QVERIFY(!older.phases[0].search->bestSetting.has_value());
        nlohmann::json bad = j;
        bad["settings"]["search"]["guard"] = "two-se";
        QVERIFY_THROWS_EXCEPTION(DataError, modelFromJson(bad, "bad.json"));
    }
};

QTEST_GUILESS_MAIN(TestSearchGuard)
#include "tst_search_guard.moc"
