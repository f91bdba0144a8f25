// SPDX-License-Identifier: Apache-2.0
// What the tree editor shows of trials: the decision path of a selected trial or of a run (with
// its badges and under-threshold marks, drawn), and a live collection's growing dataset, where
// each appended trial leaves the editor as one given the whole dataset would be.
#include "TreeEditorFixtures.h"

#include "common/TrialSelection.h"
#include "treeeditor/TreeCanvas.h"

#include "method/Identifier.h"

#include <QImage>
#include <QUndoStack>

using namespace snapid;
using namespace snapid::widgets;
using namespace snapid::widgets::treeeditor_test;

class TestTreeEditorPaths : public QObject, TreeEditorFixture {
    Q_OBJECT

    // What the editor derives from its data: per phase, whether it can retrain (and why not) and
    // the nodes on the selected trial's path with their badges.
    QStringList derivedFromData(TreeEditorWidget& w) {
        QStringList out;
        const Phase shown = w.currentPhase();
        for (const PhaseModel& pm : w.model().phases) {
            w.setCurrentPhase(pm.phase);
            QStringList path;
            for (const TreeNode& n : pm.tree.nodes)
                if (w.canvas()->isOnPath(n.id)) path << QStringLiteral("%1 %2").arg(n.id).arg(w.canvas()->pathBadge(n.id));
            out << QStringLiteral("%1: '%2' path %3")
                       .arg(QString::fromUtf8(phaseKey(pm.phase).data()), w.retrainUnavailableReason(), path.join(u','));
        }
        w.setCurrentPhase(shown);
        return out;
    }

private slots:
    void initTestCase() { setUpSuite("tst_widget_treeeditor_paths"); }
    void init() { resetViewSettings(); }

    void selectingATrialDrawsItsPath() {
        TreeEditorWidget w;
        TrialSelection selection;
        w.setSelection(&selection);
        QVERIFY(showWithModel(w));
        const TreeCanvas* canvas = w.canvas();
        QVERIFY(!canvas->isOnPath(0));
        const Trial& trial = _data.trials.back();
        selection.selectOne(QString::fromStdString(trial.id));
        const Decision d = identifyTrial(_model, trial.phases, IdentifySettings{}, trial.id);
        int at = 0;
        for (const NodeVisit& v : d.assembly.visits) {
            QVERIFY(canvas->isOnPath(at));
            at = v.positiveSide ? _model.phase(Phase::Assembly)->tree.node(at).positiveChild
                                : _model.phase(Phase::Assembly)->tree.node(at).negativeChild;
        }
        QVERIFY(canvas->isOnPath(at));
        QCOMPARE(_model.phase(Phase::Assembly)->tree.node(at).leafState(), d.assembly.state);
        // A run's decision replaces it and stays when the selection is cleared; a trial's goes.
        selection.clear();
        QVERIFY(!canvas->isOnPath(0));
        w.setDecision(d, IdentifySettings{});
        selection.clear();
        QVERIFY(canvas->isOnPath(0));
        // An unknown trial (not in the model's dataset) draws nothing and keeps what was there.
        selection.selectOne(QStringLiteral("no-such-trial"));
        QVERIFY(canvas->isOnPath(0));
    }

