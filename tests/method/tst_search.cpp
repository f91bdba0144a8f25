// SPDX-License-Identifier: Apache-2.0
// Self-calibrating training (method.md): the search's choice and nested estimate in the model,
// --no-search identical to the fixed-settings training of before, determinism for any thread
// count, and the small-data fallbacks (fewer scores, fewer folds, leave-one-out, a leaf).
#include "ModelText.h"
#include "cell/BatchSimulation.h"
#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"

#include "method/Dataset.h"
#include "method/Error.h"
#include "method/ModelFormat.h"
#include "method/Sha256.h"
#include "method/Trainer.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

using namespace snapid;

namespace {

// A dataset generated here (not by tests/support, which other work changes), so that the
// reference digest below stays tied to the training code alone. `perState[s - 1]` trials of
// state s; each state has its own amplitude per channel, shapes differ per channel.
Dataset fixedDataset(const std::vector<int>& perState, bool probing, uint64_t seed = 5) {
    std::mt19937_64 engine(seed);
    const auto uniform = [&] { return (static_cast<double>(engine() >> 11) + 0.5) / 9007199254740992.0; };
    const auto profile = [&](int state, double duration, double mirror) {
        Profile p;
        const int n = static_cast<int>(std::lround(duration * 100.0)) + 1;
        std::array<double, 6> amp;
        for (int c = 0; c < 6; ++c)
            amp[static_cast<size_t>(c)] = (1.0 + 0.3 * ((state * (c + 2)) % 5)) * (c == 0 ? mirror : 1.0) *
                                          (1.0 + 0.25 * (uniform() - 0.5));
        for (int k = 0; k < n; ++k) {
            const double t = k / 100.0, x = t / duration;
            std::array<double, 6> w;
            for (int c = 0; c < 6; ++c)
                w[static_cast<size_t>(c)] = amp[static_cast<size_t>(c)] * std::sin(3.0 * x * (1 + c % 3) + 0.2 * state) +
                                            0.15 * (uniform() - 0.5);
            p.append(t, w);
        }
        return p;
    };
    Dataset d;
    d.name = "search fixture";
    d.created = "2026-12-24T00:00:00Z";
    d.sampleRateHz = 100.0;
    for (size_t s = 0; s < perState.size(); ++s)
        for (int i = 0; i < perState[s]; ++i) {
            Trial t;
            t.id = "s" + std::to_string(s + 1) + "_" + std::to_string(i);
            t.state = static_cast<int>(s + 1);
            t.phases[Phase::Assembly] = profile(t.state.value(), 2.2, 1.0);
            if (probing) {
                t.phases[Phase::ProbePx] = profile(t.state.value(), 1.1, 1.0);
                t.phases[Phase::ProbeNx] = profile(t.state.value(), 1.1, -1.0);
            }
            for (const auto& [phase, pr] : t.phases)
                t.phaseFiles[phase] = "trials/" + t.id + "_" + std::string(phaseKey(phase)) + ".csv";
            d.trials.push_back(std::move(t));
        }
    return d;
}

// A model file's text less the lines that name when and by what it was made.
std::string withoutProvenance(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line, out;
    while (std::getline(in, line))
        if (line.find("\"created_utc\"") == std::string::npos && line.find("\"snapid_version\"") == std::string::npos &&
            line.find("\"training_s\"") == std::string::npos)
            out += line + "\n";
    return out;
}

bool anyWarningContains(const Model& m, const std::string& text) {
    for (const auto& pm : m.phases)
        for (const auto& w : pm.trainingWarnings)
            if (w.find(text) != std::string::npos) return true;
    return false;
}

} // namespace

