// SPDX-License-Identifier: Apache-2.0
// The F/T plot's drawing: panels, live curves with their phase and t_span markers, overlays, legend.
#include "ftplot/FtPlotWidget.h"

#include "ftplot/MinMaxDecimator.h"

#include "common/ChannelText.h"
#include "common/PhaseText.h"
#include "common/StateColors.h"
#include "common/StateText.h"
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
    drawLegend(painter, legendRect(size));
    const QVector<QVector<int>> all = panels();
    if (all.isEmpty()) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, tr("No channel shown (keys 1-6 or the context menu)"));
        painter.restore();
        return;
    }
    for (int p = 0; p < all.size(); ++p) {
        const PlotMapping m = panelMapping(p, size);
        AxisStyle style;
        style.xLabel = tr("t [s]");
        style.yLabel = panelAxisTitle(p, size);
        style.xTickLabels = p == all.size() - 1;
        style.maxYTicks = all.size() > 3 ? 3 : 5;
        drawAxes(painter, m, style);
        painter.save();
        painter.setClipRect(m.pixels().toAlignedRect().adjusted(1, 1, -1, -1)); // integer: the fast clip path
        if (_mode == Mode::Live)
            drawLive(painter, m, all[p]);
        else
            drawOverlay(painter, m, all[p].front());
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
    if (QFontMetricsF(font()).horizontalAdvance(title) <= panelMapping(panel, size).pixels().height()) return title;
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

/// A marker's label at the top of the panel, right of its line, or left of it near the edge, on a
/// white box: the curves pass under it, never through its text. `rowsRight` holds the right end of
/// the labels drawn so far on each text row: a label that would cover one goes a row lower.
void drawMarkerLabel(QPainter& painter, const PlotMapping& m, double x, const QString& label,
                     std::vector<double>* rowsRight = nullptr) {
    const QFontMetricsF fm(painter.font());
    const double w = fm.horizontalAdvance(label);
    const double left = x + 3 + w > m.pixels().right() - 2 ? x - 3 - w : x + 3;
    std::size_t row = 0;
    if (rowsRight) {
        while (row < rowsRight->size() && (*rowsRight)[row] > left - 4) ++row;
        if (row == rowsRight->size()) rowsRight->push_back(0.0);
        (*rowsRight)[row] = left + w + 2;
    }
    const double top = m.pixels().top() + 1 + double(row) * fm.height();
    const QRectF box(left - 2, top, w + 4, fm.height());
    painter.fillRect(box, QColor(255, 255, 255, 225));
    painter.drawText(QPointF(left, top + fm.ascent()), label);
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
    std::vector<double> rowsRight;
    for (const MarkerLine& line : markerLines()) {
        if (line.t_s < m.xMin() || line.t_s > m.xMax()) continue;
        const QColor color = line.tSpan ? QColor(190, 60, 60) : QColor(90, 90, 90);
        const double x = m.toPixelX(line.t_s);
        painter.setPen(QPen(color, 1.0, Qt::DashLine));
        painter.drawLine(QPointF(x, m.pixels().top()), QPointF(x, m.pixels().bottom()));
        painter.setPen(color);
        drawMarkerLabel(painter, m, x, line.label, &rowsRight);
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
    if (_tSpan_s > 0 && _tSpan_s >= m.xMin() && _tSpan_s <= m.xMax()) {
        const double x = m.toPixelX(_tSpan_s);
        painter.setPen(QPen(QColor(190, 60, 60), 1.0, Qt::DashLine));
        painter.drawLine(QPointF(x, m.pixels().top()), QPointF(x, m.pixels().bottom()));
        drawMarkerLabel(painter, m, x, tr("t_span %1 s").arg(_tSpan_s, 0, 'g', 3));
    }
}

void FtPlotWidget::drawLegend(QPainter& painter, const QRectF& rect) const {
    const QFontMetricsF fm(painter.font());
    double x = rect.left() + 10;
    const double y = rect.center().y();
    const auto entry = [&](const QColor& color, const QString& text) {
        painter.setPen(QPen(color, 2.5));
        painter.drawLine(QPointF(x, y), QPointF(x + 16, y));
        painter.setPen(QColor(40, 40, 40));
        painter.drawText(QPointF(x + 20, y + fm.ascent() / 2 - 1), text);
        x += 20 + fm.horizontalAdvance(text) + 14;
    };
    QString status;
    if (_mode == Mode::Live) {
        status = _paused ? tr("paused · %1 s buffered").arg(_buffer.lastTime_s() - _buffer.firstTime_s(), 0, 'f', 1)
                         : tr("live · %1 s window").arg(_window_s, 0, 'g', 3);
        // The units are on the axes too: they are left out when the entries and the status would not fit.
        const auto label = [&](int c, bool unit) {
            return unit ? tr("%1 [%2]").arg(channelLabelText(c), channelUnitText(c)) : channelLabelText(c);
        };
        double needed = 10 + fm.horizontalAdvance(status) + 10;
        for (int c = 0; c < kChannelCount; ++c)
            if (_visible[static_cast<size_t>(c)]) needed += 20 + fm.horizontalAdvance(label(c, true)) + 14;
        const bool units = needed <= rect.width();
        for (int c = 0; c < kChannelCount; ++c)
            if (_visible[static_cast<size_t>(c)]) entry(channelColor(c), label(c, units));
    } else {
        QVector<int> states;
        bool unlabelled = false;
        int shown = 0;
        for (const QString& id : _overlayIds) {
            const TrialCurves* it = overlayTrial(id);
            if (!it) continue;
            ++shown;
            if (!it->state) unlabelled = true;
            else if (!states.contains(*it->state)) states.push_back(*it->state);
        }
        std::sort(states.begin(), states.end());
        for (int s : states) entry(stateColor(s), stateLabelText(s));
        if (unlabelled) entry(stateColor(std::nullopt), tr("unlabelled"));
        status = tr("%1 · %n trial(s), aligned at phase start", nullptr, shown).arg(phaseLabelText(_overlayPhase));
    }
    painter.setPen(_paused && _mode == Mode::Live ? QColor(190, 60, 60) : QColor(90, 90, 90));
    const double w = fm.horizontalAdvance(status);
    painter.drawText(QPointF(std::max(x, rect.right() - w - 10), y + fm.ascent() / 2 - 1), status);
}

} // namespace snapid::widgets
