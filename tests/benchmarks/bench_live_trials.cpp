// SPDX-License-Identifier: Apache-2.0
// The GUI thread's cost of one new live trial during a collection (MainWindow::showDataset): the
// views told of the one new trial (the append path) against the whole dataset pushed to every view
// again (what each new trial cost before, and what a dataset that does not continue the shown one
// still costs), without a model and with one active (the tree editor and the score scatter then
// take the new trials too), and those two views alone. Not a test; run under a display (docs/performance.md):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/studio/bench_live_trials
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "scorescatter/ScoreScatterWidget.h"
#include "treeeditor/TreeEditorWidget.h"

#include "method/ModelFormat.h"
#include "method/Trainer.h"
#include "project/Project.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <algorithm>
#include <ctime>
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

double threadCpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

/// The GUI thread's wall and CPU time of each new trial. The CPU time is what the call itself
/// costs, whatever else runs on the machine; its largest shows work only some trials pay (a copy
/// made while a worker still reads the previous one).
struct Times {
    std::vector<double> wall, cpu;
    QElapsedTimer clock;
    double cpuStart = 0;
    void start() {
        cpuStart = threadCpu_ms();
        clock.start();
    }
    void stop() {
        wall.push_back(double(clock.nsecsElapsed()) / 1e6);
        cpu.push_back(threadCpu_ms() - cpuStart);
    }
    bool empty() const { return wall.empty(); }
    QByteArray text() const {
        return "wall " + QByteArray::number(median(wall), 'f', 3) + ", CPU " + QByteArray::number(median(cpu), 'f', 3) +
               " (largest " + QByteArray::number(*std::max_element(cpu.begin(), cpu.end()), 'f', 2) + ")";
    }
};

} // namespace

