// SPDX-License-Identifier: Apache-2.0
// The score scatter's drawing: title, panels with decision regions, points and the current trial, legend.
#include "scorescatter/ScoreScatterWidget.h"

#include "common/ChannelText.h"
#include "common/StateColors.h"
#include "common/StateText.h"
#include "common/TrialSelection.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>

namespace snapid::widgets {

// --- painting ------------------------------------------------------------------------------

void ScoreScatterWidget::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    render(painter, size());
}

void ScoreScatterWidget::render(QPainter& painter, const QSize& size) const {
    painter.save();
    painter.setFont(font());
    painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(QColor(30, 30, 30));
    painter.drawText(QRectF(10, 5, size.width() - 20, titleHeight(size)), Qt::AlignLeft | Qt::AlignTop, shownTitle(size));
    const TreeNode* node = currentNode();
    if (node && !node->isLeaf()) {
        const int n = static_cast<int>(shownComponents().size());
        for (int i = 0; i < n; ++i) drawPanel(painter, i, size);
        if (const QRectF legend = legendRect(size); !legend.isEmpty()) drawLegend(painter, legend);
    }
    QString message;
    if (!_model) message = tr("Train or open a model to see its node scores");
    else if (!_given) message = tr("The training dataset is needed to show its scores");
    else if (node && node->isLeaf()) message = tr("Select an internal node in the tree editor");
    else if (!_error.isEmpty()) message = tr("Cannot compute the scatter: %1").arg(_error);
    if (isComputing()) {
        painter.fillRect(QRect(QPoint(0, 0), size), QColor(255, 255, 255, 150));
        message = tr("Computing…");
    }
    if (!message.isEmpty()) {
        painter.setPen(QColor(80, 80, 80));
        painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter | Qt::TextWordWrap, message);
    }
    painter.restore();
}

void ScoreScatterWidget::drawPanel(QPainter& painter, int index, const QSize& size) const {
    const int component = shownComponents()[index];
    const ComponentScatter* s = scatter(component);
    const PlotMapping m = panelMapping(index, size);
    const bool regions = s && _showRegions && s->isSplitComponent;
    if (regions) drawRegionImage(painter, m, component, *s);
    AxisStyle style;
    style.xLabel = axisLabel(component, 0);
    style.yLabel = axisLabel(component, 1);
    style.grid = !regions;
    style.xTicks = panelTicks(index, Qt::Horizontal, size);
    style.yTicks = panelTicks(index, Qt::Vertical, size);
    drawAxes(painter, m, style);
    if (_smallMultiples) drawPanelTitle(painter, m, component, s);
    if (!s) return;
    painter.save();
    painter.setClipRect(m.pixels());
    if (regions) drawBoundaries(painter, m, *s);
    drawPoints(painter, m, *s);
    drawCurrentPoint(painter, m, component);
    painter.restore();
}

void ScoreScatterWidget::drawRegionImage(QPainter& painter, const PlotMapping& m, int component,
                                         const ComponentScatter& s) const {
    const auto image = _regionImages.find(component);
    if (image == _regionImages.end() || image->second.isNull()) return;
    // Grid values sit at cell centres: the image spans half a cell beyond the range.
    const double hx = (s.x1 - s.x0) / std::max(1, image->second.width() - 1) / 2;
    const double hy = (s.y1 - s.y0) / std::max(1, image->second.height() - 1) / 2;
    const QRectF target(m.toPixel(s.x0 - hx, s.y1 + hy), m.toPixel(s.x1 + hx, s.y0 - hy));
    painter.save();
    painter.setClipRect(m.pixels());
    painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
    painter.drawImage(target, image->second);
    painter.restore();
}

void ScoreScatterWidget::drawPanelTitle(QPainter& painter, const PlotMapping& m, int component,
                                        const ComponentScatter* s) const {
    const bool split = s && s->isSplitComponent;
    const QString title = split ? tr("%1 (split)").arg(channelLabelText(component)) : channelLabelText(component);
    painter.save();
    painter.setPen(QColor(30, 30, 30));
    QFont bold = painter.font();
    bold.setBold(split);
    painter.setFont(bold);
    painter.drawText(QPointF(m.pixels().left(), m.pixels().top() - 4), title);
    painter.restore();
}

