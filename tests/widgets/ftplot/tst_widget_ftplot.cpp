// SPDX-License-Identifier: Apache-2.0
// The live F/T plot: the decimator and the buffer as plain classes, live data from the virtual
// cell, the repaint cap, pause/zoom/autoscale, the overlay's state colours and the exports.
#include "ftplot/FtPlotWidget.h"
#include "ftplot/MinMaxDecimator.h"
#include "ftplot/SampleBuffer.h"

#include "common/StateColors.h"
#include "common/TrialSelection.h"

#include "cell/CellTrial.h"
#include "cell/VirtualCell.h"
#include "ExportChecks.h"
#include "SyntheticData.h"

#include <QFile>
#include <QImage>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace snapid;
using namespace snapid::widgets;

namespace {

/// True when a pixel within `radius` of `at` is within `tolerance` (per channel) of `color`.
bool colorNear(const QImage& image, QPointF at, const QColor& color, int radius = 3, int tolerance = 40) {
    const QPoint c = at.toPoint();
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint p = c + QPoint(dx, dy);
            if (!image.rect().contains(p)) continue;
            const QColor got = image.pixelColor(p);
            if (std::abs(got.red() - color.red()) <= tolerance && std::abs(got.green() - color.green()) <= tolerance &&
                std::abs(got.blue() - color.blue()) <= tolerance)
                return true;
        }
    return false;
}

std::vector<protocol::SensorSample> ramp(int count, double t0 = 0.0, double dt = 0.01) {
    std::vector<protocol::SensorSample> out;
    for (int i = 0; i < count; ++i) {
        protocol::SensorSample s;
        s.t_s = t0 + i * dt;
        for (int c = 0; c < 6; ++c) s.wrench[static_cast<size_t>(c)] = (c + 1) * std::sin(0.5 * s.t_s + c);
        out.push_back(s);
    }
    return out;
}

class PaintCounter : public QObject {
public:
    int paints = 0;
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Paint) ++paints;
        return false;
    }
};

void showAndWait(QWidget& w) {
    w.resize(900, 520);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
}

} // namespace

