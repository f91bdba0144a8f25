// SPDX-License-Identifier: Apache-2.0
// The F/T plot's texts at the sizes the Studio gives it: virtual-cell trials overlaid with the
// model's t_span, and a trial streamed live with its phase and t_span markers. Every marker label
// lies inside its panel, off every curve, and touches no other text (another label, a tick value,
// an axis title, also a neighbouring panel's, the legend); the legend's texts are whole and within
// the plot. The rectangles are the ones the painter draws at; the rendered image shows each
// label's text in its rectangle.
#include "ftplot/FtPlotWidget.h"

#include "common/TrialSelection.h"

#include "cell/BatchSimulation.h"
#include "cell/CellTrial.h"
#include "cell/VirtualCell.h"

#include <QFontMetricsF>
#include <QImage>
#include <QLineF>
#include <QPainter>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include <utility>
#include <vector>

using namespace snapid;
using namespace snapid::widgets;

namespace {

/// The F/T plot's size in the Studio's default layout (the dock's view, measured with
/// `snapid-studio --screenshot F --view ftPlot` on a screen of that size, less the dock's
/// title), the dock dragged taller, and the user guide's screenshot.
const std::vector<std::pair<const char*, QSize>> kSizes = {
    {"studio 1280x800", QSize(418, 200)},
    {"studio 1600x1000", QSize(523, 214)},
    {"dragged taller", QSize(523, 420)},
    {"screenshot 1000x620", QSize(1000, 620)},
};

struct Text {
    QRectF rect;
    QString what;
};

/// Every text the plot writes at `size`, named for the failure message.
std::vector<Text> allTexts(const FtPlotWidget& plot, QSize size) {
    std::vector<Text> texts;
    for (int p = 0; p < plot.panelCount(); ++p) {
        for (const PlotLabel& l : plot.markerLabels(p, size))
            texts.push_back({l.rect, QStringLiteral("panel %1 marker '%2'").arg(p).arg(l.text)});
        for (const AxisLabel& l : plot.panelAxisLabels(p, size))
            texts.push_back({l.rect, QStringLiteral("panel %1 axis '%2'").arg(p).arg(l.text)});
    }
    for (const PlotLabel& l : plot.legendLabels(size)) texts.push_back({l.rect, QStringLiteral("legend '%1'").arg(l.text)});
    return texts;
}

QString describe(const QRectF& r) {
    return QStringLiteral("(%1,%2 %3x%4)").arg(r.left(), 0, 'f', 1).arg(r.top(), 0, 'f', 1).arg(r.width(), 0, 'f', 1).arg(r.height(), 0, 'f', 1);
}

/// Empty when no two texts of `plot` overlap (their boxes may touch edge to edge, as lines of text do).
QString overlappingTexts(const FtPlotWidget& plot, QSize size) {
    const std::vector<Text> texts = allTexts(plot, size);
    QStringList found;
    for (size_t i = 0; i < texts.size(); ++i)
        for (size_t j = i + 1; j < texts.size(); ++j) {
            const QRectF both = texts[i].rect.intersected(texts[j].rect);
            if (both.width() > 0.01 && both.height() > 0.01)
                found << texts[i].what + describe(texts[i].rect) + QStringLiteral(" on ") + texts[j].what + describe(texts[j].rect);
        }
    return found.join(QStringLiteral("; "));
}

/// True when the polyline through `points` (pixels) passes through `rect` grown by `halfPen`.
bool crosses(const QPolygonF& points, const QRectF& rect, double halfPen) {
    const QRectF r = rect.adjusted(-halfPen, -halfPen, halfPen, halfPen);
    const QLineF edges[] = {{r.topLeft(), r.topRight()}, {r.topRight(), r.bottomRight()},
                            {r.bottomRight(), r.bottomLeft()}, {r.bottomLeft(), r.topLeft()}};
    for (int i = 0; i < points.size(); ++i) {
        if (r.contains(points[i])) return true;
        if (i == 0) continue;
        const QLineF segment(points[i - 1], points[i]);
        for (const QLineF& edge : edges)
            if (segment.intersects(edge) == QLineF::BoundedIntersection) return true;
    }
    return false;
}

/// Empty when each marker label of `plot` lies inside its panel, off every curve in `curves`
/// (per panel, in data coordinates), and shows its text in its box in the rendered image.
QString misplacedMarkerLabels(const FtPlotWidget& plot, QSize size, const std::vector<std::vector<QPolygonF>>& curves) {
    QImage image(size, QImage::Format_ARGB32);
    {
        QPainter painter(&image);
        plot.render(painter, size);
    }
    QStringList found;
    for (int p = 0; p < plot.panelCount(); ++p) {
        const PlotMapping m = plot.panelMapping(p, size);
        for (const PlotLabel& l : plot.markerLabels(p, size)) {
            const QString what = QStringLiteral("panel %1 '%2' %3").arg(p).arg(l.text, describe(l.rect));
            if (!m.pixels().contains(l.rect)) found << what + QStringLiteral(" leaves the panel ") + describe(m.pixels());
            for (const QPolygonF& curve : curves[static_cast<size_t>(p)]) {
                QPolygonF pixels;
                for (const QPointF& point : curve)
                    if (point.x() >= m.xMin() && point.x() <= m.xMax()) pixels << m.toPixel(point.x(), point.y());
                if (crosses(pixels, l.rect, 1.5)) {
                    found << what + QStringLiteral(" lies on a curve");
                    break;
                }
            }
            int inked = 0;
            // Inside the box's edge: the frame and the dashed line beside it have the grey too.
            const QRect box = l.rect.adjusted(1, 1, -1, -1).toAlignedRect().intersected(image.rect());
            for (int y = box.top(); y <= box.bottom(); ++y)
                for (int x = box.left(); x <= box.right(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    inked += std::abs(c.red() - l.color.red()) + std::abs(c.green() - l.color.green()) +
                                 std::abs(c.blue() - l.color.blue()) < 90;
                }
            if (inked < 10) found << what + QStringLiteral(" is not drawn there (%1 px of its colour)").arg(inked);
        }
    }
    return found.join(QStringLiteral("; "));
}

/// True when `panel` is tall enough for a text row above its curves (half of it for each): a
/// shorter strip (the Studio's default dock holds three of about 25 px) shows its marker lines
/// without labels.
bool roomForALabel(const FtPlotWidget& plot, int panel, QSize size) {
    return plot.panelMapping(panel, size).pixels().height() >= 2 * (QFontMetricsF(plot.font()).height() + 2);
}

/// Empty when the legend's texts are whole (not elided) and within the plot's width.
QString cutLegend(const FtPlotWidget& plot, QSize size) {
    QStringList found;
    for (const PlotLabel& l : plot.legendLabels(size)) {
        if (l.text.contains(QChar(0x2026))) found << QStringLiteral("'%1' is elided").arg(l.text);
        if (l.rect.left() < 0 || l.rect.right() > size.width())
            found << QStringLiteral("'%1' %2 leaves the %3 px").arg(l.text, describe(l.rect)).arg(size.width());
    }
    return found.join(QStringLiteral("; "));
}

/// Empty when the marker labels are placed right, no two texts overlap and the legend is whole.
QString textProblems(const FtPlotWidget& plot, QSize size, const std::vector<std::vector<QPolygonF>>& curves) {
    QStringList problems{misplacedMarkerLabels(plot, size, curves), overlappingTexts(plot, size), cutLegend(plot, size)};
    problems.removeAll(QString());
    return problems.join(QStringLiteral("; "));
}

} // namespace

class TestFtPlotLabels : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SnapID-tests"));
        QSettings().clear();
        // Trials of the paper's grid on the virtual cell (every ninth pattern), several states.
        std::vector<cell::PlannedTrial> plan;
        const auto full = cell::paperTrainingPlan(0);
        for (size_t i = 0; i < full.size(); i += 9) plan.push_back(full[i]);
        _dataset = cell::simulatePlan(plan, "labels");
        QVERIFY(_dataset.trials.size() >= 8);
    }

    void overlayLabelsKeepOffTheCurvesAndEachOther_data() {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QVector<int>>("channels");
        for (const auto& [name, size] : kSizes) {
            QTest::newRow(qPrintable(QStringLiteral("%1, Fx Fz Tx").arg(QLatin1String(name)))) << size << QVector<int>{0, 2, 3};
            QTest::newRow(qPrintable(QStringLiteral("%1, six").arg(QLatin1String(name)))) << size << QVector<int>{0, 1, 2, 3, 4, 5};
        }
    }
    void overlayLabelsKeepOffTheCurvesAndEachOther() {
        QFETCH(QSize, size);
        QFETCH(QVector<int>, channels);
        QStringList ids;
        for (const Trial& t : _dataset.trials) ids << QString::fromStdString(t.id);
        TrialSelection selection;
        FtPlotWidget plot;
        plot.setDataset(&_dataset);
        plot.setSelection(&selection);
        plot.setMode(FtPlotWidget::Mode::Overlay);
        plot.setTSpan(2.0);
        for (int c = 0; c < 6; ++c) plot.setChannelVisible(c, channels.contains(c));
        selection.select(ids, ids.front()); // the current one drawn thicker, on top
        QCOMPARE(plot.panelCount(), int(channels.size()));

        // Each strip tall enough labels the t_span line; when none is, the legend names it.
        bool labelled = false;
        for (int p = 0; p < plot.panelCount(); ++p) labelled = labelled || !plot.markerLabels(p, size).isEmpty();
        bool inLegend = false;
        for (const PlotLabel& l : plot.legendLabels(size)) inLegend = inLegend || l.text == QStringLiteral("t_span 2 s");
        QVERIFY2(labelled != inLegend, labelled ? "t_span is labelled twice" : "t_span is named nowhere");

        std::vector<std::vector<QPolygonF>> curves(static_cast<size_t>(plot.panelCount()));
        for (int p = 0; p < plot.panelCount(); ++p) {
            if (roomForALabel(plot, p, size)) QVERIFY2(!plot.markerLabels(p, size).isEmpty(), "the strip shows t_span");
            const size_t channel = static_cast<size_t>(plot.panelChannels(p).front());
            for (const Trial& t : _dataset.trials) {
                const Profile& profile = t.phase(Phase::Assembly);
                QPolygonF curve;
                for (size_t i = 0; i < profile.size(); ++i) curve << QPointF(profile.t[i], profile.channels[channel][i]);
                curves[static_cast<size_t>(p)].push_back(curve);
            }
        }
        const QString problems = textProblems(plot, size, curves);
        QVERIFY2(problems.isEmpty(), qPrintable(problems));
    }

    void liveMarkerLabelsKeepOffTheCurvesAndEachOther_data() {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("strips");
        for (const auto& [name, size] : kSizes) {
            QTest::newRow(qPrintable(QStringLiteral("%1, forces and torques").arg(QLatin1String(name)))) << size << false;
            QTest::newRow(qPrintable(QStringLiteral("%1, six strips").arg(QLatin1String(name)))) << size << true;
        }
    }
    void liveMarkerLabelsKeepOffTheCurvesAndEachOther() {
        QFETCH(QSize, size);
        QFETCH(bool, strips);
        // One trial streamed from the virtual cell, its phases marked as the cell announces them.
        cell::VirtualCell virtualCell;
        std::vector<protocol::SensorSample> stream;
        const auto subscription = virtualCell.sensor().subscribe([&](const protocol::SensorSample& s) { stream.push_back(s); });
        std::vector<std::pair<Phase, double>> starts;
        cell::CellDevices devices = virtualCell.devices();
        devices.phaseStarted = [&](Phase phase, double t) { starts.push_back({phase, t}); };
        cell::PoseOffset offset;
        offset.dx_mm = 1.5;
        cell::runTrial(devices, "live", offset, 21);
        virtualCell.sensor().unsubscribe(subscription);

        FtPlotWidget plot; // the Studio's defaults: a 10 s window
        plot.setPanelLayout(strips ? FtPlotWidget::PanelLayout::SixStrips : FtPlotWidget::PanelLayout::ForcesAndTorques);
        plot.setTSpan(2.0);
        plot.appendSamples(stream);
        for (const auto& [phase, t] : starts) plot.markPhaseStart(phase, t);
        QCOMPARE(int(plot.markerLines().size()), 4); // assembly, t_span, probe_px, probe_nx

        std::vector<std::vector<QPolygonF>> curves(static_cast<size_t>(plot.panelCount()));
        for (int p = 0; p < plot.panelCount(); ++p) {
            if (roomForALabel(plot, p, size)) QVERIFY2(!plot.markerLabels(p, size).isEmpty(), "the strip labels its markers");
            for (int c : plot.panelChannels(p)) {
                QPolygonF curve;
                for (size_t i = 0; i < plot.buffer().size(); ++i)
                    curve << QPointF(plot.buffer().at(i).t_s, plot.buffer().at(i).wrench[static_cast<size_t>(c)]);
                curves[static_cast<size_t>(p)].push_back(curve);
            }
        }
        const QString problems = textProblems(plot, size, curves);
        QVERIFY2(problems.isEmpty(), qPrintable(problems));
    }

private:
    Dataset _dataset;
};

QTEST_MAIN(TestFtPlotLabels)
#include "tst_widget_ftplot_labels.moc"
