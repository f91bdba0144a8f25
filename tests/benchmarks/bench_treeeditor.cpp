// SPDX-License-Identifier: Apache-2.0
// GUI-thread work of the tree editor (issue 5: the GUI thread never blocks > 50 ms): painting a
// paper-sized tree, showing a model with its training data, an undo + redo of an edit, and the
// deployed-model comparison. Retraining itself runs on a worker and is not measured here.
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeEditorWidget.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"

#include "method/AllocatorTuning.h"
#include "method/Trainer.h"

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace snapid;
using snapid::widgets::TreeEditorWidget;

class BenchTreeEditor : public QObject {
    Q_OBJECT
    Dataset _data;
    Model _model;

private slots:
    void initTestCase() {
        tuneAllocatorForTraining();
        _data = cell::simulatePlan(cell::paperTrainingPlan(), "paper_training");
        _model = trainModel(_data, TrainingSettings{});
    }

    void paintTree_17nodes() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QImage image(w.canvas()->contentSize(), QImage::Format_ARGB32_Premultiplied);
        QBENCHMARK {
            QPainter p(&image);
            p.setRenderHint(QPainter::Antialiasing);
            w.canvas()->paintContent(p);
        }
    }

    void setModelWithTrainingData_131trials() {
        TreeEditorWidget w;
        QBENCHMARK { w.setModel(_model, &_data, _model.settings); }
    }

    void undoRedoOfAnEdit() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        QVERIFY(w.chooseCandidate(Phase::Assembly, 0, 1));
        QVERIFY(finished.wait(60000));
        QBENCHMARK {
            w.undoStack()->undo();
            w.undoStack()->redo();
        }
    }

    void setDeployedModel() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QBENCHMARK { w.setDeployedModel(_model); }
    }
};

QTEST_MAIN(BenchTreeEditor)
#include "bench_treeeditor.moc"