class TestSearch : public QObject {
    Q_OBJECT

private slots:
    // The reference digest was taken from the fixed-settings training before the search existed
    // (commit 4756a65): its `snapid train` on this fixture, the provenance lines dropped, then
    // sha256sum (32e8f5d6...). Model schema 2 stores t_span once: the file of schema 1 with its
    // three per-phase "t_span_s" lines dropped and "schema_version" 2 gives the digest below
    // (checked against the schema-1 binary's file line by line when the schema changed). To redo it: SNAPID_SEARCH_FIXTURE=DIR ./tst_search noSearchIsTheFixedSettingsTraining
    // writes the fixture to DIR; train it with that snapid and hash withoutProvenance's lines.
    void noSearchIsTheFixedSettingsTraining() {
        QTemporaryDir dir;
        const auto folder = std::filesystem::path(dir.path().toStdString()) / "fixture";
        const Dataset written = fixedDataset({9, 8, 8, 7}, true);
        saveDataset(written, folder);
        if (const char* keep = std::getenv("SNAPID_SEARCH_FIXTURE")) saveDataset(written, keep);
        TrainingSettings s;
        s.search = false;
        TrainingControl c;
        c.threads = 2;
        const Model m = trainModel(loadDataset(folder), s, c);
        const auto file = folder.parent_path() / "model.json";
        saveModel(m, file);
        const std::string text = withoutProvenance(file);
        QVERIFY(text.find("\"search\"") == std::string::npos);
        QCOMPARE(QString::fromStdString(sha256Hex(text)),
                 QStringLiteral("1387fd0832aa07c012b08c903b3e7a725283acee10bd254b763be3269baee18e"));
    }

    void searchIsIdenticalForAnyThreadCount() {
        const Dataset d = fixedDataset({10, 9, 9}, true, 8);
        for (SearchScope scope : {SearchScope::Tree, SearchScope::Node}) {
            TrainingSettings s;
            s.searchScope = scope;
            TrainingControl one, two;
            one.threads = 1;
            two.threads = 2;
            QCOMPARE(testing::modelTextWithoutTimes(trainModel(d, s, one)), testing::modelTextWithoutTimes(trainModel(d, s, two)));
        }
    }

    void theChoiceAndEstimateAreInTheModel() {
        const Dataset d = fixedDataset({12, 11, 10, 10}, true, 9);
        const Model m = trainModel(d, TrainingSettings{});
        QVERIFY(m.settings.search);
        for (const PhaseModel& pm : m.phases) {
            QVERIFY(pm.search.has_value());
            QCOMPARE(pm.search->scope, SearchScope::Tree);
            QVERIFY(pm.search->treeSetting.has_value());
            QCOMPARE(int(pm.search->foldSuccess.size()), 5);
            QVERIFY(pm.search->success >= 0.0 && pm.search->success <= 1.0);
            const ClassifierSetting t = *pm.search->treeSetting;
            QVERIFY(std::find(m.settings.svm.gridC.begin(), m.settings.svm.gridC.end(), t.C) != m.settings.svm.gridC.end());
            for (const TreeNode& n : pm.tree.nodes) {
                if (n.isLeaf()) continue;
                QCOMPARE(n.classifier.svm.C, t.C); // the tree's one setting in every node
                QCOMPARE(n.classifier.svm.gamma, t.gamma);
                QCOMPARE(n.fpca->componentCount(), t.components);
            }
        }
        // Round trip keeps the block; a file without the search's keys (older, or --no-search)
        // loads as a fixed-settings model.
        const nlohmann::json j = modelToJson(m);
        const Model back = modelFromJson(j, "model.json");
        QCOMPARE(modelToJson(back), j);
        nlohmann::json old = j;
        old["settings"].erase("search");
        for (auto& phase : old["phases"]) phase.erase("search");
        const Model older = modelFromJson(old, "old.json");
        QVERIFY(!older.settings.search);
        QVERIFY(!older.phases[0].search.has_value());
        nlohmann::json bad = j;
        bad["phases"][0]["search"]["held_out"]["success"] = 1.5;
        QVERIFY_THROWS_EXCEPTION(DataError, modelFromJson(bad, "bad.json"));
    }

    // Three trials at the root: 3 folds (of 5) leave 2 curves per fold fit, so 1 score.
    void aThreeTrialNodeUsesOneScore() {
        const Model m = trainModel(fixedDataset({2, 1}, false), TrainingSettings{});
        QVERIFY(anyWarningContains(m, "node 0: 3 trials: 3 folds instead of 5"));
        QVERIFY(anyWarningContains(m, "node 0: 3 trials: 1 fPCA score instead of 2"));
        QCOMPARE(m.phases[0].tree.root().fpca->componentCount(), 1);
        TrainingSettings fixed;
        fixed.search = false;
        QCOMPARE(trainModel(fixedDataset({2, 1}, false), fixed).phases[0].tree.root().fpca->componentCount(), 1);
    }

