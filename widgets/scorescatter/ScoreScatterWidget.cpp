// SPDX-License-Identifier: Apache-2.0
#include "scorescatter/ScoreScatterWidget.h"

#include "common/StateColors.h"
#include "common/TrialSelection.h"
#include "common/ViewExport.h"
#include "common/PhaseText.h"
#include "common/StateText.h"

#include "method/Channel.h"
#include "method/Error.h"
#include "method/Profile.h"
#include "method/State.h"
#include "method/Trainer.h"

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QRubberBand>
#include <QSettings>
#include <QToolTip>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace snapid::widgets {

namespace {

const char* const kSettingsGroup = "views/scorescatter";
constexpr double kPointRadius_px = 4.0;
constexpr double kHitRadius_px = 7.0;
constexpr double kLegendWidth_px = 190.0;

QString channelLabel(int channel) {
    const ChannelInfo& info = channelInfo(std::clamp(channel, 0, 5));
    return QString::fromUtf8(info.label.data(), static_cast<int>(info.label.size()));
}

QString stateSet(const std::vector<int>& states) {
    QStringList parts;
    for (int s : states) parts << QString::number(s);
    return QStringLiteral("{%1}").arg(parts.join(QStringLiteral(", ")));
}

} // namespace

ScoreScatterWidget::ScoreScatterWidget(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setFocusPolicy(Qt::StrongFocus);
    connect(&_watcher, &QFutureWatcher<Computed>::finished, this, &ScoreScatterWidget::onComputed);
    loadSettings();
    retranslateUi();
}

ScoreScatterWidget::~ScoreScatterWidget() {
    // The worker holds its own copies (shared pointers); waiting keeps the watcher's result valid.
    _watcher.waitForFinished();
}

// --- inputs --------------------------------------------------------------------------------

void ScoreScatterWidget::setModel(const Model* model, const Dataset* training) {
    _model = model ? std::make_shared<const Model>(*model) : nullptr;
    _training = training && model ? std::make_shared<const Dataset>(*training) : nullptr;
    _trialInfo.clear();
    if (_training)
        for (const Trial& t : _training->trials) _trialInfo.insert(QString::fromStdString(t.id), {t.offset, t.state});
    _dataByPhase.clear();
    _scatters.clear();
    _regionImages.clear();
    _currentPoints.clear();
    _error.clear();
    ++_generation;
    const PhaseModel* pm = _model ? _model->phase(_phase) : nullptr;
    if (!pm || _nodeId < 0 || _nodeId >= static_cast<int>(pm->tree.nodes.size())) _nodeId = 0;
    scheduleCompute();
}

void ScoreScatterWidget::setNode(Phase phase, int nodeId) {
    if (phase == _phase && nodeId == _nodeId && !_scatters.empty()) return;
    _phase = phase;
    _nodeId = nodeId;
    _component = -1; // a newly selected node opens on its own split component
    _scatters.clear();
    _regionImages.clear();
    _currentPoints.clear();
    _error.clear();
    scheduleCompute();
}

void ScoreScatterWidget::setComponent(int component) {
    if (component < -1 || component > 5 || component == _component) return;
    _component = component;
    emit componentChanged(component);
    scheduleCompute();
}

void ScoreScatterWidget::setSmallMultiples(bool on) {
    if (on == _smallMultiples) return;
    _smallMultiples = on;
    saveSettings();
    scheduleCompute();
}

void ScoreScatterWidget::setShowRegions(bool on) {
    _showRegions = on;
    saveSettings();
    update();
}

void ScoreScatterWidget::setSelection(TrialSelection* selection) {
    if (_selection) disconnect(_selection, nullptr, this, nullptr);
    _selection = selection;
    if (!_selection) return;
    connect(_selection, &TrialSelection::selectionChanged, this, qOverload<>(&QWidget::update));
    connect(_selection, &TrialSelection::currentChanged, this, qOverload<const QString&>(&ScoreScatterWidget::setCurrentTrial));
    setCurrentTrial(_selection->current());
}

