// SPDX-License-Identifier: Apache-2.0
// The F/T plot's drawing: panels, live curves and overlays (the markers and the legend: FtPlotLabels.cpp).
#include "ftplot/FtPlotWidget.h"

#include "ftplot/MinMaxDecimator.h"

#include "common/ChannelText.h"
#include "common/StateColors.h"
#include "common/TrialSelection.h"

#include "method/Channel.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <vector>

namespace snapid::widgets {

// --- painting ------------------------------------------------------------------------------

void FtPlotWidget::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    render(painter, size());
}

void FtPlotWidget::render(QPainter& painter, const QSize& size) const {
    painter.save();
    painter.setFont(font());
    painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawLegend(painter, size);
    const QVector<QVector<int>> all = panels();
    if (all.isEmpty()) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, tr("No channel shown (keys 1-6 or the context menu)"));
        painter.restore();
        return;
    }
    for (int p = 0; p < all.size(); ++p) {
        const PlotMapping m = panelMapping(p, size);
        drawAxes(painter, m, panelAxisStyle(p, size));
        painter.save();
        painter.setClipRect(m.pixels().toAlignedRect().adjusted(1, 1, -1, -1)); // integer: the fast clip path
        if (_mode == Mode::Live)
            drawLive(painter, m, all[p]);
        else
            drawOverlay(painter, m, all[p].front());
        drawMarkers(painter, m, markerLabels(p, size));
        painter.restore();
    }
    if (_mode == Mode::Overlay && _overlayIds.isEmpty()) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, tr("Select trials in the trial browser to overlay them"));
    }
    painter.restore();
}

QString FtPlotWidget::panelAxisTitle(int panel, QSize size) const {
    const QVector<int> channels = panels().value(panel);
    if (channels.isEmpty()) return {};
    const QString title = panelTitle(channels);
    // A short strip takes the title without its unit (the legend and the export keep it).
    if (!size.isValid()) size = this->size();
    if (QFontMetricsF(font()).horizontalAdvance(title) <= panelRect(panel, size).height()) return title;
    if (channels.size() == 1) return channelLabelText(channels.front());
    const qsizetype unit = title.indexOf(QLatin1String(" ["));
    return unit > 0 ? title.left(unit) : title;
}

namespace {

/// The polyline of samples first..last (exclusive) of a curve, decimated when there are more
/// points than two per pixel column.
template <class TimeOf, class ValueOf>
QPolygonF curvePolyline(const PlotMapping& m, size_t first, size_t last, TimeOf timeOf, ValueOf valueOf) {
    QPolygonF line;
    if (last <= first) return line;
    const int columns = std::max(1, static_cast<int>(m.pixels().width()));
    if (last - first > static_cast<size_t>(2 * columns)) {
        MinMaxDecimator decimator(m.xMin(), m.xMax(), columns);
        for (size_t i = first; i < last; ++i) decimator.add(timeOf(i), valueOf(i));
        return decimator.polyline(m.pixels().left(), m.pixels().width(), [&m](double v) { return m.toPixelY(v); });
    }
    line.reserve(static_cast<int>(last - first));
    for (size_t i = first; i < last; ++i) line << m.toPixel(timeOf(i), valueOf(i));
    return line;
}

} // namespace

void FtPlotWidget::drawLive(QPainter& painter, const PlotMapping& m, const QVector<int>& channels) const {
    // One sample beyond each edge so the curve reaches the frame.
    size_t first = _buffer.lowerBound(m.xMin());
    size_t last = std::min(_buffer.size(), _buffer.lowerBound(m.xMax()) + 1);
    if (first > 0) --first;
    for (int c : channels) {
        const QPolygonF line = curvePolyline(
            m, first, last, [this](size_t i) { return _buffer.at(i).t_s; },
            [this, c](size_t i) { return double(_buffer.at(i).wrench[static_cast<size_t>(c)]); });
        // A decimated curve has a point every pixel or so: it is drawn with a cosmetic 1 px pen
        // without antialiasing (the raster engine's fast line path; a wider pen strokes the
        // whole polyline as a path, ~100x slower). Sparse curves get a smooth 1.5 px line.
        const bool dense = line.size() >= 2 * m.pixels().width();
        QPen pen(channelColor(c), dense ? 1.0 : 1.5);
        pen.setCosmetic(dense);
        painter.setPen(pen);
        painter.setRenderHint(QPainter::Antialiasing, !dense);
        painter.drawPolyline(line);
    }
}

void FtPlotWidget::drawOverlay(QPainter& painter, const PlotMapping& m, int channel) const {
    const QString current = _selection ? _selection->current() : QString();
    // Current trial last (on top); excluded ones first and dimmed.
    QStringList order;
    for (const QString& id : _overlayIds)
        if (_excluded.contains(id) && id != current) order << id;
    for (const QString& id : _overlayIds)
        if (!_excluded.contains(id) && id != current) order << id;
    if (_overlayIds.contains(current)) order << current;
    for (const QString& id : order) {
        const TrialCurves* it = overlayTrial(id);
        if (!it) continue;
        const Profile& prof = it->phases.at(_overlayPhase);
        QColor color = stateColor(it->state);
        const bool excluded = _excluded.contains(id);
        if (excluded) color.setAlpha(70);
        painter.setPen(QPen(color, id == current ? 2.6 : 1.3, excluded ? Qt::DashLine : Qt::SolidLine));
        const auto& values = prof.channels[static_cast<size_t>(channel)];
        painter.drawPolyline(curvePolyline(
            m, 0, prof.size(), [&prof](size_t i) { return prof.t[i]; }, [&values](size_t i) { return values[i]; }));
    }
}

} // namespace snapid::widgets