class TestFtPlot : public QObject {
    Q_OBJECT
private slots:
    void aShortStripShowsItsTitleWithoutTheUnitNotCut() {
        FtPlotWidget plot;
        plot.setPanelLayout(FtPlotWidget::PanelLayout::ForcesAndTorques);
        for (int c = 0; c < 6; ++c) plot.setChannelVisible(c, true);
        QCOMPARE(plot.panelCount(), 2);
        QCOMPARE(plot.panelAxisTitle(1, QSize(600, 900)), QStringLiteral("Torque [N m]"));
        // The 1600x1000 default layout's strip: too short for the whole title, so no "Torque [..." cut.
        QCOMPARE(plot.panelAxisTitle(1, QSize(500, 200)), QStringLiteral("Torque"));
        QCOMPARE(plot.panelAxisTitle(0, QSize(500, 200)), QStringLiteral("Force [N]")); // short enough to fit
    }

    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true); // settings go to a test location
        QCoreApplication::setOrganizationName(QStringLiteral("SnapID-tests"));
    }
    void init() { QSettings().clear(); } // every test starts from the defaults

    void decimatorKeepsTheMinAndMaxOfEachColumn() {
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0.0, 1.0);
        const int columns = 37;
        MinMaxDecimator d(0.0, 10.0, columns);
        std::vector<double> lo(columns, 1e9), hi(columns, -1e9), first(columns, 0), last(columns, 0);
        std::vector<int> count(columns, 0);
        for (int i = 0; i < 5000; ++i) {
            const double x = i * 10.0 / 5000;
            const double y = noise(rng) + (i == 1234 ? 40.0 : 0.0); // one spike must survive
            d.add(x, y);
            const int c = static_cast<int>(x / 10.0 * columns);
            if (count[c]++ == 0) first[c] = y;
            last[c] = y;
            lo[c] = std::min(lo[c], y);
            hi[c] = std::max(hi[c], y);
        }
        QCOMPARE(int(d.columns().size()), columns);
        for (const DecimatedColumn& col : d.columns()) {
            QCOMPARE(col.min, lo[col.column]);
            QCOMPARE(col.max, hi[col.column]);
            QCOMPARE(col.first, first[col.column]);
            QCOMPARE(col.last, last[col.column]);
            QCOMPARE(col.count, count[col.column]);
        }
        // The polyline reaches every column's extremes.
        const QPolygonF line = d.polyline(0, 370, [](double v) { return -v; });
        double top = 1e9;
        for (const QPointF& p : line) top = std::min(top, p.y());
        QCOMPARE(top, -*std::max_element(hi.begin(), hi.end()));
    }

    void bufferKeepsItsSecondsAndJoinsARestartedClock() {
        SampleBuffer buffer(2.0);
        for (const auto& s : ramp(500)) buffer.append(s); // 0 .. 4.99 s
        QVERIFY(buffer.lastTime_s() - buffer.firstTime_s() <= 2.0 + 1e-9);
        QVERIFY(buffer.firstTime_s() >= 2.98);
        const double before = buffer.lastTime_s();
        for (const auto& s : ramp(10)) buffer.append(s); // the sensor clock restarts at 0
        QVERIFY(std::abs(buffer.at(buffer.size() - 10).t_s - (before + 0.01)) < 1e-9);
        for (size_t i = 1; i < buffer.size(); ++i) QVERIFY(buffer.at(i).t_s > buffer.at(i - 1).t_s);
        QCOMPARE(buffer.lowerBound(buffer.at(5).t_s), size_t(5));
    }

    void showsLiveVirtualCellDataWhereTheValuesMap() {
        // A few trials on the virtual cell as fast as it goes; the sensor's samples arrive here.
        cell::VirtualCell virtualCell;
        std::vector<protocol::SensorSample> received;
        const auto subscription = virtualCell.sensor().subscribe([&](const protocol::SensorSample& s) { received.push_back(s); });
        cell::PoseOffset offset;
        offset.dx_mm = 1.0;
        // Each phase start as the cell announces it, with the samples received before it.
        std::vector<std::pair<size_t, std::pair<Phase, double>>> starts;
        cell::CellDevices devices = virtualCell.devices();
        devices.phaseStarted = [&](Phase phase, double t) { starts.push_back({received.size(), {phase, t}}); };
        std::vector<cell::RecordedTrial> trials;
        trials.push_back(cell::runTrial(devices, "live1", offset, 11));
        offset.dx_mm = -0.5;
        offset.dtheta_z_deg = 1.0;
        trials.push_back(cell::runTrial(devices, "live2", offset, 12));
        virtualCell.sensor().unsubscribe(subscription);
        QVERIFY(received.size() > 500);

        FtPlotWidget plot;
        plot.setBufferSeconds(600);
        plot.setTimeWindowSeconds(5.0);
        for (int c = 0; c < 6; ++c) plot.setChannelVisible(c, c == 2); // Fz alone, so curves cannot hide it
        showAndWait(plot);
        // In chunks, as the snapshots bring them: the samples, then the starts they carried.
        size_t next = 0;
        for (size_t i = 0; i < received.size(); i += 25) {
            const size_t end = std::min(received.size(), i + 25);
            plot.appendSamples(std::vector<protocol::SensorSample>(received.begin() + long(i), received.begin() + long(end)));
            for (; next < starts.size() && starts[next].first < end; ++next)
                plot.markPhaseStart(starts[next].second.first, starts[next].second.second);
            QCoreApplication::processEvents();
        }
        QCOMPARE(plot.buffer().size(), received.size());
        // Both trials' phases are marked where they started in the stream, across the sensor
        // clock's restart between them: each at its own first sample, the second trial's after
        // the first's.
        QCOMPARE(int(plot.phaseMarkers().size()), int(trials[0].trial.phases.size() + trials[1].trial.phases.size()));
        for (int m = 0; m < plot.phaseMarkers().size(); ++m) {
            const PhaseMarker& marker = plot.phaseMarkers()[m];
            const cell::RecordedTrial& trial = trials[m < int(trials[0].trial.phases.size()) ? 0 : 1];
            const Profile& profile = trial.trial.phases.at(marker.phase);
            const auto& e = plot.buffer().at(plot.buffer().lowerBound(marker.t_s + profile.t[0] - 1e-9));
            QCOMPARE(e.wrench[2], static_cast<float>(profile.channels[2][0]));
            if (m > 0) QVERIFY(marker.t_s > plot.phaseMarkers()[m - 1].t_s);
        }
        plot.setTSpan(2.0);
        const auto [t0, t1] = plot.visibleTimeRange();
        QCOMPARE(t1, plot.buffer().lastTime_s());
        QCOMPARE(t1 - t0, 5.0);

        const QImage image = plot.grab().toImage();
        const PlotMapping m = plot.panelMapping(0);
        QVERIFY(m.isValid());
        int checked = 0;
        for (size_t i = plot.buffer().lowerBound(t0 + 0.2); i < plot.buffer().size() && plot.buffer().at(i).t_s < t1 - 0.2; i += 37) {
            const auto& e = plot.buffer().at(i);
            QVERIFY2(colorNear(image, m.toPixel(e.t_s, e.wrench[2]), FtPlotWidget::channelColor(2)),
                     qPrintable(QStringLiteral("no Fz pixel at t=%1 Fz=%2").arg(e.t_s).arg(e.wrench[2])));
            ++checked;
        }
        QVERIFY(checked > 5);
        // And none where there is no data: the upper left corner above the curve's maximum.
        double fzMax = -1e9;
        for (size_t i = plot.buffer().lowerBound(t0); i < plot.buffer().size(); ++i) fzMax = std::max<double>(fzMax, plot.buffer().at(i).wrench[2]);
        if (fzMax < m.yMax() - 0.02 * (m.yMax() - m.yMin()))
            QVERIFY(!colorNear(image, QPointF(m.pixels().left() + 20, m.toPixelY(m.yMax()) + 2), FtPlotWidget::channelColor(2), 1, 20));
    }

    void marksEachPhaseAndTSpanAsTheTrialStreams() {
        // A trial on the virtual cell; each phase start is heard where it falls in the stream.
        cell::VirtualCell virtualCell;
        std::vector<protocol::SensorSample> received;
        struct Heard {
            Phase phase;
            double start_s;
            size_t at; ///< samples received before it
        };
        std::vector<Heard> heard;
        const auto subscription = virtualCell.sensor().subscribe([&](const protocol::SensorSample& s) { received.push_back(s); });
        cell::CellDevices devices = virtualCell.devices();
        devices.phaseStarted = [&](Phase phase, double start_s) { heard.push_back({phase, start_s, received.size()}); };
        cell::PoseOffset offset;
        offset.dx_mm = 1.0;
        const cell::RecordedTrial trial = cell::runTrial(devices, "live", offset, 11);
        virtualCell.sensor().unsubscribe(subscription);
        QCOMPARE(int(heard.size()), 3);
        QCOMPARE(heard[0].phase, Phase::Assembly);
        QCOMPARE(heard[0].start_s, trial.assemblyStart_s);

        // Fed sample by sample as the snapshots would, each start after the samples before it.
        FtPlotWidget plot;
        plot.setBufferSeconds(600);
        plot.setTSpan(2.0);
        showAndWait(plot);
        size_t next = 0;
        for (size_t i = 0; i < received.size(); ++i) {
            for (; next < heard.size() && heard[next].at == i; ++next)
                plot.markPhaseStart(heard[next].phase, heard[next].start_s);
            plot.appendSamples({received[i]});
            if (i != heard[0].at + 1) continue;
            // Mid-trial, just after the assembly began: its line and the cut-off 2 s on, no probes yet.
            const QVector<MarkerLine> lines = plot.markerLines();
            QCOMPARE(int(lines.size()), 2);
            QCOMPARE(lines[0].label, QStringLiteral("assembly"));
            QVERIFY(!lines[0].tSpan);
            QCOMPARE(lines[0].t_s, plot.buffer().plotTime_s(trial.assemblyStart_s));
            QCOMPARE(lines[1].label, QStringLiteral("t_span 2 s"));
            QVERIFY(lines[1].tSpan);
            QCOMPARE(lines[1].t_s, lines[0].t_s + 2.0);
            QVERIFY(lines[1].t_s > plot.buffer().lastTime_s()); // drawn ahead of the stream
        }
        QCOMPARE(next, heard.size());
        // Every phase's line sits at its recorded profile's first sample.
        const QVector<MarkerLine> lines = plot.markerLines();
        QCOMPARE(int(lines.size()), 4);
        QCOMPARE(lines[2].label, QStringLiteral("probe_px"));
        QCOMPARE(lines[3].label, QStringLiteral("probe_nx"));
        for (const PhaseMarker& marker : plot.phaseMarkers()) {
            const Profile& profile = trial.trial.phases.at(marker.phase);
            const auto& e = plot.buffer().at(plot.buffer().lowerBound(marker.t_s + profile.t[0] - 1e-9));
            QCOMPARE(e.wrench[2], static_cast<float>(profile.channels[2][0]));
        }
    }

    void repaintsAreCappedWhileStreaming() {
        FtPlotWidget plot;
        showAndWait(plot);
        PaintCounter counter;
        plot.installEventFilter(&counter);
        const int batches = 400;
        double t = 0;
        for (int b = 0; b < batches; ++b) {
            plot.appendSamples(ramp(10, t, 0.001)); // 1 kHz data in 10-sample batches
            t += 0.01;
            QCoreApplication::processEvents();
        }
        QTRY_VERIFY_WITH_TIMEOUT(counter.paints >= 1, 2000);
        QCOMPARE(plot.buffer().size(), size_t(batches * 10));
        // A repaint per batch would give 400; the frame timer allows about one per 33 ms.
        QVERIFY2(counter.paints < batches / 4, qPrintable(QString::number(counter.paints)));
        QCOMPARE(plot.repaintIntervalMs(), 33);
    }

    void pauseZoomAndAutoscale() {
        FtPlotWidget plot;
        plot.setBufferSeconds(100);
        plot.setTimeWindowSeconds(4.0);
        plot.resize(800, 500);
        plot.appendSamples(ramp(1000)); // 0 .. 9.99 s
        QCOMPARE(plot.visibleTimeRange().second, 9.99);
        plot.setPaused(true);
        plot.appendSamples(ramp(500, 10.0)); // data keeps arriving
        QCOMPARE(plot.buffer().size(), size_t(1500));
        QCOMPARE(plot.visibleTimeRange(), std::make_pair(9.99 - 4.0, 9.99)); // the view is frozen
        plot.setPaused(false);
        QCOMPARE(plot.visibleTimeRange().second, plot.buffer().lastTime_s());

        // Zooming pauses and halves the window around the anchor.
        plot.zoomTime(0.5, 13.0);
        QVERIFY(plot.isPaused());
        const auto z = plot.visibleTimeRange();
        QVERIFY(std::abs((z.second - z.first) - 2.0) < 1e-9);
        QVERIFY(z.first < 13.0 && z.second > 13.0);
        plot.panTime(1.0);
        QVERIFY(std::abs(plot.visibleTimeRange().first - (z.first + 1.0)) < 1e-9);
        plot.setValueRange(0, -100, 100);
        QCOMPARE(plot.visibleValueRange(0), std::make_pair(-100.0, 100.0));
        plot.autoscale();
        const auto a = plot.visibleTimeRange();
        QVERIFY(std::abs((a.second - a.first) - 4.0) < 1e-9);
        // Autoscaled values enclose the visible data of the panel (forces: Fx..Fz), a little padded.
        const auto v = plot.visibleValueRange(0);
        double lo = 1e9, hi = -1e9;
        for (size_t i = plot.buffer().lowerBound(a.first); i < plot.buffer().size() && plot.buffer().at(i).t_s <= a.second; ++i)
            for (int c = 0; c < 3; ++c) {
                lo = std::min<double>(lo, plot.buffer().at(i).wrench[static_cast<size_t>(c)]);
                hi = std::max<double>(hi, plot.buffer().at(i).wrench[static_cast<size_t>(c)]);
            }
        QVERIFY(v.first < lo && v.second > hi);
        QVERIFY(v.second - v.first < 1.2 * (hi - lo));

        // A rubber band drag zooms to the rectangle.
        showAndWait(plot);
        const PlotMapping m = plot.panelMapping(0);
        const QPoint from = m.toPixel(a.first + 1.0, v.second * 0.5).toPoint();
        const QPoint to = m.toPixel(a.first + 2.0, v.first * 0.5).toPoint();
        QTest::mousePress(&plot, Qt::LeftButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(to), plot.mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton, {});
        QCoreApplication::sendEvent(&plot, &move);
        QTest::mouseRelease(&plot, Qt::LeftButton, {}, to);
        const auto r = plot.visibleTimeRange();
        QVERIFY(std::abs(r.first - (a.first + 1.0)) < 0.02 && std::abs(r.second - (a.first + 2.0)) < 0.02);
        QVERIFY(std::abs(plot.visibleValueRange(0).second - v.second * 0.5) < 0.05 * (v.second - v.first));
    }

    void overlayDrawsTheSelectedTrialsInTheirStateColours() {
        testing::SyntheticSpec spec;
        spec.states = {1, 3};
        spec.trialsPerState = 2;
        spec.probing = false;
        const Dataset dataset = testing::syntheticDataset(spec);
        QStringList ids;
        for (const Trial& t : dataset.trials) ids << QString::fromStdString(t.id);

        TrialSelection selection;
        FtPlotWidget plot;
        for (int c = 0; c < 6; ++c) plot.setChannelVisible(c, c == 2);
        plot.setDataset(&dataset);
        plot.setSelection(&selection);
        plot.setMode(FtPlotWidget::Mode::Overlay);
        plot.setTSpan(2.0);
        selection.select({ids[0], ids[2]}); // one of each state
        QCOMPARE(plot.overlayTrials(), QStringList({ids[0], ids[2]}));
        showAndWait(plot);
        const QImage image = plot.grab().toImage();
        const PlotMapping m = plot.panelMapping(0);
        QVERIFY(std::abs(m.xMin()) < 1e-12); // aligned at phase start
        for (int k : {0, 2}) {
            const Trial& trial = dataset.trials[static_cast<size_t>(k)];
            const Profile& p = trial.phase(Phase::Assembly);
            const QColor color = stateColor(trial.state);
            int hits = 0, tries = 0;
            for (size_t i = 20; i < p.size() - 20; i += 23, ++tries)
                hits += colorNear(image, m.toPixel(p.t[i], p.channels[2][i]), color, 2, 30);
            // Where the two curves cross the other may be on top: most points must show.
            QVERIFY2(hits >= tries * 3 / 4, qPrintable(QStringLiteral("state %1: %2 of %3").arg(*trial.state).arg(hits).arg(tries)));
        }
        // The unselected trials are not drawn.
        QVERIFY(stateColor(1) != stateColor(3));
    }

    void exportsCsvOfTheVisibleDataAndImages() {
        QTemporaryDir dir;
        FtPlotWidget plot;
        plot.resize(700, 400);
        plot.setBufferSeconds(100);
        plot.appendSamples(ramp(300)); // 0 .. 2.99 s
        plot.setTimeRange(1.0, 2.0);
        plot.setChannelVisible(4, false);
        const QString csv = dir.filePath(QStringLiteral("live.csv"));
        QVERIFY(plot.exportCsv(csv));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.front(), QStringLiteral("t [s],Fx [N],Fy [N],Fz [N],Tx [N m],Tz [N m]"));
        QCOMPARE(lines.size(), 1 + 101); // samples 1.00 .. 2.00
        const QStringList row = lines[1].split(QLatin1Char(','));
        QCOMPARE(row.size(), 6);
        QVERIFY(std::abs(row[0].toDouble() - 1.0) < 1e-9);
        QVERIFY(std::abs(row[3].toDouble() - 3 * std::sin(0.5 * 1.0 + 2)) < 1e-5); // Fz, stored as float

        testing::SyntheticSpec spec;
        spec.states = {2};
        spec.trialsPerState = 2;
        spec.probing = false;
        const Dataset dataset = testing::syntheticDataset(spec);
        plot.setOverlayTrials(&dataset, {QString::fromStdString(dataset.trials[1].id)});
        plot.setMode(FtPlotWidget::Mode::Overlay);
        const QString overlayCsv = dir.filePath(QStringLiteral("overlay.csv"));
        QVERIFY(plot.exportCsv(overlayCsv));
        QFile g(overlayCsv);
        QVERIFY(g.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList olines = QString::fromUtf8(g.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(olines.front().startsWith(QStringLiteral("trial,state,t [s],Fx [N]")));
        QCOMPARE(olines.size() - 1, int(dataset.trials[1].phase(Phase::Assembly).size()));
        QVERIFY(olines[1].startsWith(QString::fromStdString(dataset.trials[1].id) + QStringLiteral(",2,")));

        const QString png = dir.filePath(QStringLiteral("plot.png"));
        const QString svg = dir.filePath(QStringLiteral("plot.svg"));
        QVERIFY(plot.exportImage(png));
        QVERIFY(plot.exportImage(svg));
        QImage read(png);
        QCOMPARE(read.size(), QSize(700, 400));
        QFile s(svg);
        QVERIFY(s.open(QIODevice::ReadOnly));
        const QByteArray svgText = s.readAll();
        QVERIFY(svgText.contains("<svg") && svgText.contains("</svg>") && (svgText.contains("<polyline") || svgText.contains("<path")));
        QVERIFY(!plot.exportImage(dir.filePath(QStringLiteral("plot.nope"))));
        QVERIFY(!plot.exportCsv(dir.filePath(QStringLiteral("no/such/dir/x.csv"))));

        for (const QString& path : {csv, png, svg}) {
            const QString problem = testing::checkExportReplacesWhole(path, [&plot](const QString& p) {
                return p.endsWith(QLatin1String(".csv")) ? plot.exportCsv(p) : plot.exportImage(p);
            });
            QVERIFY2(problem.isEmpty(), qPrintable(problem));
        }
    }

    void settingsSurviveANewWidget() {
        {
            FtPlotWidget plot;
            plot.setTimeWindowSeconds(7.0);
            plot.setPanelLayout(FtPlotWidget::PanelLayout::SixStrips);
            plot.setChannelVisible(1, false);
        }
        FtPlotWidget again;
        QCOMPARE(again.timeWindowSeconds(), 7.0);
        QCOMPARE(again.panelLayout(), FtPlotWidget::PanelLayout::SixStrips);
        QVERIFY(!again.isChannelVisible(1));
        QCOMPARE(again.panelCount(), 5);
        again.setChannelVisible(1, true);
        again.setPanelLayout(FtPlotWidget::PanelLayout::ForcesAndTorques);
        QCOMPARE(again.panelCount(), 2);
    }
};

QTEST_MAIN(TestFtPlot)
#include "tst_widget_ftplot.moc"
