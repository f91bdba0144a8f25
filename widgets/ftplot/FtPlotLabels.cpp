// SPDX-License-Identifier: Apache-2.0
// Where the F/T plot's texts go: the marker labels at the top of each panel, kept off the curves
// and off each other, and the legend's entries and status, shortened to the width it has.
#include "ftplot/FtPlotWidget.h"

#include "common/ChannelText.h"
#include "common/PhaseText.h"
#include "common/StateColors.h"
#include "common/StateText.h"

#include "method/Channel.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <vector>

namespace snapid::widgets {

namespace {
const QColor kTSpanColor(190, 60, 60);
const QColor kPhaseColor(90, 90, 90);

/// The text rows of marker labels a panel `height` high takes: at most half of it, the curves
/// keep the rest (panelMapping() maps them below the rows).
std::size_t labelRowsRoom(double height, double line) {
    return static_cast<std::size_t>(std::max(0.0, (height / 2 - 2) / line));
}
} // namespace

QString FtPlotWidget::tSpanText() const { return tr("t_span %1 s").arg(_tSpan_s, 0, 'g', 3); }

QVector<MarkerLine> FtPlotWidget::shownMarkerLines() const {
    if (_mode == Mode::Live) return markerLines();
    if (_tSpan_s > 0) return {MarkerLine{_tSpan_s, tSpanText(), true}};
    return {};
}

QVector<PlotLabel> FtPlotWidget::layoutMarkerLabels(const QRectF& rect, double t0, double t1, int* rows) const {
    QVector<PlotLabel> labels;
    std::vector<std::vector<QRectF>> rowBoxes; // the boxes placed so far, per text row
    const QFontMetricsF fm(font());
    const double line = fm.height();
    const std::size_t maxRows = labelRowsRoom(rect.height(), line);
    // The t_span labels first: when the rows are full, a phase's label is the one left out.
    QVector<MarkerLine> lines = shownMarkerLines();
    std::stable_partition(lines.begin(), lines.end(), [](const MarkerLine& l) { return l.tSpan; });
    if (t1 > t0) {
        for (const MarkerLine& marker : lines) {
            if (marker.t_s < t0 || marker.t_s > t1) continue;
            const double x = rect.left() + (marker.t_s - t0) * rect.width() / (t1 - t0);
            const double w = fm.horizontalAdvance(marker.label);
            if (w + 6 > rect.width()) continue; // a panel narrower than the text: the line alone
            // Right of its line, or left of it near the right edge; the box never leaves the panel.
            double left = x + 3 + w > rect.right() - 3 ? x - 3 - w : x + 3;
            left = std::clamp(left, rect.left() + 3, rect.right() - 3 - w);
            // The first row where the box keeps 2 px from every box already there.
            const auto clear = [&](const std::vector<QRectF>& boxes) {
                return std::none_of(boxes.begin(), boxes.end(), [&](const QRectF& b) {
                    return b.left() < left + w + 4 && b.right() > left - 4;
                });
            };
            std::size_t row = 0;
            while (row < rowBoxes.size() && !clear(rowBoxes[row])) ++row;
            if (row >= maxRows) continue; // no room left above the curves: the line alone
            if (row == rowBoxes.size()) rowBoxes.emplace_back();
            const QRectF box(left - 2, rect.top() + 1 + double(row) * line, w + 4, line);
            rowBoxes[row].push_back(box);
            labels.push_back({box, marker.label, marker.tSpan ? kTSpanColor : kPhaseColor});
        }
    }
    if (rows) *rows = static_cast<int>(rowBoxes.size());
    return labels;
}

void FtPlotWidget::drawMarkers(QPainter& painter, const PlotMapping& m, const QVector<PlotLabel>& labels) const {
    for (const MarkerLine& marker : shownMarkerLines()) {
        if (marker.t_s < m.xMin() || marker.t_s > m.xMax()) continue;
        const double x = m.toPixelX(marker.t_s);
        painter.setPen(QPen(marker.tSpan ? kTSpanColor : kPhaseColor, 1.0, Qt::DashLine));
        painter.drawLine(QPointF(x, m.pixels().top()), QPointF(x, m.pixels().bottom()));
    }
    // On a white box: the grid and the marker lines pass under the text, never through it.
    const QFontMetricsF fm(painter.font());
    for (const PlotLabel& label : labels) {
        painter.fillRect(label.rect, QColor(255, 255, 255, 225));
        painter.setPen(label.color);
        painter.drawText(QPointF(label.rect.left() + 2, label.rect.top() + fm.ascent()), label.text);
    }
}

QVector<PlotLabel> FtPlotWidget::legendLabels(QSize size) const {
    if (!size.isValid()) size = this->size();
    return layoutLegend(size.width(), legendNamesTSpan(size));
}

QRectF FtPlotWidget::legendRect(const QSize& size) const {
    int rows = 1;
    layoutLegend(size.width(), legendNamesTSpan(size), &rows);
    return QRectF(0, 0, size.width(), rows * QFontMetricsF(font()).height() + 10);
}

bool FtPlotWidget::legendNamesTSpan(const QSize& size) const {
    if (_mode != Mode::Overlay || !(_tSpan_s > 0) || panels().isEmpty()) return false;
    const auto [t0, t1] = visibleTimeRange();
    if (_tSpan_s < t0 || _tSpan_s > t1) return false;
    // Judged with the entry in the legend: without it the strips are taller, never shorter.
    const double line = QFontMetricsF(font()).height();
    int rows = 1;
    layoutLegend(size.width(), true, &rows);
    return labelRowsRoom(panelRect(0, size, rows * line + 10).height(), line) == 0;
}

QVector<PlotLabel> FtPlotWidget::layoutLegend(int width, bool tSpanEntry, int* rows) const {
    const QFontMetricsF fm(font());
    const double line = fm.height();
    const double right = width - 10.0;
    QVector<PlotLabel> labels;
    double x = 10;
    int row = 0;
    // An entry (a line in its colour, then its text) goes on the next row when this one is full.
    const auto entry = [&](const QColor& color, const QString& text) {
        const double w = fm.horizontalAdvance(text);
        if (x > 10 && x + 20 + w > right) {
            x = 10;
            ++row;
        }
        labels.push_back({QRectF(x + 20, 5 + row * line, w, line), text, color});
        x += 20 + w + 14;
    };
    // The status, longest first: the first that fits after the entries (or on a row of its own),
    // else the shortest elided.
    QStringList status;
    if (_mode == Mode::Live) {
        status << (_paused ? tr("paused · %1 s buffered").arg(_buffer.lastTime_s() - _buffer.firstTime_s(), 0, 'f', 1)
                           : tr("live · %1 s window").arg(_window_s, 0, 'g', 3));
        // The units are on the axes too: they are left out when the entries and the status would not fit.
        const auto label = [&](int c, bool unit) {
            return unit ? tr("%1 [%2]").arg(channelLabelText(c), channelUnitText(c)) : channelLabelText(c);
        };
        double needed = 10 + fm.horizontalAdvance(status.front()) + 10;
        for (int c = 0; c < kChannelCount; ++c)
            if (_visible[static_cast<size_t>(c)]) needed += 20 + fm.horizontalAdvance(label(c, true)) + 14;
        const bool units = needed <= width;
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
        if (tSpanEntry) entry(kTSpanColor, tSpanText());
        status << tr("%1 · %n trial(s), aligned at phase start", nullptr, shown).arg(phaseLabelText(_overlayPhase))
               << tr("%1 · %n trial(s)", nullptr, shown).arg(phaseLabelText(_overlayPhase));
    }
    const auto fits = [&](const QString& text, double from) { return from + fm.horizontalAdvance(text) <= right; };
    QString text;
    for (const QString& s : status)
        if (fits(s, x)) {
            text = s;
            break;
        }
    if (text.isEmpty() && x > 10) { // a row of its own
        x = 10;
        ++row;
        for (const QString& s : status)
            if (fits(s, x)) {
                text = s;
                break;
            }
    }
    if (text.isEmpty()) text = fm.elidedText(status.back(), Qt::ElideRight, std::max(0.0, right - x));
    if (!text.isEmpty()) {
        const double w = fm.horizontalAdvance(text);
        labels.push_back({QRectF(std::max(x, right - w), 5 + row * line, w, line), text, QColor()});
    }
    if (rows) *rows = row + 1;
    return labels;
}

void FtPlotWidget::drawLegend(QPainter& painter, const QSize& size) const {
    const QFontMetricsF fm(painter.font());
    for (const PlotLabel& label : legendLabels(size)) {
        const QPointF baseline(label.rect.left(), label.rect.top() + fm.ascent());
        if (label.color.isValid()) {
            const double y = label.rect.center().y();
            painter.setPen(QPen(label.color, 2.5));
            painter.drawLine(QPointF(label.rect.left() - 20, y), QPointF(label.rect.left() - 4, y));
            painter.setPen(QColor(40, 40, 40));
        } else {
            painter.setPen(_paused && _mode == Mode::Live ? kTSpanColor : kPhaseColor);
        }
        painter.drawText(baseline, label.text);
    }
}

} // namespace snapid::widgets