void ScoreScatterWidget::setExcludedTrials(const QSet<QString>& trialIds) {
    _excluded = trialIds;
    update();
}

void ScoreScatterWidget::setCurrentTrial(const Trial& trial) {
    _currentTrial = trial;
    rescoreCurrent();
    update();
}

void ScoreScatterWidget::setCurrentTrial(const QString& trialId) {
    const Trial* t = _training && !trialId.isEmpty() ? _training->findTrial(trialId.toStdString()) : nullptr;
    if (t)
        setCurrentTrial(*t);
    else
        clearCurrentTrial();
}

void ScoreScatterWidget::clearCurrentTrial() {
    _currentTrial.reset();
    _currentPoints.clear();
    _currentError.clear();
    update();
}

// --- computation ---------------------------------------------------------------------------

const TreeNode* ScoreScatterWidget::currentNode() const {
    const PhaseModel* pm = _model ? _model->phase(_phase) : nullptr;
    if (!pm || _nodeId < 0 || _nodeId >= static_cast<int>(pm->tree.nodes.size())) return nullptr;
    return &pm->tree.node(_nodeId);
}

QVector<int> ScoreScatterWidget::shownComponents() const {
    if (_smallMultiples) return {0, 1, 2, 3, 4, 5};
    const TreeNode* node = currentNode();
    const int c = _component >= 0 ? _component : (node && node->component >= 0 ? node->component : 0);
    return {c};
}

const ComponentScatter* ScoreScatterWidget::scatter(int component) const {
    const auto it = _scatters.find(component);
    return it == _scatters.end() ? nullptr : it->second.get();
}

void ScoreScatterWidget::scheduleCompute() {
    update();
    const TreeNode* node = currentNode();
    bool missing = false;
    if (node && !node->isLeaf() && _training)
        for (int c : shownComponents()) missing = missing || !_scatters.count(c);
    if (!missing) {
        // Nothing to compute: announce it after the caller returns, as a computation would.
        QMetaObject::invokeMethod(this, [this] { if (!isComputing()) emit scatterReady(); }, Qt::QueuedConnection);
        return;
    }
    if (_computing) {
        _pendingCompute = true; // restarted when the running one finishes
        return;
    }
    startCompute();
}

