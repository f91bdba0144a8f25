// SPDX-License-Identifier: Apache-2.0
// An edit recalibrates the model on the worker (the core's recalibrateAfterEdit, undoable,
// cancellable), and the recalibration is announced once, before the result, even when the GUI
// thread processes no events for the whole job.
#include "TreeEditorFixtures.h"

#include "treeeditor/SubtreeRetrainer.h"

#include "method/EditRecalibration.h"

#include <QProgressBar>
#include <QThreadPool>
#include <QUndoStack>

#include <algorithm>
#include <memory>

using namespace snapid;
using namespace snapid::widgets;
using namespace snapid::widgets::treeeditor_test;

class TestTreeEditorRecalibration : public QObject, TreeEditorFixture {
    Q_OBJECT

private slots:
    void initTestCase() { setUpSuite("tst_widget_treeeditor_recalibration"); }
    void init() { resetViewSettings(); }

    void anEditRecalibratesTheModel() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        auto* progress = w.findChild<QProgressBar*>();
        QVERIFY(progress);
        const Tree& tree = _model.phase(Phase::ProbePx)->tree;
        const int last = static_cast<int>(tree.root().candidates.size()) - 1;
        QVERIFY(last > 0);
        // After the subtree, the recalibration runs on the worker and says so: the progress text
        // is read when the retrainer announces it (polling could miss it between two queued signals).
        auto* retrainer = w.findChild<snapid::widgets::SubtreeRetrainer*>();
        QVERIFY(retrainer);
        QString shown;
        connect(retrainer, &snapid::widgets::SubtreeRetrainer::recalibrationStarted, &w,
                [&] { shown = progress->format(); });
        QVERIFY(w.chooseCandidate(Phase::ProbePx, 0, last));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isRetraining(), 60000);
        QVERIFY2(shown.contains(QStringLiteral("recalibrating on 5 folds")), qPrintable(shown));
        QVERIFY(finished.count() == 1 && finished.last().at(0).toBool());
        QVERIFY2(finished.last().at(1).toString().contains(QStringLiteral("recalibrated on 5 folds")),
                 qPrintable(finished.last().at(1).toString()));
        // The edited model is the core's recalibration of the edited tree, line included.
        const Model& edited = w.model();
        Model expected = _model;
        expected.phase(Phase::ProbePx)->tree = edited.phase(Phase::ProbePx)->tree;
        const TreeEdit chosen{tree.root().states, true};
        QVERIFY(recalibrateAfterEdit(expected, &_data, Phase::ProbePx, &chosen).recalibrated);
        QVERIFY(jsonOf(edited) == jsonOf(expected));
        QVERIFY(jsonOf(edited) != jsonOf(_model));
        const auto& warnings = edited.phase(Phase::ProbePx)->trainingWarnings;
        QVERIFY(std::any_of(warnings.begin(), warnings.end(), [](const std::string& line) {
            return line.find("recalibrated on 5 out-of-fold trees") != std::string::npos;
        }));
        QVERIFY(std::none_of(warnings.begin(), warnings.end(), [](const std::string& line) {
            return line.find("not refitted") != std::string::npos;
        }));
        // Undo gives back the calibration the model had.
        w.undoStack()->undo();
        QVERIFY(jsonOf(w.model()) == jsonOf(_model));

        // A cancel during the recalibration (from its announcement, which always comes while the
        // job runs) leaves the model as it was.
        QObject::disconnect(retrainer, &snapid::widgets::SubtreeRetrainer::recalibrationStarted, &w, nullptr);
        bool runningWhenAnnounced = false;
        connect(retrainer, &snapid::widgets::SubtreeRetrainer::recalibrationStarted, &w, [&] {
            runningWhenAnnounced = w.isRetraining();
            w.cancelRetraining();
        });
        QVERIFY(w.chooseCandidate(Phase::ProbePx, 0, last));
        QVERIFY(finished.wait(kRetrainTimeoutMs));
        QVERIFY(runningWhenAnnounced);
        QCOMPARE(finished.last().at(0).toBool(), false);
        QVERIFY(jsonOf(w.model()) == jsonOf(_model));
    }

    void theRecalibrationIsAnnouncedOnceBeforeFinishedWhenTheEventLoopStarves() {
        // The GUI thread blocked for the whole job (a loaded machine at its worst): no poll runs,
        // the announcement and the result are both waiting when events are processed again, and
        // the announcement still comes, once, before the result.
        SubtreeRetrainer retrainer;
        QStringList order;
        connect(&retrainer, &SubtreeRetrainer::recalibrationStarted, this,
                [&](int folds) { order << QStringLiteral("recalibrating on %1").arg(folds); });
        connect(&retrainer, &SubtreeRetrainer::finished, this, [&](const RetrainResult& r) {
            order << (r.after && r.calibration.recalibrated ? QStringLiteral("finished") : r.error);
        });
        const PhaseModel& px = *_model.phase(Phase::ProbePx);
        RetrainJob job;
        job.before = _model;
        job.data = std::make_shared<const PhaseTrainingData>(
            phaseTrainingData(_data, Phase::ProbePx, px.tSpanSeconds, px.rateHz));
        job.training = std::make_shared<const Dataset>(_data);
        job.settings = _model.settings;
        job.phase = Phase::ProbePx;
        job.forced.component = px.tree.root().candidates.back().component;
        job.forced.positiveStates = px.tree.root().candidates.back().positiveStates;
        for (int round = 0; round < 2; ++round) { // a second job is announced too
            order.clear();
            QVERIFY(retrainer.start(job));
            QThreadPool::globalInstance()->waitForDone(); // the worker's pool; no event is processed
            QVERIFY(order.isEmpty());
            QTRY_VERIFY_WITH_TIMEOUT(!retrainer.isRunning(), kRetrainTimeoutMs);
            QCoreApplication::processEvents(); // nothing comes after the result
            QCOMPARE(order, QStringList({QStringLiteral("recalibrating on 5"), QStringLiteral("finished")}));
        }
    }
};

QTEST_MAIN(TestTreeEditorRecalibration)
#include "tst_widget_treeeditor_recalibration.moc"
