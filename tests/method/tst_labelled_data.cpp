// SPDX-License-Identifier: Apache-2.0
// Any labelled F/T data (issue 13, item 6): sets with 2..9 of the nine states, short profiles
// (15-30 samples), no offsets and no probing phases load, train, identify and evaluate; a
// separable 3-class set is identified almost perfectly on held-out trials, and an amplitude
// ladder whose Bayes-optimal rate is known is identified near that rate and never beyond it.
#include "LabelledSets.h"

#include "method/Error.h"
#include "method/Evaluation.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

using namespace snapid;
using namespace snapid::testing;
namespace fs = std::filesystem;

Q_DECLARE_METATYPE(snapid::testing::LabelledSetShape)

namespace {

// Through the disk, as data from another tool arrives.
Dataset roundTrip(const Dataset& d, const fs::path& folder) {
    saveDataset(d, folder);
    return loadDataset(folder);
}

std::set<int> leafStates(const PhaseModel& phase) {
    std::set<int> states;
    for (const TreeNode& n : phase.tree.nodes)
        if (n.isLeaf()) states.insert(n.leafState());
    return states;
}

std::string messageOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const DataError& e) {
        return e.what();
    }
    return "(no DataError)";
}

TrainingControl twoThreads() {
    TrainingControl control;
    control.threads = 2;
    return control;
}

void writeText(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

} // namespace

class TestLabelledData : public QObject {
    Q_OBJECT
private slots:
    void eachShapeLoadsTrainsIdentifiesEvaluates_data() {
        QTest::addColumn<LabelledSetShape>("shape");
        QTest::newRow("2 states, 15 samples") << LabelledSetShape{{1, 4}, 20, 15, 50.0, 3};
        QTest::newRow("3 states, 20 samples") << LabelledSetShape{{2, 5, 7}, 20, 20, 50.0, 4};
        QTest::newRow("5 states, 30 samples") << LabelledSetShape{{1, 3, 4, 6, 8}, 16, 30, 100.0, 5};
        QTest::newRow("9 states, 15 samples") << LabelledSetShape{{1, 2, 3, 4, 5, 6, 7, 8, 9}, 12, 15, 50.0, 6};
    }
    void eachShapeLoadsTrainsIdentifiesEvaluates() {
        QFETCH(LabelledSetShape, shape);
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const Dataset train = roundTrip(separableSet(shape), root / "train");
        LabelledSetShape heldOutShape = shape;
        heldOutShape.seed += 1000;
        const Dataset heldOut = roundTrip(separableSet(heldOutShape), root / "held-out");

        QCOMPARE(train.trials.size(), shape.states.size() * size_t(shape.trialsPerState));
        for (const Trial& t : train.trials) {
            QVERIFY(!t.offset && !t.outcome);
            QCOMPARE(t.phases.size(), size_t(1));
            QCOMPARE(t.phase(Phase::Assembly).size(), size_t(shape.samples));
        }

        const Model model = trainModel(train, settingsForShape(shape), twoThreads());
        QCOMPARE(model.phases.size(), size_t(1)); // no probing phases, no probing trees
        const std::set<int> states(shape.states.begin(), shape.states.end());
        QCOMPARE(leafStates(model.phases.front()), states);

        // The model file holds states that are not 1..K and a grid of 15 points.
        const fs::path modelFile = root / "model.json";
        saveModel(model, modelFile);
        const Model loaded = loadModel(modelFile);
        const Decision one = identifyTrial(loaded, heldOut.trials.front().phases, {}, heldOut.trials.front().id);
        QVERIFY(states.count(one.state));
        QVERIFY(!one.probed);

        const EvaluationReport report = evaluateModel(loaded, heldOut, {}, 2);
        QCOMPARE(report.rates.trials, int(heldOut.trials.size()));
        QCOMPARE(report.rates.probingTrials, 0);
        QCOMPARE(report.rates.probed, 0);
        QCOMPARE(report.rates.combinedCorrect, report.rates.assemblyCorrect);
        QVERIFY2(report.rates.assemblyRate() >= 0.95, qPrintable(QString::number(report.rates.assemblyRate())));
        QCOMPARE(report.perOffset.size(), states.size()); // one row per state, offset unknown
        for (const OffsetRow& row : report.perOffset) QVERIFY(!row.offset);
    }

