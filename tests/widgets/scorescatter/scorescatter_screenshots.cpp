// SPDX-License-Identifier: Apache-2.0
// Not a test: renders the score scatter's screenshots for the user guide from a model trained on
// a reduced paper campaign of the virtual cell.
//   scorescatter_screenshots OUTPUT_DIR   writes studio-scorescatter-node.png and -components.png
#include "scorescatter/ScoreScatterWidget.h"

#include "common/TrialSelection.h"

#include "cell/BatchSimulation.h"
#include "method/AllocatorTuning.h"
#include "method/Trainer.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSettings>
#include <QStandardPaths>

#include <cstdio>

using namespace snapid;
using namespace snapid::widgets;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true); // leave the user's settings alone
    QSettings().clear();                      // and start from the defaults
    if (argc < 2) {
        std::fprintf(stderr, "usage: scorescatter_screenshots OUTPUT_DIR [NODE]\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    const int nodeId = argc > 2 ? std::atoi(argv[2]) : 0;
    tuneAllocatorForTraining();
    const Dataset training = cell::simulatePlan(cell::paperTrainingPlan(20), "screenshot");
    const Dataset other = cell::simulatePlan(cell::paperValidationPlan(1), "live");
    QElapsedTimer t;
    t.start();
    const Model model = trainModel(training, TrainingSettings{});
    std::printf("trained on %zu trials in %.1f s\n", training.trials.size(), t.elapsed() / 1000.0);

    TrialSelection selection;
    ScoreScatterWidget view;
    view.resize(900, 620);
    view.setSelection(&selection);
    view.setModel(&model, &training);
    view.setNode(Phase::Assembly, nodeId);
    view.setCurrentTrial(other.trials[10]);
    view.show();
    while (view.isComputing()) app.processEvents(QEventLoop::WaitForMoreEvents, 50);
    app.processEvents();
    view.grab().save(out.filePath(QStringLiteral("studio-scorescatter-node.png")));

    view.resize(1300, 760);
    view.setSmallMultiples(true);
    while (view.isComputing()) app.processEvents(QEventLoop::WaitForMoreEvents, 50);
    app.processEvents();
    view.grab().save(out.filePath(QStringLiteral("studio-scorescatter-components.png")));
    std::printf("wrote %s/studio-scorescatter-{node,components}.png\n", argv[1]);
    return 0;
}
