// SPDX-License-Identifier: Apache-2.0
// What the tree editor suites (tst_widget_treeeditor_*) share: one model trained on synthetic
// data (SyntheticData) for the whole suite, the editor shown on it, and waiting for a retraining.
#pragma once

#include "SyntheticData.h"

#include "treeeditor/TreeEditorWidget.h"

#include "method/AllocatorTuning.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QCoreApplication>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <string>

namespace snapid::widgets::treeeditor_test {

inline constexpr int kRetrainTimeoutMs = 15000;

inline std::string jsonOf(const Model& m) { return modelToJson(m).dump(); }

/// The base of the suites' test classes (not a QObject of its own: each suite's class is).
class TreeEditorFixture {
protected:
    Dataset _data;
    Model _model;

    /// From initTestCase(): test-mode settings under the suite's own application name (suites run
    /// in parallel must not share a settings file), and the model trained on four states.
    void setUpSuite(const char* suiteName) {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SnapID-tests"));
        QCoreApplication::setApplicationName(QString::fromLatin1(suiteName));
        snapid::tuneAllocatorForTraining();
        testing::SyntheticSpec spec;
        spec.states = {1, 2, 3, 4};
        spec.trialsPerState = 8;
        spec.probing = true;
        _data = testing::syntheticDataset(spec);
        _model = trainModel(_data, TrainingSettings{});
        QCOMPARE(int(_model.phases.size()), 3);
        QVERIFY(_model.phase(Phase::Assembly)->tree.internalNodeCount() >= 2);
    }

    /// From init(): each test starts from default view settings (the editor restores the last phase).
    static void resetViewSettings() { QSettings().remove(QStringLiteral("views/treeeditor")); }

    bool waitForRetrain(TreeEditorWidget& w, QSignalSpy& finished) {
        if (!finished.wait(kRetrainTimeoutMs)) return false;
        return !w.isRetraining() && finished.last().at(0).toBool();
    }

    // An edit that retrains off the GUI thread: started, then finished successfully.
    bool retrainingEdit(TreeEditorWidget& w, QSignalSpy& finished, bool started) {
        return started && waitForRetrain(w, finished);
    }

    // The editor on the trained model and its data, on screen at a size that shows every tree.
    bool showWithModel(TreeEditorWidget& w) {
        w.resize(1200, 700);
        w.setModel(_model, &_data, _model.settings);
        w.show();
        return QTest::qWaitForWindowExposed(&w);
    }
};

} // namespace snapid::widgets::treeeditor_test