    // Known by construction: three states far apart; 300 held-out trials.
    void separableThreeClassesNearlyPerfect() {
        const LabelledSetShape shape{{2, 5, 7}, 30, 15, 50.0, 11};
        LabelledSetShape heldOutShape = shape;
        heldOutShape.trialsPerState = 100;
        heldOutShape.seed = 12;
        const Model model = trainModel(separableSet(shape), settingsForShape(shape), twoThreads());
        const EvaluationReport report = evaluateModel(model, separableSet(heldOutShape), {}, 2);
        QCOMPARE(report.rates.trials, 300);
        QVERIFY2(report.rates.assemblyCorrect >= 297, qPrintable(QString::number(report.rates.assemblyCorrect)));
    }

    // A harder set with a known optimum: 3 states on an Fz amplitude ladder, neighbours 2.5
    // standard deviations apart, so no classifier can expect more than 85.9 % (Bayes; the Bayes
    // rule itself gets 86.0 % of these 600 held-out trials). SnapID measured 85.3 % (train seed
    // 21, held-out seed 22); the floor is that less 2 points, the ceiling the Bayes rate plus 3
    // binomial standard errors.
    void ladderNearBayesRate() {
        const double separation = 2.5;
        const LabelledSetShape shape{{1, 3, 8}, 40, 20, 50.0, 21};
        LabelledSetShape heldOutShape = shape;
        heldOutShape.trialsPerState = 200;
        heldOutShape.seed = 22;
        const double bayes = ladderBayesRate(3, separation);
        QVERIFY(std::abs(bayes - 0.8592) < 5e-4);
        const Dataset heldOut = ladderSet(heldOutShape, separation);
        const double standardError = std::sqrt(bayes * (1 - bayes) / double(heldOut.trials.size()));
        // The generator keeps its promise: the Bayes rule itself reaches the Bayes rate.
        int bayesCorrect = 0;
        for (const Trial& t : heldOut.trials)
            bayesCorrect += ladderBayesState(heldOutShape, separation, t.phase(Phase::Assembly)) == *t.state;
        const double bayesMeasured = double(bayesCorrect) / double(heldOut.trials.size());
        QVERIFY2(std::abs(bayesMeasured - bayes) <= 3.0 * standardError, qPrintable(QString::number(bayesMeasured)));

        const Model model = trainModel(ladderSet(shape, separation), settingsForShape(shape), twoThreads());
        const EvaluationReport report = evaluateModel(model, heldOut, {}, 2);
        const double rate = report.rates.assemblyRate();
        const double ceiling = bayes + 3.0 * standardError;
        qInfo("ladder: SnapID %.1f %% held out, the Bayes rule %.1f %%, Bayes-optimal %.1f %%", 100 * rate,
              100 * bayesMeasured, 100 * bayes);
        QVERIFY2(rate <= ceiling, qPrintable(QString::number(rate)));
        QVERIFY2(rate >= 0.833, qPrintable(QString::number(rate)));
    }

