// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeCanvas.h"

#include "treeeditor/AccuracyScale.h"
#include "treeeditor/TreeDiff.h"

#include "common/ChannelText.h"
#include "common/StateColors.h"
#include "common/StateText.h"

#include "method/Channel.h"
#include "method/State.h"

#include <QFontInfo>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace snapid::widgets {

namespace {

constexpr double kBoxWidth = 164.0;
constexpr double kBoxHeight = 62.0;
constexpr double kLevelGap = 62.0;   // room for the path badge and the edge labels
constexpr double kSiblingGap = 14.0;
constexpr double kMargin = 16.0;
constexpr double kHeader = 26.0;     // the legend row
constexpr double kTitleHeight = 28.0; // the title row of the exported picture
constexpr double kMinScale = 0.3;   // the smallest zoom: an overview of a large tree
constexpr double kLegiblePx = 8.0;  // Fit shrinks the node text no smaller; it scrolls instead
const QColor kPathColor(0x1f, 0x4e, 0x9e);
const QColor kSelectionColor(0x3d, 0x8e, 0xe6, 120);
const QColor kWarnColor(0xc0, 0x1c, 0x1c);

QColor tint(const QColor& c, double towardsWhite) {
    return QColor::fromRgbF(static_cast<float>(c.redF() + (1 - c.redF()) * towardsWhite),
                            static_cast<float>(c.greenF() + (1 - c.greenF()) * towardsWhite),
                            static_cast<float>(c.blueF() + (1 - c.blueF()) * towardsWhite));
}


// A small padlock: the node's split survives retraining.
void drawPadlock(QPainter& p, const QPointF& topRight) {
    const QRectF body(topRight.x() - 11, topRight.y() + 7, 9, 7);
    p.save();
    p.setPen(QPen(QColor(0x33, 0x33, 0x33), 1.4));
    p.setBrush(Qt::NoBrush);
    p.drawArc(QRectF(body.left() + 1.5, body.top() - 5, 6, 9), 0, 180 * 16);
    p.setBrush(QColor(0x33, 0x33, 0x33));
    p.drawRect(body);
    p.restore();
}

} // namespace

TreeCanvas::TreeCanvas(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(false);
}

void TreeCanvas::setTree(const Tree& tree, const QString& title) {
    _tree.nodes.clear();
    _tree.nodes.reserve(tree.nodes.size());
    for (const auto& n : tree.nodes) {
        TreeNode light;
        light.id = n.id;
        light.parent = n.parent;
        light.states = n.states;
        light.trialIds = n.trialIds;
        light.component = n.component;
        light.positiveStates = n.positiveStates;
        light.negativeStates = n.negativeStates;
        light.positiveChild = n.positiveChild;
        light.negativeChild = n.negativeChild;
        light.looAccuracy = n.looAccuracy;
        light.locked = n.locked;
        _tree.nodes.push_back(std::move(light));
    }
    _title = title;
    _message.clear();
    if (_selected >= static_cast<int>(_tree.nodes.size())) _selected = -1;
    _relayout();
}

void TreeCanvas::clearTree(const QString& message) {
    _tree.nodes.clear();
    _message = message;
    _selected = -1;
    _visits.clear();
    _pathNodes.clear();
    _relayout();
}

void TreeCanvas::setFoldedNodes(const std::set<int>& ids) {
    _folded = ids;
    _relayout();
}

void TreeCanvas::setSelectedNode(int id) {
    _selected = id;
    update();
}

void TreeCanvas::setPath(const std::optional<PhasePath>& path, const IdentifySettings& settings) {
    _visits.clear();
    _pathNodes.clear();
    if (path && !_tree.nodes.empty()) {
        // The core's rule decides whether the path probes; the badges show where: the nodes under
        // the thresholds, or the last node when the leaf's probability is what falls short.
        const bool uncertain = path->uncertain(settings);
        const IdentifySettings effective = effectiveSettings(*path, settings);
        int at = 0;
        _pathNodes.insert(0);
        for (size_t i = 0; i < path->visits.size(); ++i) {
            const NodeVisit& v = path->visits[i];
            Visit visit;
            visit.score = v.score;
            visit.probability = v.probability;
            visit.positiveSide = v.positiveSide;
            visit.underThreshold = uncertain && (effective.probabilityThreshold ? i + 1 == path->visits.size()
                                                                                : v.underThresholds(effective));
            _visits[v.nodeId] = visit;
            at = v.nodeId;
            if (at < 0 || at >= static_cast<int>(_tree.nodes.size()) || _tree.node(at).isLeaf()) break;
            at = v.positiveSide ? _tree.node(at).positiveChild : _tree.node(at).negativeChild;
            _pathNodes.insert(at);
        }
    }
    update();
}

