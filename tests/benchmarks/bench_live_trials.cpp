// SPDX-License-Identifier: Apache-2.0
// The GUI thread's cost of one new live trial during a collection (MainWindow::showDataset): the
// views told of the one new trial (the append path) against the whole dataset pushed to every view
// again (what each new trial cost before, and what a dataset that does not continue the shown one
// still costs), without a model and with one active (the tree editor then takes the new trials
// too). Not a test; run under a display (docs/performance.md):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/studio/bench_live_trials
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "treeeditor/TreeEditorWidget.h"

#include "method/ModelFormat.h"
#include "method/Trainer.h"
#include "project/Project.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>

#include <algorithm>
#include <vector>

using snapid::studio::MainWindow;

namespace {

/// `base`'s trials repeated under new ids up to `count` trials (a long campaign's dataset).
snapid::Dataset datasetOf(const snapid::Dataset& base, std::size_t count) {
    snapid::Dataset d = base;
    d.trials.clear();
    for (std::size_t i = 0; i < count; ++i) {
        snapid::Trial t = base.trials[i % base.trials.size()];
        t.id = "t" + std::to_string(i);
        d.trials.push_back(std::move(t));
    }
    return d;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

class BenchLiveTrials : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _projects;
    snapid::Model _model; ///< trained on simulatedDataset(): a model active during the collection

    enum class Path { WholeDataset, ContinuedDataset, OneTrial };

    /// Median ms per new trial after `shown` trials, for each of `steps`: WholeDataset, showDataset
    /// with a dataset whose first trial differs (every view takes it whole); ContinuedDataset,
    /// showDataset with the grown dataset (the views append); OneTrial, appendTrial.
    double perTrial_ms(std::size_t shown, int steps, Path path, bool withModel) {
        MainWindow window;
        window.show();
        if (!QTest::qWaitForWindowExposed(&window)) return -1;
        const QString folder = _projects.filePath(QStringLiteral("p%1-%2-%3").arg(shown).arg(int(path)).arg(int(withModel)));
        writeProjectWithDataset(folder, QStringLiteral("bench"));
        if (withModel) {
            auto project = snapid::project::Project::open(folder.toStdString());
            snapid::saveModel(_model, project.modelFile("v1"));
            project.setActiveModel("v1");
            project.save();
        }
        if (!window.openProject(folder) || (window.model() != nullptr) != withModel) return -1;
        const std::string name = window.project()->activeDataset();
        const snapid::Dataset all = datasetOf(simulatedDataset(), shown + std::size_t(steps));
        snapid::Dataset growing = all;
        growing.trials.resize(shown);
        window.showDataset(name, growing);
        QCoreApplication::processEvents();
        std::vector<double> ms;
        for (int k = 0; k < steps; ++k) {
            const snapid::Trial& trial = all.trials[shown + std::size_t(k)];
            growing.trials.push_back(trial);
            snapid::Dataset next = growing; // the caller's copy, not timed
            if (path == Path::WholeDataset) next.trials.front().id = k % 2 ? "t0" : "t0'";
            snapid::Trial one = trial;
            QElapsedTimer clock;
            clock.start();
            if (path == Path::OneTrial) {
                if (!window.appendTrial(name, std::move(one))) return -1;
            } else {
                window.showDataset(name, std::move(next));
            }
            ms.push_back(double(clock.nsecsElapsed()) / 1e6);
            QCoreApplication::processEvents(); // the repaints and queued work between trials
        }
        return median(ms);
    }

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("bench_live_trials"));
        // On the trials the collection's dataset starts with (a campaign continued with more offsets).
        _model = snapid::trainModel(datasetOf(simulatedDataset(), simulatedDataset().trials.size()),
                                    snapid::TrainingSettings{});
    }

    void showDatasetPerNewTrial_data() {
        QTest::addColumn<int>("shown");
        QTest::addColumn<bool>("withModel");
        for (bool withModel : {false, true})
            for (int n : {100, 400, 1600})
                QTest::addRow("%d trials%s", n, withModel ? ", a model active" : "") << n << withModel;
    }
    void showDatasetPerNewTrial() {
        QFETCH(int, shown);
        QFETCH(bool, withModel);
        const double whole = perTrial_ms(std::size_t(shown), 20, Path::WholeDataset, withModel);
        const double continued = perTrial_ms(std::size_t(shown), 20, Path::ContinuedDataset, withModel);
        const double one = perTrial_ms(std::size_t(shown), 20, Path::OneTrial, withModel);
        QVERIFY(whole >= 0 && continued >= 0 && one >= 0);
        qInfo("%d trials shown%s, one more (median of 20): whole dataset to every view %.2f ms; showDataset "
              "appending %.3f ms; appendTrial %.3f ms", shown, withModel ? " (a model active)" : "", whole, continued, one);
    }

    /// The tree editor alone, a model active: ms per new trial after `shown`, taking the grown
    /// dataset whole (setModel, what its dock did before) or only the new trial (appendTrials).
    void treeEditorPerNewTrial_data() {
        QTest::addColumn<int>("shown");
        for (int n : {100, 400, 1600}) QTest::addRow("%d trials", n) << n;
    }
    void treeEditorPerNewTrial() {
        QFETCH(int, shown);
        const snapid::Dataset all = datasetOf(simulatedDataset(), std::size_t(shown) + 20);
        double ms[2] = {0, 0};
        for (int append = 0; append < 2; ++append) {
            snapid::widgets::TreeEditorWidget editor;
            editor.resize(1200, 700);
            editor.show();
            snapid::Dataset growing = all;
            growing.trials.resize(std::size_t(shown));
            editor.setModel(_model, &growing, _model.settings);
            std::vector<double> each;
            for (int k = 0; k < 20; ++k) {
                growing.trials.push_back(all.trials[std::size_t(shown + k)]);
                QElapsedTimer clock;
                clock.start();
                if (append) editor.appendTrials(growing, growing.trials.size() - 1);
                else editor.setModel(_model, &growing, _model.settings);
                each.push_back(double(clock.nsecsElapsed()) / 1e6);
                QCoreApplication::processEvents();
            }
            ms[append] = median(each);
        }
        qInfo("tree editor, %d trials shown, one more (median of 20): setModel with the grown dataset %.2f ms; "
              "appendTrials %.3f ms", shown, ms[0], ms[1]);
    }
};

QTEST_MAIN(BenchLiveTrials)
#include "bench_live_trials.moc"