void ScoreScatterWidget::startCompute() {
    _pendingCompute = false;
    const TreeNode* node = currentNode();
    if (!node || node->isLeaf() || !_training) return;
    std::vector<int> components;
    for (int c : shownComponents())
        if (!_scatters.count(c)) components.push_back(c);
    if (components.empty()) return;
    const auto dataIt = _dataByPhase.find(_phase);
    std::shared_ptr<const PhaseTrainingData> data = dataIt == _dataByPhase.end() ? nullptr : dataIt->second;
    const std::shared_ptr<const Model> model = _model;
    const std::shared_ptr<const Dataset> training = _training;
    const Phase phase = _phase;
    const int nodeId = _nodeId;
    const int generation = _generation;
    _computing = true;
    _watcher.setFuture(QtConcurrent::run([=]() mutable {
        Computed out;
        out.generation = generation;
        out.phase = phase;
        out.nodeId = nodeId;
        try {
            const PhaseModel& pm = *model->phase(phase);
            if (!data) data = std::make_shared<const PhaseTrainingData>(
                           phaseTrainingData(*training, phase, pm.tSpanSeconds, pm.rateHz));
            out.data = data;
            for (int c : components)
                out.scatters[c] = std::make_shared<const ComponentScatter>(
                    computeComponentScatter(pm, pm.tree.node(nodeId), *data, c, model->settings));
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
    update();
}

void ScoreScatterWidget::onComputed() {
    const Computed result = _watcher.result();
    _computing = false;
    if (result.generation == _generation) {
        if (result.data) _dataByPhase[result.phase] = result.data;
        if (result.phase == _phase && result.nodeId == _nodeId) {
            for (const auto& [c, s] : result.scatters) {
                _scatters[c] = s;
                _regionImages[c] = regionImage(*s);
            }
            _error = result.error;
            rescoreCurrent();
        }
    }
    // The node or component may have changed meanwhile: compute what the view still lacks.
    bool missing = false;
    const TreeNode* node = currentNode();
    if (node && !node->isLeaf() && _training && _error.isEmpty())
        for (int c : shownComponents()) missing = missing || !_scatters.count(c);
    _pendingCompute = false;
    if (missing) {
        startCompute();
        return;
    }
    update();
    emit scatterReady();
}

void ScoreScatterWidget::rescoreCurrent() {
    _currentPoints.clear();
    _currentError.clear();
    if (!_currentTrial || !_model) return;
    const PhaseModel* pm = _model->phase(_phase);
    if (!pm) return;
    if (!_currentTrial->hasPhase(_phase)) {
        _currentError = tr("trial %1 has no %2 phase").arg(QString::fromStdString(_currentTrial->id), phaseLabelText(_phase));
        return;
    }
    try {
        const Eigen::MatrixXd grid = resampleProfile(_currentTrial->phase(_phase), pm->tSpanSeconds, pm->rateHz,
                                                     "trial " + _currentTrial->id + ", phase " + std::string(phaseKey(_phase)));
        for (const auto& [c, s] : _scatters) {
            if (s->fpca.gridSize() != grid.rows()) continue;
            CurrentPoint p;
            p.trialId = QString::fromStdString(_currentTrial->id);
            p.scores = s->fpca.scores(grid.col(c));
            if (s->classifier && s->classifier->featureCount() == p.scores.size()) {
                p.decisionValue = s->classifier->decisionValue(p.scores);
                p.probability = s->classifier->probability(p.scores);
            }
            _currentPoints[c] = p;
        }
    } catch (const std::exception& e) {
        _currentError = QString::fromStdString(e.what());
    }
}

std::optional<ScoreScatterWidget::CurrentPoint> ScoreScatterWidget::currentPoint(int component) const {
    const auto it = _currentPoints.find(component);
    if (it == _currentPoints.end()) return std::nullopt;
    return it->second;
}

QImage ScoreScatterWidget::regionImage(const ComponentScatter& s) const {
    if (!s.classifier || s.decisionGrid.size() == 0) return {};
    const int ny = static_cast<int>(s.decisionGrid.rows()), nx = static_cast<int>(s.decisionGrid.cols());
    QImage image(nx, ny, QImage::Format_RGB32);
    const QColor pos = positiveSideColor(), neg = negativeSideColor();
    for (int r = 0; r < ny; ++r) {
        QRgb* line = reinterpret_cast<QRgb*>(image.scanLine(ny - 1 - r)); // row 0 is the lowest PC2
        for (int c = 0; c < nx; ++c) {
            const double f = s.decisionGrid(r, c);
            const double p = s.classifier->sigmoid.probability(f);
            // Side from the decision value's sign; strength from how sure Platt's sigmoid is.
            const double a = 0.16 + 0.42 * std::min(1.0, std::abs(2.0 * p - 1.0));
            const QColor& side = f > 0 ? pos : neg;
            line[c] = qRgb(int(255 + a * (side.red() - 255)), int(255 + a * (side.green() - 255)),
                           int(255 + a * (side.blue() - 255)));
        }
    }
    return image;
}

// --- geometry ------------------------------------------------------------------------------

QRectF ScoreScatterWidget::legendRect(const QSize& size) const {
    const QFontMetricsF fm(font());
    const double top = fm.height() + 10;
    return QRectF(size.width() - kLegendWidth_px, top, kLegendWidth_px, size.height() - top);
}

QRectF ScoreScatterWidget::panelRect(int index, const QSize& size) const {
    const QFontMetricsF fm(font());
    const double top = fm.height() + 10;
    const QRectF area(0, top, std::max(50.0, size.width() - kLegendWidth_px), std::max(50.0, size.height() - top));
    if (!_smallMultiples) return area;
    const double w = area.width() / 3, h = area.height() / 2;
    return QRectF(area.left() + (index % 3) * w, area.top() + (index / 3) * h, w, h);
}

PlotMapping ScoreScatterWidget::panelMapping(int index, QSize size) const {
    if (!size.isValid()) size = this->size();
    const QVector<int> comps = shownComponents();
    if (index < 0 || index >= comps.size()) return {};
    const QFontMetricsF fm(font());
    AxisStyle style;
    style.xLabel = QStringLiteral("PC1");
    style.yLabel = QStringLiteral("PC2");
    const QMarginsF m = axisMargins(fm, style);
    QRectF r = panelRect(index, size);
    const double titleHeight = _smallMultiples ? fm.height() + 4 : 0;
    r = r.adjusted(m.left(), m.top() + titleHeight, -m.right(), -m.bottom());
    const ComponentScatter* s = scatter(comps[index]);
    if (!s) return PlotMapping(r, 0, 1, 0, 1);
    return PlotMapping(r, s->x0, s->x1, s->y0, s->y1);
}

std::optional<QPointF> ScoreScatterWidget::pointPosition(const QString& trialId, int index) const {
    const QVector<int> comps = shownComponents();
    if (index < 0 || index >= comps.size()) return std::nullopt;
    const ComponentScatter* s = scatter(comps[index]);
    if (!s) return std::nullopt;
    const int i = static_cast<int>(s->trialIds.indexOf(trialId));
    if (i < 0) return std::nullopt;
    return panelMapping(index).toPixel(s->pc1(i), s->pc2(i));
}

int ScoreScatterWidget::panelAt(const QPointF& pos) const {
    const int n = static_cast<int>(shownComponents().size());
    for (int i = 0; i < n; ++i)
        if (panelRect(i, size()).contains(pos)) return i;
    return -1;
}

ScoreScatterWidget::Hit ScoreScatterWidget::hitTest(const QPointF& pos) const {
    Hit hit;
    const int panel = panelAt(pos);
    if (panel < 0) return hit;
    const ComponentScatter* s = scatter(shownComponents()[panel]);
    if (!s) return hit;
    const PlotMapping m = panelMapping(panel);
    double best = kHitRadius_px * kHitRadius_px;
    for (int i = 0; i < s->pointCount(); ++i) {
        const QPointF d = m.toPixel(s->pc1(i), s->pc2(i)) - pos;
        const double d2 = QPointF::dotProduct(d, d);
        if (d2 <= best) {
            best = d2;
            hit = {panel, i};
        }
    }
    return hit;
}

QString ScoreScatterWidget::axisLabel(int component, int axis) const {
    const ComponentScatter* s = scatter(component);
    const QString pc = QStringLiteral("PC%1").arg(axis + 1);
    if (!s || axis >= s->explainedRatio.size()) return pc;
    return tr("%1 (%2 %)").arg(pc).arg(100.0 * s->explainedRatio[axis], 0, 'f', 0);
}

QString ScoreScatterWidget::nodeTitle() const {
    const TreeNode* node = currentNode();
    if (!node) return _model ? tr("No node selected") : tr("No model");
    if (node->isLeaf())
        return tr("%1 · node %2 is a leaf: %3")
            .arg(phaseLabelText(_phase)).arg(node->id).arg(stateLabelText(node->leafState()));
    return tr("%1 · node %2 · split on %3: %4 vs %5 · LOO eq. (1) %6 · %n trial(s)", nullptr, node->sampleCount())
        .arg(phaseLabelText(_phase)).arg(node->id).arg(channelLabel(node->component))
        .arg(stateSet(node->positiveStates), stateSet(node->negativeStates))
        .arg(node->looAccuracy, 0, 'f', 3);
}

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
    const QFontMetricsF fm(painter.font());
    painter.setPen(QColor(30, 30, 30));
    painter.drawText(QPointF(10, 5 + fm.ascent()), fm.elidedText(nodeTitle(), Qt::ElideRight, size.width() - 20));
    const TreeNode* node = currentNode();
    if (node && !node->isLeaf()) {
        const int n = static_cast<int>(shownComponents().size());
        for (int i = 0; i < n; ++i) drawPanel(painter, i, size);
        drawLegend(painter, legendRect(size));
    }
    QString message;
    if (!_model) message = tr("Train or open a model to see its node scores");
    else if (!_training) message = tr("The training dataset is needed to show its scores");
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
    const QFontMetricsF fm(painter.font());
    const bool regions = s && _showRegions && s->isSplitComponent;
    if (regions) {
        const auto image = _regionImages.find(component);
        if (image != _regionImages.end() && !image->second.isNull()) {
            // Grid values sit at cell centres: the image spans half a cell beyond the range.
            const double hx = (s->x1 - s->x0) / std::max(1, image->second.width() - 1) / 2;
            const double hy = (s->y1 - s->y0) / std::max(1, image->second.height() - 1) / 2;
            const QRectF target(m.toPixel(s->x0 - hx, s->y1 + hy), m.toPixel(s->x1 + hx, s->y0 - hy));
            painter.save();
            painter.setClipRect(m.pixels());
            painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
            painter.drawImage(target, image->second);
            painter.restore();
        }
    }
    AxisStyle style;
    style.xLabel = axisLabel(component, 0);
    style.yLabel = axisLabel(component, 1);
    style.grid = !regions;
    style.maxXTicks = _smallMultiples ? 4 : 7;
    style.maxYTicks = _smallMultiples ? 4 : 6;
    drawAxes(painter, m, style);
    if (_smallMultiples) {
        const QString title = s && s->isSplitComponent ? tr("%1 (split)").arg(channelLabel(component)) : channelLabel(component);
        painter.setPen(QColor(30, 30, 30));
        QFont bold = painter.font();
        bold.setBold(s && s->isSplitComponent);
        painter.save();
        painter.setFont(bold);
        painter.drawText(QPointF(m.pixels().left(), m.pixels().top() - 4), title);
        painter.restore();
    }
    if (!s) return;
    painter.save();
    painter.setClipRect(m.pixels());
    if (regions) {
        QVector<QLineF> lines;
        const auto mapped = [&m](const QLineF& l) { return QLineF(m.toPixel(l.x1(), l.y1()), m.toPixel(l.x2(), l.y2())); };
        for (const QLineF& l : s->margins) lines << mapped(l);
        painter.setPen(QPen(QColor(70, 70, 70), 1.0, Qt::DashLine));
        painter.drawLines(lines);
        lines.clear();
        for (const QLineF& l : s->boundary) lines << mapped(l);
        painter.setPen(QPen(QColor(25, 25, 25), 1.8));
        painter.drawLines(lines);
    }
    const double r = _smallMultiples ? kPointRadius_px - 0.5 : kPointRadius_px;
    for (int i = 0; i < s->pointCount(); ++i) {
        const QPointF p = m.toPixel(s->pc1(i), s->pc2(i));
        const QString& id = s->trialIds[i];
        const QColor color = stateColor(s->states[static_cast<size_t>(i)]);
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
        if (s->isSupportVector[static_cast<size_t>(i)]) {
            painter.setPen(QPen(QColor(20, 20, 20), 1.0));
            painter.drawEllipse(p, r + 2.5, r + 2.5);
        }
        if (_selection && _selection->isSelected(id)) {
            painter.setPen(QPen(QColor(220, 20, 60), 2.0));
            painter.drawEllipse(p, r + 5, r + 5);
        }
    }
    const auto current = _currentPoints.find(component);
    if (current != _currentPoints.end() && current->second.scores.size() >= 1) {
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
    painter.restore();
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
    for (int state : node->states) {
        const QColor c = stateColor(state);
        painter.setPen(QPen(c.darker(160), 0.8));
        painter.setBrush(c);
        painter.drawEllipse(QPointF(x + 6, y), kPointRadius_px, kPointRadius_px);
        text(stateLabelText(state));
    }
    y += line / 2;
    const auto swatch = [&](const QColor& c, const QString& t) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(int(255 + 0.5 * (c.red() - 255)), int(255 + 0.5 * (c.green() - 255)), int(255 + 0.5 * (c.blue() - 255))));
        painter.drawRect(QRectF(x, y - 6, 12, 12));
        text(t);
    };
    swatch(positiveSideColor(), tr("side %1").arg(stateSet(node->positiveStates)));
    swatch(negativeSideColor(), tr("side %1").arg(stateSet(node->negativeStates)));
    painter.setPen(QPen(QColor(25, 25, 25), 1.8));
    painter.drawLine(QPointF(x, y), QPointF(x + 12, y));
    text(tr("boundary f = 0"));
    painter.setPen(QPen(QColor(70, 70, 70), 1.0, Qt::DashLine));
    painter.drawLine(QPointF(x, y), QPointF(x + 12, y));
    text(tr("margins f = ±1"));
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

// --- interaction ---------------------------------------------------------------------------

bool ScoreScatterWidget::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const Hit hit = hitTest(help->pos());
        if (hit.point < 0) {
            QToolTip::hideText();
            event->ignore();
            return true;
        }
        const ComponentScatter* s = scatter(shownComponents()[hit.panel]);
        const QString id = s->trialIds[hit.point];
        const TrialInfo info = _trialInfo.value(id);
        QString offset = tr("offset unknown");
        if (info.offset)
            offset = tr("offset dx %1 mm, dθz %2°").arg(info.offset->dx_mm, 0, 'f', 2).arg(info.offset->dtheta_z_deg, 0, 'f', 2);
        const QString state = stateLabelText(s->states[static_cast<size_t>(hit.point)]);
        QString text = tr("<b>%1</b><br>%2<br>state %3<br>PC1 %4, PC2 %5")
                           .arg(id.toHtmlEscaped(), offset, state.toHtmlEscaped())
                           .arg(s->pc1(hit.point), 0, 'g', 4).arg(s->pc2(hit.point), 0, 'g', 4);
        if (s->isSupportVector[static_cast<size_t>(hit.point)]) text += tr("<br>support vector");
        if (_excluded.contains(id)) text += tr("<br>excluded");
        QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

void ScoreScatterWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
    _pressPos = event->position().toPoint();
    _pressPanel = panelAt(event->position());
    _dragging = false;
    event->accept();
}

void ScoreScatterWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!(event->buttons() & Qt::LeftButton) || _pressPanel < 0) return;
    const QPoint pos = event->position().toPoint();
    if (!_dragging && (pos - _pressPos).manhattanLength() > 4) {
        _dragging = true;
        if (!_rubberBand) _rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
        _rubberBand->show();
    }
    if (_dragging) _rubberBand->setGeometry(QRect(_pressPos, pos).normalized());
}

void ScoreScatterWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return QWidget::mouseReleaseEvent(event);
    if (_dragging) {
        _dragging = false;
        _rubberBand->hide();
        const QRectF band = QRectF(QRect(_pressPos, event->position().toPoint()).normalized());
        const ComponentScatter* s = _pressPanel >= 0 ? scatter(shownComponents()[_pressPanel]) : nullptr;
        if (s) {
            const PlotMapping m = panelMapping(_pressPanel);
            QStringList ids;
            for (int i = 0; i < s->pointCount(); ++i)
                if (band.contains(m.toPixel(s->pc1(i), s->pc2(i))) && !_excluded.contains(s->trialIds[i])) ids << s->trialIds[i];
            if (!ids.isEmpty()) emit excludeRequested(ids);
        }
    } else {
        const Hit hit = hitTest(event->position());
        if (hit.point >= 0) {
            const QString id = scatter(shownComponents()[hit.panel])->trialIds[hit.point];
            if (_selection) _selection->selectOne(id);
            emit trialClicked(id);
        }
    }
    _pressPanel = -1;
    event->accept();
}

void ScoreScatterWidget::mouseDoubleClickEvent(QMouseEvent* event) {
    const int panel = panelAt(event->position());
    if (_smallMultiples && panel >= 0 && hitTest(event->position()).point < 0) {
        const int component = shownComponents()[panel];
        setSmallMultiples(false);
        setComponent(component);
    }
    event->accept();
}