void TreeCanvas::setFitToView(bool fit) {
    _fit = fit;
    _updateMinimumSize();
    update();
}

void TreeCanvas::zoomBy(double factor) {
    _zoom = std::clamp((_fit ? scale() : _zoom) * factor, kMinScale, 3.0);
    _fit = false;
    _updateMinimumSize();
    update();
}

double TreeCanvas::scale() const {
    if (!_fit) return _zoom;
    const QSize c = contentSize();
    const double s = std::min({1.0, width() / double(c.width()), height() / double(c.height())});
    return std::max(legibleScale(), s);
}

double TreeCanvas::legibleScale() const {
    return std::min(1.0, kLegiblePx / std::max(1, QFontInfo(font()).pixelSize()));
}

QTransform TreeCanvas::_toWidget() const {
    const double s = scale();
    const double dx = std::max(0.0, (width() - contentSize().width() * s) / 2);
    return QTransform::fromTranslate(dx, 0).scale(s, s);
}

QRectF TreeCanvas::_boxOf(const TreeLayoutNode& n) const {
    const double contentWidth = contentSize().width();
    const double left = kMargin + std::max(0.0, (contentWidth - 2 * kMargin - _layout.width) / 2);
    return QRectF(left + n.x - kBoxWidth / 2, kMargin + kHeader + n.depth * (kBoxHeight + kLevelGap),
                  kBoxWidth, kBoxHeight);
}

QRect TreeCanvas::nodeRect(int id) const {
    const TreeLayoutNode* n = _layout.find(id);
    if (!n) return {};
    return _toWidget().mapRect(_boxOf(*n)).toAlignedRect();
}

int TreeCanvas::nodeAt(const QPoint& point) const {
    const QPointF at = _toWidget().inverted().map(QPointF(point));
    for (const auto& n : _layout.nodes)
        if (_boxOf(n).contains(at)) return n.id;
    return -1;
}

bool TreeCanvas::isOnPath(int id) const { return _pathNodes.count(id) != 0; }

bool TreeCanvas::isUnderThreshold(int id) const {
    const auto it = _visits.find(id);
    return it != _visits.end() && it->second.underThreshold;
}

QString TreeCanvas::pathBadge(int id) const {
    const auto it = _visits.find(id);
    return it == _visits.end() ? QString() : _badgeText(it->second);
}

QString TreeCanvas::_badgeText(const Visit& v) const {
    return tr("s %1%2 \u00b7 p %3")
        .arg(v.score > 0 ? QStringLiteral("+") : QStringLiteral("\u2212"))
        .arg(std::abs(v.score), 0, 'f', 2)
        .arg(v.probability, 0, 'f', 2);
}

QSize TreeCanvas::contentSize() const {
    const double treeWidth = _layout.width + 2 * kMargin;
    const double depth = std::max(1, _layout.depthCount);
    const double height = 2 * kMargin + kHeader + depth * kBoxHeight + (depth - 1) * kLevelGap + 40;
    return QSize(static_cast<int>(std::ceil(std::max(treeWidth, 620.0))), static_cast<int>(std::ceil(height)));
}

QSize TreeCanvas::sizeHint() const {
    const QSize c = contentSize();
    return QSize(std::min(c.width(), 1200), std::min(c.height(), 800));
}

QSize TreeCanvas::minimumSizeHint() const { return QSize(240, 160); }

void TreeCanvas::_relayout() {
    _layout = layoutTree(_tree, _folded, kBoxWidth, kSiblingGap);
    _updateMinimumSize();
    updateGeometry();
    update();
}