    // The 5-state ladder of method.md 14.4 (states 1/2/4/6/9, 15 samples, neighbours 3 standard
    // deviations apart, Bayes-optimal 89.3 %), on three fresh draws (train seeds 101, 201, 301,
    // held out seed + 1; never the documented seed 31): the defaults (the search) are at least
    // the paper's fixed settings over the three draws together, and each draw stays above its
    // measured figure less 2 points (88.0, 90.4, 91.2 %) and at most 3 standard errors above the
    // Bayes rule on it.
    void fiveStateLadderSearchAtLeastFixedSettings() {
        const double separation = 3.0;
        int searched = 0, fixed = 0, total = 0;
        const std::map<uint64_t, double> floors{{101, 0.860}, {201, 0.884}, {301, 0.892}};
        for (const auto& [seed, floor] : floors) {
            const LabelledSetShape shape{{1, 2, 4, 6, 9}, 30, 15, 50.0, seed};
            LabelledSetShape heldOutShape = shape;
            heldOutShape.trialsPerState = 100;
            heldOutShape.seed = seed + 1;
            const Dataset train = ladderSet(shape, separation), heldOut = ladderSet(heldOutShape, separation);
            int bayesCorrect = 0;
            for (const Trial& t : heldOut.trials)
                bayesCorrect += ladderBayesState(heldOutShape, separation, t.phase(Phase::Assembly)) == *t.state;
            TrainingSettings paper = settingsForShape(shape);
            paper.search = false;
            const int withSearch =
                evaluateModel(trainModel(train, settingsForShape(shape), twoThreads()), heldOut, {}, 2).rates.combinedCorrect;
            const int withFixed = evaluateModel(trainModel(train, paper, twoThreads()), heldOut, {}, 2).rates.combinedCorrect;
            const double n = double(heldOut.trials.size()), bayes = bayesCorrect / n;
            qInfo("5-state ladder, seed %llu: defaults %.1f %%, fixed settings %.1f %%, the Bayes rule %.1f %%",
                  static_cast<unsigned long long>(seed), 100 * withSearch / n, 100 * withFixed / n, 100 * bayes);
            QVERIFY2(withSearch / n >= floor, qPrintable(QString::number(withSearch / n)));
            QVERIFY2(withSearch / n <= bayes + 3.0 * std::sqrt(bayes * (1 - bayes) / n), qPrintable(QString::number(withSearch)));
            searched += withSearch;
            fixed += withFixed;
            total += int(n);
        }
        QVERIFY2(searched >= fixed, qPrintable(QString("%1 < %2 of %3").arg(searched).arg(fixed).arg(total)));
    }

    // Truly invalid data: every refusal names the file, the field or the trial and phase.
    void invalidDataNamesWhatIsWrong() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const LabelledSetShape shape{{2, 5}, 6, 15, 50.0, 1};
        const Dataset d = separableSet(shape);

        // Profiles of 0.28 s cannot be cut at the default t_span of 2 s.
        const std::string tooShort = messageOf([&] { trainModel(d, TrainingSettings{}); });
        QVERIFY2(tooShort.find("trial t0000, phase assembly") != std::string::npos, tooShort.c_str());

        // One state is not a classification problem.
        Dataset single = d;
        for (Trial& t : single.trials) t.state = 5;
        const std::string oneState = messageOf([&] { trainModel(single, settingsForShape(shape)); });
        QVERIFY2(oneState.find("1 state(s)") != std::string::npos, oneState.c_str());

        // No labels at all.
        Dataset unlabelled = d;
        for (Trial& t : unlabelled.trials) t.state.reset();
        const std::string noLabels = messageOf([&] { trainModel(unlabelled, settingsForShape(shape)); });
        QVERIFY2(noLabels.find("labelled") != std::string::npos, noLabels.c_str());

        // A state outside 1..9 names the field.
        saveDataset(d, root / "bad-state");
        {
            std::ifstream in(root / "bad-state" / "dataset.json");
            std::string text((std::istreambuf_iterator<char>(in)), {});
            text.replace(text.find("\"state\": 2"), 10, "\"state\": 10");
            writeText(root / "bad-state" / "dataset.json", text);
        }
        const std::string badState = messageOf([&] { loadDataset(root / "bad-state"); });
        QVERIFY2(badState.find("dataset.json: trials[0].state: expected an integer in 1..9, got 10") != std::string::npos,
                 badState.c_str());

        // A CSV of another tool with a missing column names the file and the line.
        saveDataset(d, root / "bad-csv");
        writeText(root / "bad-csv" / "trials" / "t0001_assembly.csv", "t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.02,1,2,3,4,5\n");
        const std::string badCsv = messageOf([&] { loadDataset(root / "bad-csv"); });
        QVERIFY2(badCsv.find("t0001_assembly.csv:3: expected 7 columns, got 6") != std::string::npos, badCsv.c_str());

        // A single-sample profile cannot be resampled: the trial and phase are named.
        Dataset oneSample = d;
        Profile& p = oneSample.trials[3].phases[Phase::Assembly];
        p.t.resize(1);
        for (auto& c : p.channels) c.resize(1);
        const std::string resample = messageOf([&] { trainModel(oneSample, settingsForShape(shape)); });
        QVERIFY2(resample.find("trial t0003, phase assembly") != std::string::npos, resample.c_str());
    }
};

QTEST_GUILESS_MAIN(TestLabelledData)
#include "tst_labelled_data.moc"