void ScoreScatterWidget::drawBoundaries(QPainter& painter, const PlotMapping& m, const ComponentScatter& s) const {
    QVector<QLineF> lines;
    const auto mapped = [&m](const QLineF& l) { return QLineF(m.toPixel(l.x1(), l.y1()), m.toPixel(l.x2(), l.y2())); };
    for (const QLineF& l : s.margins) lines << mapped(l);
    painter.setPen(QPen(QColor(70, 70, 70), 1.0, Qt::DashLine));
    painter.drawLines(lines);
    lines.clear();
    for (const QLineF& l : s.boundary) lines << mapped(l);
    painter.setPen(QPen(QColor(25, 25, 25), 1.8));
    painter.drawLines(lines);
}

void ScoreScatterWidget::drawPoints(QPainter& painter, const PlotMapping& m, const ComponentScatter& s) const {
    const double r = _smallMultiples ? kPointRadius_px - 0.5 : kPointRadius_px;
    for (int i = 0; i < s.pointCount(); ++i) {
        const QPointF p = m.toPixel(s.pc1(i), s.pc2(i));
        const QString& id = s.trialIds[i];
        const QColor color = stateColor(s.states[static_cast<size_t>(i)]);
        if (_excluded.contains(id)) {
            QColor dim = color;
            dim.setAlpha(150);
            painter.setPen(QPen(dim, 1.4));
            painter.setBrush(Qt::NoBrush);
        } else {
            painter.setPen(QPen(color.darker(160), 0.8));
            painter.setBrush(color);
        }
        painter.drawEllipse(p, r, r);
        painter.setBrush(Qt::NoBrush);
        if (s.isSupportVector[static_cast<size_t>(i)]) {
            painter.setPen(QPen(QColor(20, 20, 20), 1.0));
            painter.drawEllipse(p, r + 2.5, r + 2.5);
        }
        if (_selection && _selection->isSelected(id)) {
            painter.setPen(QPen(QColor(220, 20, 60), 2.0));
            painter.drawEllipse(p, r + 5, r + 5);
        }
    }
}

void ScoreScatterWidget::drawCurrentPoint(QPainter& painter, const PlotMapping& m, int component) const {
    const auto current = _currentPoints.find(component);
    if (current == _currentPoints.end() || current->second.scores.size() < 1) return;
    const QFontMetricsF fm(painter.font());
    const double r = _smallMultiples ? kPointRadius_px - 0.5 : kPointRadius_px;
    const CurrentPoint& cp = current->second;
    const QPointF p = m.toPixel(cp.scores[0], cp.scores.size() > 1 ? cp.scores[1] : 0.0);
    const std::optional<int> state = _currentTrial ? _currentTrial->state : std::nullopt;
    QPolygonF diamond;
    const double d = r + 4;
    diamond << p + QPointF(0, -d) << p + QPointF(d, 0) << p + QPointF(0, d) << p + QPointF(-d, 0);
    painter.setPen(QPen(Qt::black, 2.0));
    painter.setBrush(stateColor(state));
    painter.drawPolygon(diamond);
    painter.setBrush(Qt::NoBrush);
    // Small panels show the id (and P on the split one); the single view the whole reading.
    QString text = cp.trialId;
    if (!_smallMultiples) {
        text += tr(": (%1, %2)").arg(cp.scores[0], 0, 'g', 3).arg(cp.scores.size() > 1 ? cp.scores[1] : 0.0, 0, 'g', 3);
        if (cp.decisionValue) text += tr(" · f = %1").arg(*cp.decisionValue, 0, 'f', 2);
    }
    if (cp.probability) text += tr(" · P = %1").arg(*cp.probability, 0, 'f', 2);
    const QRectF box = fm.boundingRect(text).adjusted(-3, -1, 3, 1);
    QPointF at = p + QPointF(d + 4, -d - 2);
    if (at.x() + box.width() > m.pixels().right()) at.setX(p.x() - d - 4 - box.width());
    at.setX(std::clamp(at.x(), m.pixels().left() + 3, std::max(m.pixels().left() + 3, m.pixels().right() - box.width())));
    if (at.y() - fm.ascent() < m.pixels().top()) at.setY(p.y() + d + fm.ascent() + 2);
    painter.fillRect(box.translated(at), QColor(255, 255, 255, 215));
    painter.setPen(Qt::black);
    painter.drawText(at, text);
}

