// SPDX-License-Identifier: Apache-2.0
// The GUI thread's cost of one new live trial during a collection (MainWindow::showDataset): the
// views told of the one new trial (the append path) against the whole dataset pushed to every view
// again (what each new trial cost before, and what a dataset that does not continue the shown one
// still costs). Not a test; run under a display (docs/performance.md):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/studio/bench_live_trials
#include "GuiTestBase.h"

#include "MainWindow.h"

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

    enum class Path { WholeDataset, ContinuedDataset, OneTrial };

    /// Median ms per new trial after `shown` trials, for each of `steps`: WholeDataset, showDataset
    /// with a dataset whose first trial differs (every view takes it whole); ContinuedDataset,
    /// showDataset with the grown dataset (the views append); OneTrial, appendTrial.
    double perTrial_ms(std::size_t shown, int steps, Path path) {
        MainWindow window;
        window.show();
        if (!QTest::qWaitForWindowExposed(&window)) return -1;
        const QString folder = _projects.filePath(QStringLiteral("p%1-%2").arg(shown).arg(int(path)));
        writeProjectWithDataset(folder, QStringLiteral("bench"));
        if (!window.openProject(folder)) return -1;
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
    void initTestCase() { setUpIsolatedSettings(QStringLiteral("bench_live_trials")); }

    void showDatasetPerNewTrial_data() {
        QTest::addColumn<int>("shown");
        for (int n : {100, 400, 1600}) QTest::addRow("%d trials", n) << n;
    }
    void showDatasetPerNewTrial() {
        QFETCH(int, shown);
        const double whole = perTrial_ms(std::size_t(shown), 20, Path::WholeDataset);
        const double continued = perTrial_ms(std::size_t(shown), 20, Path::ContinuedDataset);
        const double one = perTrial_ms(std::size_t(shown), 20, Path::OneTrial);
        QVERIFY(whole >= 0 && continued >= 0 && one >= 0);
        qInfo("%d trials shown, one more (median of 20): whole dataset to every view %.2f ms; showDataset "
              "appending %.3f ms; appendTrial %.3f ms", shown, whole, continued, one);
    }
};

QTEST_MAIN(BenchLiveTrials)
#include "bench_live_trials.moc"
