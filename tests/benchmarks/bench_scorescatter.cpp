// SPDX-License-Identifier: Apache-2.0
// Speed of the score scatter (issue 5: 400 points with decision regions redrawn < 50 ms): the
// repaint with cached regions, and the recomputation of the regions (grid, image, level lines).
#include "scorescatter/ComponentScatter.h"
#include "scorescatter/ScoreScatterWidget.h"

#include "method/AllocatorTuning.h"
#include "method/Trainer.h"
#include "SyntheticData.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QTest>

#include <ctime>

using namespace snapid;
using namespace snapid::widgets;

class BenchScoreScatter : public QObject {
    Q_OBJECT
    Dataset _training;
    Model _model;

private slots:
    void initTestCase() {
        tuneAllocatorForTraining();
        testing::SyntheticSpec spec; // 400 trials of two states: one node holds them all
        spec.states = {1, 2};
        spec.trialsPerState = 200;
        spec.probing = false;
        _training = testing::syntheticDataset(spec);
        QElapsedTimer t;
        t.start();
        _model = trainModel(_training, TrainingSettings{});
        qInfo("trained on %zu trials in %.1f s", _training.trials.size(), t.elapsed() / 1000.0);
    }

    void repaint400PointsWithCachedRegions() {
        ScoreScatterWidget view;
        view.resize(900, 650);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        QTRY_VERIFY_WITH_TIMEOUT(!view.isComputing(), 60000);
        QCOMPARE(view.scatter(view.shownComponents().front())->pointCount(), 400);
        QImage frame(view.size(), QImage::Format_ARGB32_Premultiplied);
        QBENCHMARK {
            QPainter painter(&frame);
            view.render(painter, view.size());
        }
    }

    // CPU time, which other load on a shared machine does not inflate.
    void repaintCpuTime() {
        ScoreScatterWidget view;
        view.resize(900, 650);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        QTRY_VERIFY_WITH_TIMEOUT(!view.isComputing(), 60000);
        QImage frame(view.size(), QImage::Format_ARGB32_Premultiplied);
        const std::clock_t c0 = std::clock();
        for (int i = 0; i < 20; ++i) {
            QPainter painter(&frame);
            view.render(painter, view.size());
        }
        qInfo("repaint with cached regions: %.2f ms CPU", 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC / 20);
    }

    void recomputeRegionsOf400Points() {
        const PhaseModel& pm = *_model.phase(Phase::Assembly);
        const PhaseTrainingData data = phaseTrainingData(_training, Phase::Assembly, pm.tSpanSeconds, pm.rateHz);
        const TreeNode& root = pm.tree.root();
        QBENCHMARK {
            const ComponentScatter s = computeComponentScatter(pm, root, data, root.component, _model.settings);
            QVERIFY(s.decisionGrid.size() > 0);
        }
    }

    void recomputeRegionsCpuTime() {
        const PhaseModel& pm = *_model.phase(Phase::Assembly);
        const PhaseTrainingData data = phaseTrainingData(_training, Phase::Assembly, pm.tSpanSeconds, pm.rateHz);
        const TreeNode& root = pm.tree.root();
        const std::clock_t c0 = std::clock();
        for (int i = 0; i < 5; ++i) computeComponentScatter(pm, root, data, root.component, _model.settings);
        qInfo("regions recomputed (grid 160 x 120, level lines): %.2f ms CPU", 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC / 5);
    }

    void fitAnotherComponentOf400Points() {
        const PhaseModel& pm = *_model.phase(Phase::Assembly);
        const PhaseTrainingData data = phaseTrainingData(_training, Phase::Assembly, pm.tSpanSeconds, pm.rateHz);
        const TreeNode& root = pm.tree.root();
        const int other = (root.component + 1) % 6;
        QBENCHMARK {
            const ComponentScatter s = computeComponentScatter(pm, root, data, other, _model.settings);
            QVERIFY(s.pointCount() == 400);
        }
    }
};

QTEST_MAIN(BenchScoreScatter)
#include "bench_scorescatter.moc"