void ScoreScatterWidget::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    QAction* multiples = menu.addAction(tr("All six &components"), this, [this](bool on) { setSmallMultiples(on); });
    multiples->setCheckable(true);
    multiples->setChecked(_smallMultiples);
    QAction* regions = menu.addAction(tr("Decision &regions"), this, [this](bool on) { setShowRegions(on); });
    regions->setCheckable(true);
    regions->setChecked(_showRegions);
    QMenu* components = menu.addMenu(tr("C&omponent"));
    const QVector<int> shown = shownComponents();
    for (int c = 0; c < 6; ++c) {
        QAction* a = components->addAction(channelLabel(c), this, [this, c] {
            setSmallMultiples(false);
            setComponent(c);
        });
        a->setCheckable(true);
        a->setChecked(!_smallMultiples && shown.value(0) == c);
    }
    menu.addSeparator();
    menu.addAction(tr("Export &PNG…"), this, [this] { exportWithDialog(QStringLiteral("png")); });
    menu.addAction(tr("Export S&VG…"), this, [this] { exportWithDialog(QStringLiteral("svg")); });
    menu.exec(event->globalPos());
}

void ScoreScatterWidget::retranslateUi() {
    setToolTip(QString()); // tooltips are per point (event())
    setWhatsThis(tr("fPCA scores of the selected tree node. Click a point to select its trial, drag a "
                    "rectangle to exclude the trials inside, double-click a small panel to open it, "
                    "right-click for options and export."));
    update();
}

void ScoreScatterWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

// --- settings and export -------------------------------------------------------------------

void ScoreScatterWidget::loadSettings() {
    QSettings settings;
    settings.beginGroup(QLatin1String(kSettingsGroup));
    _smallMultiples = settings.value(QStringLiteral("small_multiples"), false).toBool();
    _showRegions = settings.value(QStringLiteral("show_regions"), true).toBool();
}

void ScoreScatterWidget::saveSettings() const {
    QSettings settings;
    settings.beginGroup(QLatin1String(kSettingsGroup));
    settings.setValue(QStringLiteral("small_multiples"), _smallMultiples);
    settings.setValue(QStringLiteral("show_regions"), _showRegions);
}

bool ScoreScatterWidget::exportImage(const QString& path) {
    return exportPicture(path, size(), [this](QPainter& p, const QSize& s) { render(p, s); }, tr("SnapID score scatter"));
}

void ScoreScatterWidget::exportWithDialog(const QString& suffix) {
    const QString filter = suffix == QLatin1String("svg") ? tr("SVG images (*.svg)") : tr("PNG images (*.png)");
    QString path = QFileDialog::getSaveFileName(this, tr("Export the score scatter"),
                                                QStringLiteral("scores-node%1.").arg(_nodeId) + suffix, filter);
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1Char('.') + suffix, Qt::CaseInsensitive)) path += QLatin1Char('.') + suffix;
    if (!exportImage(path)) QMessageBox::warning(this, tr("Export failed"), tr("%1: cannot write the file").arg(path));
}

} // namespace snapid::widgets