void TreeCanvas::_updateMinimumSize() {
    // At Fit the drawing is never smaller than legible: a larger tree makes the scroll area scroll.
    if (_fit && _tree.nodes.empty()) return setMinimumSize(minimumSizeHint()); // the message wraps
    const QSize c = contentSize();
    const double s = _fit ? legibleScale() : _zoom;
    setMinimumSize(QSize(static_cast<int>(std::ceil(c.width() * s)), static_cast<int>(std::ceil(c.height() * s)))
                       .expandedTo(_fit ? minimumSizeHint() : QSize()));
}

void TreeCanvas::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    update();
}

void TreeCanvas::changeEvent(QEvent* event) {
    if (event->type() == QEvent::FontChange) _updateMinimumSize();
    QWidget::changeEvent(event);
}

void TreeCanvas::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.setTransform(_toWidget());
    paintContent(p);
}

QSize TreeCanvas::pictureSize() const {
    const QSize content = contentSize();
    QFont titleFont = font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(font().pointSizeF() * 1.1);
    const int titleWidth = QFontMetrics(titleFont).horizontalAdvance(_title) + static_cast<int>(2 * kMargin);
    return QSize(std::max(content.width(), titleWidth), content.height() + static_cast<int>(kTitleHeight));
}

void TreeCanvas::paintPicture(QPainter& p) const {
    const QSize size = pictureSize();
    p.save();
    p.fillRect(QRectF(0, 0, size.width(), size.height()), Qt::white);
    QFont titleFont = font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(font().pointSizeF() * 1.1);
    p.setFont(titleFont);
    p.setPen(Qt::black);
    p.drawText(QRectF(kMargin, kMargin, size.width() - 2 * kMargin, kTitleHeight - 4), Qt::AlignLeft | Qt::AlignVCenter,
               _title);
    p.translate(0, kTitleHeight);
    paintContent(p);
    p.restore();
}

void TreeCanvas::paintContent(QPainter& p) const {
    const QSize size = contentSize();
    p.save();
    p.fillRect(QRectF(0, 0, size.width(), size.height()), Qt::white);
    p.setPen(Qt::black);
    if (_tree.nodes.empty()) {
        QFont messageFont = font();
        messageFont.setBold(true);
        messageFont.setPointSizeF(font().pointSizeF() * 1.1);
        p.setFont(messageFont);
        p.drawText(QRectF(0, 0, size.width(), size.height()), Qt::AlignCenter | Qt::TextWordWrap,
                   _message.isEmpty() ? tr("No tree") : _message);
        p.restore();
        return;
    }
    p.setFont(font());
    _drawLegend(p, size.width());

    // Edges first, so that boxes and badges cover their ends.
    for (const auto& ln : _layout.nodes) {
        const TreeNode& n = _tree.node(ln.id);
        if (n.isLeaf() || ln.folded) continue;
        const QRectF from = _boxOf(ln);
        for (int side = 0; side < 2; ++side) {
            const int child = side == 0 ? n.positiveChild : n.negativeChild;
            const TreeLayoutNode* cl = _layout.find(child);
            if (!cl) continue;
            const QRectF to = _boxOf(*cl);
            const QPointF a(from.center().x(), from.bottom());
            const QPointF b(to.center().x(), to.top());
            const bool onPath = isOnPath(ln.id) && isOnPath(child);
            p.setPen(onPath ? QPen(kPathColor, 3.5) : QPen(QColor(0x88, 0x88, 0x88), 1.3));
            p.drawLine(a, b);
            const QPointF label = a + (b - a) * 0.74 + QPointF(side == 0 ? -12 : 6, 0);
            p.setPen(QColor(0x55, 0x55, 0x55));
            p.drawText(QRectF(label.x() - 2, label.y() - 9, 12, 16), Qt::AlignCenter,
                       side == 0 ? QStringLiteral("+") : QStringLiteral("\u2212"));
        }
    }
    for (const auto& ln : _layout.nodes) _drawNode(p, _tree.node(ln.id), ln);
    for (const auto& ln : _layout.nodes) {
        const auto it = _visits.find(ln.id);
        if (it != _visits.end()) _drawBadge(p, _boxOf(ln), it->second);
    }
    p.restore();
}