    void decisionPathIsHighlighted() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        IdentifySettings settings;
        settings.accuracyThreshold = 0.9;
        const Trial& trial = _data.trials.front();
        const Decision d = identifyTrial(_model, trial.phases, settings, trial.id);
        QVERIFY(!d.assembly.visits.empty());
        w.setDecision(d, settings);
        const TreeCanvas* canvas = w.canvas();
        const Tree& tree = _model.phase(Phase::Assembly)->tree;
        // The badges follow the core's rule (the model's choice applied): some node is marked
        // exactly when the path is uncertain, and the marked ones are those under the thresholds.
        const IdentifySettings effective = effectiveSettings(d.assembly, settings);
        const bool uncertain = d.assembly.uncertain(settings);
        bool anyMarked = false;
        int at = 0;
        for (const NodeVisit& v : d.assembly.visits) {
            QCOMPARE(v.nodeId, at);
            QVERIFY(canvas->isOnPath(at));
            const bool under = uncertain && (effective.probabilityThreshold ? v.nodeId == d.assembly.visits.back().nodeId
                                                                            : v.underThresholds(effective));
            QCOMPARE(canvas->isUnderThreshold(at), under);
            anyMarked = anyMarked || canvas->isUnderThreshold(at);
            QVERIFY2(canvas->pathBadge(at).contains(QString::number(v.probability, 'f', 2)), qPrintable(canvas->pathBadge(at)));
            at = v.positiveSide ? tree.node(at).positiveChild : tree.node(at).negativeChild;
        }
        QCOMPARE(anyMarked, uncertain);
        QVERIFY(canvas->isOnPath(at));
        QCOMPARE(tree.node(at).leafState(), d.assembly.state);
        // Nodes off the path are not highlighted.
        int off = 0;
        for (const auto& n : tree.nodes)
            if (!canvas->isOnPath(n.id)) ++off;
        QCOMPARE(off, int(tree.nodes.size()) - int(d.assembly.visits.size()) - 1);
        // The highlight is drawn: the path colour (blue) at the top edge of the leaf's box.
        const QImage image = w.canvas()->grab().toImage();
        const QRect leafBox = canvas->nodeRect(at);
        bool blue = false;
        for (int y = leafBox.top() - 2; y <= leafBox.top() + 2; ++y) {
            const QColor c = image.pixelColor(leafBox.center().x(), y);
            blue = blue || (c.blue() > 120 && c.red() < 80);
        }
        QVERIFY(blue);
        // Another phase shows its own path (or none), clearing removes it.
        w.setCurrentPhase(Phase::ProbePx);
        QCOMPARE(canvas->isOnPath(0), d.probePx.has_value());
        w.clearDecision();
        QVERIFY(!canvas->isOnPath(0));
    }

    void appendingTrialsEqualsTakingTheGrownDataset() {
        // A live collection shown in the editor, one trial at a time: after each the editor stands
        // as one given the whole grown dataset does. The dataset starts without the last two
        // training trials (retraining refused), grows back to them (allowed), then gets an
        // unlabelled trial (the selected one, not yet arrived: its path comes with it), a new
        // labelled one (refused again), one too short to read (its error) and a good one after it.
        std::vector<Trial> arriving(_data.trials.end() - 2, _data.trials.end());
        Trial unlabelled = _data.trials.front();
        unlabelled.id = "live-unlabelled";
        unlabelled.state.reset();
        Trial labelled = _data.trials[1];
        labelled.id = "live-labelled";
        Trial tooShort = _data.trials[2];
        tooShort.id = "live-short";
        Profile& a = tooShort.phases.at(Phase::Assembly);
        a.t.resize(10);
        for (auto& c : a.channels) c.resize(10);
        Trial after = _data.trials[3];
        after.id = "live-after";
        arriving.insert(arriving.end(), {unlabelled, labelled, tooShort, after});
        Dataset growing = _data;
        growing.trials.resize(_data.trials.size() - 2);

        TrialSelection selection;
        selection.selectOne(QString::fromStdString(unlabelled.id));
        TreeEditorWidget live;
        live.setSelection(&selection);
        live.resize(1200, 700);
        live.setModel(_model, &growing, _model.settings);
        QVERIFY(live.setNodeLocked(Phase::Assembly, 0, true)); // an edit: kept through the appends
        Model locked = _model;
        locked.phase(Phase::Assembly)->tree.nodes[0].locked = true;
        QVERIFY(!live.retrainUnavailableReason().isEmpty());
        QSignalSpy finished(&live, &TreeEditorWidget::retrainingFinished);
        QStringList seen;
        for (const Trial& t : arriving) {
            growing.trials.push_back(t);
            live.appendTrials(growing, growing.trials.size() - 1);
            TreeEditorWidget whole;
            whole.setSelection(&selection);
            whole.resize(1200, 700);
            whole.setModel(locked, &growing, _model.settings);
            const QStringList expected = derivedFromData(whole);
            QCOMPARE(derivedFromData(live), expected);
            seen << expected.front();
            QCOMPARE(live.undoStack()->count(), 1);
            QVERIFY(jsonOf(live.model()) == jsonOf(locked));
            // Back at the tree's own trials: a retraining starts, and the next trial does not stop it.
            if (t.id == _data.trials.back().id) QVERIFY(live.retrainSubtree(Phase::ProbePx, 0));
        }
        QVERIFY(seen[0].contains(QStringLiteral("(31 labelled trials) are not the 32 trials")));
        QCOMPARE(seen[1], QStringLiteral("assembly: '' path "));          // retraining allowed, no path yet
        QVERIFY2(seen[2].startsWith(QStringLiteral("assembly: '' path 0 ")), qPrintable(seen[2])); // the selected trial's
        QVERIFY(seen[3].contains(QStringLiteral("(33 labelled trials)")));
        QVERIFY(seen[4].contains(QStringLiteral("trial live-short, phase assembly")));
        QCOMPARE(seen[5], seen[4]);
        QVERIFY(finished.count() == 1 || finished.wait(kRetrainTimeoutMs));
        QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
        QCOMPARE(live.undoStack()->count(), 2);
        // Another dataset (not the one shown, grown) is taken whole.
        live.appendTrials(_data, 0);
        live.setCurrentPhase(Phase::Assembly);
        QVERIFY(live.retrainUnavailableReason().isEmpty());
    }
};

QTEST_MAIN(TestTreeEditorPaths)
#include "tst_widget_treeeditor_paths.moc"
