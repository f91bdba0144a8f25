// SPDX-License-Identifier: Apache-2.0
// Makes the tree editor's documentation screenshot: a model trained on the paper's training
// campaign simulated on the virtual cell, one edit (a locked node, another split at a node), the
// path of an uncertain trial, and the inspector of a node on it. Not a test.
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeEditorWidget.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"

#include "method/AllocatorTuning.h"
#include "method/Identifier.h"
#include "method/Trainer.h"

#include <QApplication>
#include <QEventLoop>
#include <QTabWidget>
#include <QTimer>

#include <cstdio>

using namespace snapid;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("SnapID-screenshots"));
    const QString out = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("studio-treeeditor.png");
    tuneAllocatorForTraining();
    const Dataset data = cell::simulatePlan(cell::paperTrainingPlan(), "paper_training");
    const Model model = trainModel(data, TrainingSettings{});

    widgets::TreeEditorWidget editor;
    editor.resize(1560, 860);
    editor.setModel(model, &data, model.settings);
    editor.setDeployedModel(model);
    editor.show();

    // An edit, so that the dirty marker and the diff show: the second-ranked split at the root's
    // larger child, which is then locked.
    const Tree& tree = model.phase(Phase::Assembly)->tree;
    const TreeNode& root = tree.root();
    const int child = tree.node(root.positiveChild).states.size() >= tree.node(root.negativeChild).states.size()
                          ? root.positiveChild
                          : root.negativeChild;
    QEventLoop loop;
    QObject::connect(&editor, &widgets::TreeEditorWidget::retrainingFinished, &loop, &QEventLoop::quit);
    if (editor.chooseCandidate(Phase::Assembly, child, 1)) loop.exec();
    editor.setNodeLocked(Phase::Assembly, child, true);

    // The first trial whose assembly path is uncertain, with its path.
    const IdentifySettings settings;
    for (const Trial& t : data.trials) {
        const Decision d = identifyTrial(editor.model(), t.phases, settings, t.id);
        if (d.uncertain && d.assembly.visits.size() >= 3) {
            editor.setDecision(d, settings);
            editor.selectNode(Phase::Assembly, d.assembly.visits[1].nodeId);
            break;
        }
    }
    QTimer::singleShot(300, &app, [&] {
        const bool ok = editor.grab().save(out);
        std::fprintf(stderr, "%s %s\n", ok ? "wrote" : "could not write", qPrintable(out));
        QString diffOut = out;
        diffOut.replace(QStringLiteral(".png"), QStringLiteral("-diff.png"));
        editor.findChild<QTabWidget*>()->setCurrentIndex(1);
        QTimer::singleShot(200, &app, [&, diffOut] {
            editor.grab().save(diffOut);
            std::fprintf(stderr, "wrote %s\n", qPrintable(diffOut));
            app.exit(ok ? 0 : 1);
        });
    });
    return app.exec();
}