void TreeCanvas::_drawLegend(QPainter& p, double width) const {
    const QFontMetricsF fm(p.font());
    double x = kMargin;
    const double y = kMargin;
    p.setPen(QColor(0x44, 0x44, 0x44));
    const QString head = tr("LOO eq. (1):");
    p.drawText(QPointF(x, y + 11), head);
    x += fm.horizontalAdvance(head) + 8;
    for (const auto& band : accuracyBands()) {
        p.setPen(band.color.darker(130));
        p.setBrush(tint(band.color, 0.35));
        p.drawRect(QRectF(x, y + 1, 14, 12));
        x += 18;
        p.setPen(QColor(0x44, 0x44, 0x44));
        p.drawText(QPointF(x, y + 11), band.label);
        x += fm.horizontalAdvance(band.label) + 12;
    }
    if (!_pathNodes.empty() && x + 120 < width) {
        p.setPen(QPen(kPathColor, 3.5));
        p.drawLine(QPointF(x, y + 7), QPointF(x + 18, y + 7));
        p.setPen(QColor(0x44, 0x44, 0x44));
        p.drawText(QPointF(x + 24, y + 11), tr("trial path"));
    }
    p.setBrush(Qt::NoBrush);
}

void TreeCanvas::_drawNode(QPainter& p, const TreeNode& n, const TreeLayoutNode& ln) const {
    const QRectF box = _boxOf(ln);
    const bool leaf = n.isLeaf();
    const QColor base = leaf ? stateColor(n.leafState()) : accuracyColor(n.looAccuracy);
    if (ln.id == _selected) {
        p.setPen(Qt::NoPen);
        p.setBrush(kSelectionColor);
        p.drawRoundedRect(box.adjusted(-6, -6, 6, 6), 9, 9);
    }
    if (ln.folded) {
        // A stack of boxes: the subtree is hidden under this node.
        p.setPen(QPen(base.darker(140), 1));
        p.setBrush(tint(base, 0.8));
        p.drawRoundedRect(box.translated(8, 8), 6, 6);
        p.drawRoundedRect(box.translated(4, 4), 6, 6);
    }
    const bool onPath = isOnPath(ln.id);
    p.setPen(onPath ? QPen(kPathColor, 3.2) : QPen(base.darker(ln.id == _selected ? 200 : 140), ln.id == _selected ? 2.2 : 1.2));
    p.setBrush(tint(base, leaf ? 0.72 : 0.55));
    p.drawRoundedRect(box, 6, 6);

    const QRectF inner = box.adjusted(7, 4, -7, -4);
    const double line = inner.height() / 3;
    QFont bold = p.font();
    bold.setBold(true);
    const QFont normal = p.font();
    const QFontMetricsF fm(normal);
    p.setPen(Qt::black);
    p.setFont(bold);
    if (leaf) {
        p.drawText(QRectF(inner.left(), inner.top(), inner.width(), line), Qt::AlignLeft | Qt::AlignVCenter,
                   QStringLiteral("#%1").arg(n.id));
        p.setFont(normal);
        p.drawText(QRectF(inner.left(), inner.top(), inner.width(), line), Qt::AlignRight | Qt::AlignVCenter,
                   tr("n %1").arg(n.sampleCount()));
        p.setFont(bold);
        const QString label = stateLabelText(n.leafState());
        p.drawText(QRectF(inner.left(), inner.top() + line, inner.width(), 2 * line), Qt::AlignCenter,
                   QFontMetricsF(bold).elidedText(label, Qt::ElideRight, inner.width()));
    } else {
        p.drawText(QRectF(inner.left(), inner.top(), inner.width(), line), Qt::AlignLeft | Qt::AlignVCenter,
                   QStringLiteral("#%1  %2").arg(n.id).arg(channelLabelText(n.component)));
        if (n.locked) drawPadlock(p, QPointF(inner.right() + 2, inner.top() - 2));
        p.setFont(normal);
        const QString sets = stateSetText(n.positiveStates) + QStringLiteral(" | ") + stateSetText(n.negativeStates);
        p.drawText(QRectF(inner.left(), inner.top() + line, inner.width(), line), Qt::AlignCenter,
                   fm.elidedText(sets, Qt::ElideMiddle, inner.width()));
        p.drawText(QRectF(inner.left(), inner.top() + 2 * line, inner.width(), line), Qt::AlignCenter,
                   tr("eq.(1) %1 %  \u00b7  n %2").arg(100.0 * n.looAccuracy, 0, 'f', 1).arg(n.sampleCount()));
    }
    p.setFont(normal);
    if (ln.folded) {
        p.setPen(QColor(0x55, 0x55, 0x55));
        p.drawText(QRectF(box.left(), box.bottom() + 10, box.width(), 16), Qt::AlignCenter,
                   tr("\u25b8 %n hidden node(s)", nullptr, ln.hiddenCount));
    }
}