class BenchLiveTrials : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _projects;
    snapid::Model _model; ///< trained on simulatedDataset(): a model active during the collection

    enum class Path { WholeDataset, ContinuedDataset, OneTrial };

    /// Times (ms) per new trial after `shown` trials, for each of `steps`: WholeDataset, showDataset
    /// with a dataset whose first trial differs (every view takes it whole); ContinuedDataset,
    /// showDataset with the grown dataset (the views append); OneTrial, appendTrial.
    Times perTrial(std::size_t shown, int steps, Path path, bool withModel) {
        MainWindow window;
        window.show();
        if (!QTest::qWaitForWindowExposed(&window)) return {};
        const QString folder = _projects.filePath(QStringLiteral("p%1-%2-%3").arg(shown).arg(int(path)).arg(int(withModel)));
        writeProjectWithDataset(folder, QStringLiteral("bench"));
        if (withModel) {
            auto project = snapid::project::Project::open(folder.toStdString());
            snapid::saveModel(_model, project.modelFile("v1"));
            project.setActiveModel("v1");
            project.save();
        }
        if (!window.openProject(folder) || (window.model() != nullptr) != withModel) return {};
        const std::string name = window.project()->activeDataset();
        const snapid::Dataset all = datasetOf(simulatedDataset(), shown + std::size_t(steps));
        snapid::Dataset growing = all;
        growing.trials.resize(shown);
        window.showDataset(name, growing);
        QCoreApplication::processEvents();
        Times times;
        for (int k = 0; k < steps; ++k) {
            const snapid::Trial& trial = all.trials[shown + std::size_t(k)];
            growing.trials.push_back(trial);
            snapid::Dataset next = growing; // the caller's copy, not timed
            if (path == Path::WholeDataset) next.trials.front().id = k % 2 ? "t0" : "t0'";
            snapid::Trial one = trial;
            times.start();
            if (path == Path::OneTrial) {
                if (!window.appendTrial(name, std::move(one))) return {};
            } else {
                window.showDataset(name, std::move(next));
            }
            times.stop();
            QCoreApplication::processEvents(); // the repaints and queued work between trials
        }
        return times;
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
            for (int n : withModel ? std::vector<int>{100, 200, 400, 800, 1600} : std::vector<int>{100, 400, 1600})
                QTest::addRow("%d trials%s", n, withModel ? ", a model active" : "") << n << withModel;
    }
    void showDatasetPerNewTrial() {
        QFETCH(int, shown);
        QFETCH(bool, withModel);
        const Times whole = perTrial(std::size_t(shown), 20, Path::WholeDataset, withModel);
        const Times continued = perTrial(std::size_t(shown), 20, Path::ContinuedDataset, withModel);
        const Times one = perTrial(std::size_t(shown), 20, Path::OneTrial, withModel);
        QVERIFY(!whole.empty() && !continued.empty() && !one.empty());
        qInfo("%d trials shown%s, one more, ms, medians of 20: whole dataset to every view %s; showDataset "
              "appending %s; appendTrial %s", shown, withModel ? " (a model active)" : "", whole.text().constData(),
              continued.text().constData(), one.text().constData());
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

    /// The score scatter alone, a model active, its root node shown: ms of the GUI thread per
    /// new trial after `shown`, taking the grown dataset whole (setModel) or only the new trial
    /// (appendTrials); the scatter is computed on the worker pool meanwhile, as in a campaign.
    void scoreScatterPerNewTrial_data() {
        QTest::addColumn<int>("shown");
        for (int n : {100, 200, 400, 800, 1600}) QTest::addRow("%d trials", n) << n;
    }
    void scoreScatterPerNewTrial() {
        QFETCH(int, shown);
        const snapid::Dataset all = datasetOf(simulatedDataset(), std::size_t(shown) + 20);
        QByteArray ms[2];
        for (int append = 0; append < 2; ++append) {
            snapid::widgets::ScoreScatterWidget scatter;
            scatter.resize(760, 560);
            scatter.show();
            snapid::Dataset growing = all;
            growing.trials.resize(std::size_t(shown));
            scatter.setModel(&_model, &growing);
            scatter.setNode(snapid::Phase::Assembly, 0);
            QTRY_VERIFY_WITH_TIMEOUT(!scatter.isComputing(), 60000);
            Times times;
            for (int k = 0; k < 20; ++k) {
                growing.trials.push_back(all.trials[std::size_t(shown + k)]);
                times.start();
                if (append) scatter.appendTrials(growing, growing.trials.size() - 1);
                else scatter.setModel(&_model, &growing);
                times.stop();
                QCoreApplication::processEvents();
            }
            ms[append] = times.text();
            QTRY_VERIFY_WITH_TIMEOUT(!scatter.isComputing(), 60000);
        }
        // From one more trial to its scatter shown (the worker's share), one trial at a time.
        snapid::widgets::ScoreScatterWidget scatter;
        snapid::Dataset growing = all;
        growing.trials.resize(std::size_t(shown));
        scatter.setModel(&_model, &growing);
        scatter.setNode(snapid::Phase::Assembly, 0);
        QTRY_VERIFY_WITH_TIMEOUT(!scatter.isComputing(), 60000);
        std::vector<double> ready;
        for (int k = 0; k < 9; ++k) {
            growing.trials.push_back(all.trials[std::size_t(shown + k)]);
            QSignalSpy shown(&scatter, &snapid::widgets::ScoreScatterWidget::scatterReady);
            QElapsedTimer clock;
            clock.start();
            scatter.appendTrials(growing, growing.trials.size() - 1);
            QVERIFY(shown.wait(60000));
            ready.push_back(double(clock.nsecsElapsed()) / 1e6);
        }
        qInfo("score scatter, %d trials shown, one more, ms, medians of 20: setModel with the grown "
              "dataset %s; appendTrials %s; the new scatter shown after %.1f ms (wall, median of 9)", shown,
              ms[0].constData(), ms[1].constData(), median(ready));
    }
};

QTEST_MAIN(BenchLiveTrials)
#include "bench_live_trials.moc"