    // k = 2 on three trials leaves one curve per fold fit: leave-one-out instead.
    void twoFoldsFallBackToLeaveOneOut() {
        TrainingSettings s;
        s.folds = 2;
        const Model m = trainModel(fixedDataset({2, 1}, false), s);
        QVERIFY(anyWarningContains(m, "node 0: 3 trials: leave-one-out instead of 2 folds"));
        QCOMPARE(m.phases[0].tree.internalNodeCount(), 1);
    }

    // p = 1 asked for and k = 2: the smallest node still trains.
    void oneScoreAndTwoFoldsTrain() {
        TrainingSettings s;
        s.fpca.components = 1;
        s.folds = 2;
        const Model m = trainModel(fixedDataset({4, 3, 2}, false), s);
        QVERIFY(m.phases[0].tree.internalNodeCount() >= 1);
        QCOMPARE(modelToJson(modelFromJson(modelToJson(m), "m.json")), modelToJson(m));
    }

    void twoTrialsMakeALeaf() {
        const Model m = trainModel(fixedDataset({1, 1}, false), TrainingSettings{});
        const Tree& tree = m.phases[0].tree;
        QCOMPARE(int(tree.nodes.size()), 1);
        QCOMPARE(tree.root().leafState(), 1); // a tie goes to the lower state
        QVERIFY(anyWarningContains(m, "2 trial(s) are too few to cross-validate a split: a leaf of state 1"));
        QVERIFY(anyWarningContains(m, "state(s) 2 cannot be identified by this tree"));
        modelFromJson(modelToJson(m), "m.json"); // a valid model
    }

    // One trial per state: the root is cross-validated by leave-one-out with one score, its
    // two-trial child becomes a leaf.
    void threeStatesOfOneTrialEachTrain() {
        try {
            const Model m = trainModel(fixedDataset({1, 1, 1}, false), TrainingSettings{});
            QCOMPARE(m.phases[0].tree.internalNodeCount(), 1);
            QVERIFY(anyWarningContains(m, "too few to cross-validate a split"));
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
    }

    // A node deep in the tree with two trials becomes a leaf; its ancestors stop naming the
    // state it dropped, so the model stays valid.
    void aTwoTrialNodeInsideTheTreeBecomesALeaf() {
        const Model m = trainModel(fixedDataset({8, 8, 1, 1}, false), TrainingSettings{});
        QVERIFY(anyWarningContains(m, "too few to cross-validate a split"));
        const Model back = modelFromJson(modelToJson(m), "m.json");
        std::set<int> leaves;
        for (const TreeNode& n : back.phases[0].tree.nodes)
            if (n.isLeaf()) QVERIFY(leaves.insert(n.leafState()).second);
        QCOMPARE(int(leaves.size()), 3);
        QCOMPARE(back.phases[0].tree.root().states.size(), size_t(3));
    }

    // Before the fallbacks this plan failed ("phase probe_px, node 5: only 2 trials left to fit
    // 2 fPCA components"), and so did p = 1 and k = 2.
    void aTwentyFiveOffsetPlanTrains() {
        cell::CampaignSettings cs;
        cell::GridPlanSettings g;
        g.stepX_mm = 1.0;
        g.stepTheta_deg = 1.0;
        cs.patterns = cell::gridOffsets(g);
        cs.seed = 11;
        const auto plan = cell::makeCampaignPlan(cs, cell::PartDescription::fourHookBox());
        const Dataset d = cell::simulatePlan(plan.trials, "25 offsets");
        QCOMPARE(int(d.trials.size()), 25);
        TrainingControl c;
        c.threads = 2;
        for (int variant = 0; variant < 3; ++variant) {
            TrainingSettings s;
            if (variant == 1) s.fpca.components = 1;
            if (variant == 2) s.folds = 2;
            const Model m = trainModel(d, s, c);
            QCOMPARE(int(m.phases.size()), 3);
            QVERIFY(variant == 1 || anyWarningContains(m, "fPCA score"));
        }
    }
};

QTEST_GUILESS_MAIN(TestSearch)
#include "tst_search.moc"