void TreeCanvas::_drawBadge(QPainter& p, const QRectF& box, const Visit& v) const {
    const QString first = _badgeText(v);
    const QString second = tr("under threshold: probe");
    const QFontMetricsF fm(p.font());
    const double w = std::max(fm.horizontalAdvance(first), v.underThreshold ? fm.horizontalAdvance(second) : 0.0) + 12;
    const double h = v.underThreshold ? 2 * fm.height() + 6 : fm.height() + 4;
    const QRectF badge(box.center().x() - w / 2, box.bottom() + 5, w, h);
    p.setPen(QPen(v.underThreshold ? kWarnColor : kPathColor, 1.2));
    p.setBrush(v.underThreshold ? QColor(0xff, 0xf0, 0xf0) : QColor(0xee, 0xf3, 0xfc));
    p.drawRoundedRect(badge, 4, 4);
    p.setPen(kPathColor.darker(130));
    p.drawText(QRectF(badge.left(), badge.top() + 2, badge.width(), fm.height()), Qt::AlignCenter, first);
    if (v.underThreshold) {
        p.setPen(kWarnColor);
        p.drawText(QRectF(badge.left(), badge.top() + 2 + fm.height(), badge.width(), fm.height()),
                   Qt::AlignCenter, second);
    }
}

void TreeCanvas::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
    const int id = nodeAt(event->position().toPoint());
    if (id >= 0) {
        emit nodeClicked(id);
        return;
    }
    _panFrom = event->globalPosition().toPoint(); // screen coordinates: the canvas moves as it scrolls
    setCursor(Qt::ClosedHandCursor);
}

void TreeCanvas::mouseMoveEvent(QMouseEvent* event) {
    if (!_panFrom) return QWidget::mouseMoveEvent(event);
    const QPoint at = event->globalPosition().toPoint();
    const QPoint delta = *_panFrom - at;
    _panFrom = at;
    emit panRequested(delta);
}

void TreeCanvas::mouseReleaseEvent(QMouseEvent* event) {
    if (!_panFrom) return QWidget::mouseReleaseEvent(event);
    _panFrom.reset();
    unsetCursor();
}

void TreeCanvas::wheelEvent(QWheelEvent* event) {
    if (!(event->modifiers() & Qt::ControlModifier)) return event->ignore();
    zoomBy(event->angleDelta().y() > 0 ? 1.15 : 1 / 1.15);
    event->accept();
}

void TreeCanvas::keyPressEvent(QKeyEvent* event) {
    if (_selected < 0 || _selected >= static_cast<int>(_tree.nodes.size())) return QWidget::keyPressEvent(event);
    const TreeNode& n = _tree.node(_selected);
    const bool open = !n.isLeaf() && !_folded.count(n.id);
    int next = -1;
    switch (event->key()) {
    case Qt::Key_Up: next = n.parent; break;
    case Qt::Key_Left: case Qt::Key_Down: next = open ? n.positiveChild : -1; break;
    case Qt::Key_Right: next = open ? n.negativeChild : -1; break;
    default: return QWidget::keyPressEvent(event);
    }
    if (next >= 0) emit nodeRequested(next);
    event->accept();
}

} // namespace snapid::widgets