void ScoreScatterWidget::drawLegend(QPainter& painter, const QRectF& rect) const {
    const TreeNode* node = currentNode();
    if (!node) return;
    const QFontMetricsF fm(painter.font());
    const double line = fm.height() + 4;
    double y = rect.top() + 14;
    const double x = rect.left() + 10;
    painter.save();
    const auto text = [&](const QString& t) {
        painter.setPen(QColor(40, 40, 40));
        painter.drawText(QPointF(x + 18, y + fm.ascent() / 2 - 1), fm.elidedText(t, Qt::ElideRight, rect.width() - 30));
        y += line;
    };
    const bool compact = rect.width() < kLegendWidth_px;
    for (int state : node->states) {
        const QColor c = stateColor(state);
        painter.setPen(QPen(c.darker(160), 0.8));
        painter.setBrush(c);
        painter.drawEllipse(QPointF(x + 6, y), kPointRadius_px, kPointRadius_px);
        text(compact ? QString::number(state) : stateLabelText(state));
    }
    y += line / 2;
    const auto swatch = [&](const QColor& c, const QString& t) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(int(255 + 0.5 * (c.red() - 255)), int(255 + 0.5 * (c.green() - 255)), int(255 + 0.5 * (c.blue() - 255))));
        painter.drawRect(QRectF(x, y - 6, 12, 12));
        text(t);
    };
    const auto side = [&](const std::vector<int>& states) {
        return compact ? stateSetLabel(states, true) : tr("side %1").arg(stateSetLabel(states));
    };
    swatch(positiveSideColor(), side(node->positiveStates));
    swatch(negativeSideColor(), side(node->negativeStates));
    // The boundary where the model's walk changes sides at this node (ComponentScatter::boundary).
    const ComponentScatter* split = scatter(node->component);
    const bool byProbability = split && split->walkedByProbability;
    painter.setPen(QPen(QColor(25, 25, 25), 1.8));
    painter.drawLine(QPointF(x, y), QPointF(x + 12, y));
    if (byProbability) text(compact ? QStringLiteral("P = 0.5") : tr("boundary P = 0.5"));
    else text(compact ? QStringLiteral("f = 0") : tr("boundary f = 0"));
    painter.setPen(QPen(QColor(70, 70, 70), 1.0, Qt::DashLine));
    painter.drawLine(QPointF(x, y), QPointF(x + 12, y));
    text(compact ? QStringLiteral("f = \u00b11") : tr("margins f = ±1"));
    if (compact) { // the point symbols need their words: the full legend (a wider dock) has them
        painter.restore();
        return;
    }
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(20, 20, 20), 1.0));
    painter.drawEllipse(QPointF(x + 6, y), kPointRadius_px + 2.5, kPointRadius_px + 2.5);
    text(tr("support vector"));
    painter.setPen(QPen(QColor(120, 120, 120), 1.4));
    painter.drawEllipse(QPointF(x + 6, y), kPointRadius_px, kPointRadius_px);
    text(tr("excluded"));
    painter.setPen(QPen(QColor(220, 20, 60), 2.0));
    painter.drawEllipse(QPointF(x + 6, y), kPointRadius_px + 3, kPointRadius_px + 3);
    text(tr("selected"));
    QPolygonF diamond;
    diamond << QPointF(x + 6, y - 6) << QPointF(x + 12, y) << QPointF(x + 6, y + 6) << QPointF(x, y);
    painter.setPen(QPen(Qt::black, 1.5));
    painter.drawPolygon(diamond);
    text(tr("current trial"));
    if (!_currentError.isEmpty()) {
        y += line / 2;
        painter.setPen(QColor(190, 50, 50));
        painter.drawText(QRectF(x, y, rect.width() - 20, 4 * line), Qt::TextWordWrap, _currentError);
    }
    painter.restore();
}

} // namespace snapid::widgets
