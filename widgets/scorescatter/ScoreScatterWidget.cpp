// SPDX-License-Identifier: Apache-2.0
#include "scorescatter/ScoreScatterWidget.h"

#include "scorescatter/FittedAxisTicks.h"

#include "common/ChannelText.h"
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
#include <QTextLayout>
#include <QToolTip>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace snapid::widgets {

QString ScoreScatterWidget::stateSetLabel(const std::vector<int>& states, bool ranges) {
    QStringList parts;
    for (std::size_t i = 0; i < states.size(); ++i) {
        std::size_t last = i; // three or more consecutive states as one range: {2–9}
        while (ranges && last + 1 < states.size() && states[last + 1] == states[last] + 1) ++last;
        if (last >= i + 2) {
            parts << QStringLiteral("%1\u2013%2").arg(states[i]).arg(states[last]);
            i = last;
        } else {
            parts << QString::number(states[i]);
        }
    }
    return QStringLiteral("{%1}").arg(parts.join(QStringLiteral(", ")));
}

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
    _given = training && model ? std::make_shared<const Dataset>(*training) : nullptr;
    _appended.clear();
    _trialInfo.clear();
    if (_given)
        for (const Trial& t : _given->trials) addTrialInfo(t);
    const PhaseModel* pm = _model ? _model->phase(_phase) : nullptr;
    if (!pm || _nodeId < 0 || _nodeId >= static_cast<int>(pm->tree.nodes.size())) _nodeId = 0;
    recompute();
}

void ScoreScatterWidget::appendTrials(const Dataset& training, std::size_t first) {
    if (!_model) return; // nothing is drawn without a model
    if (!_given || first != trialCount() || first > training.trials.size()) {
        const std::shared_ptr<const Model> model = _model; // setModel() replaces it
        setModel(model.get(), &training);
        return;
    }
    if (first == training.trials.size()) return;
    // Copies of the new trials only: a worker reads the earlier ones, which never change.
    for (std::size_t i = first; i < training.trials.size(); ++i) {
        _appended.push_back(std::make_shared<const Trial>(training.trials[i]));
        addTrialInfo(*_appended.back());
    }
    // The scatters shown stay until those with the new trials replace them (no blank view per trial).
    _error.clear();
    scheduleCompute();
}

void ScoreScatterWidget::addTrialInfo(const Trial& t) {
    const QString id = QString::fromStdString(t.id);
    if (!_trialInfo.contains(id)) _trialInfo.insert(id, {t.offset, t.state, &t}); // the first, as findTrial()
}

void ScoreScatterWidget::recompute() {
    _dataByPhase.clear();
    _scatters.clear();
    _scatterTrials.clear();
    _regionImages.clear();
    _currentPoints.clear();
    _error.clear();
    ++_generation;
    scheduleCompute();
}

void ScoreScatterWidget::setNode(Phase phase, int nodeId) {
    if (phase == _phase && nodeId == _nodeId && !_scatters.empty()) return;
    _phase = phase;
    _nodeId = nodeId;
    _component = -1; // a newly selected node opens on its own split component
    _scatters.clear();
    _scatterTrials.clear();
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
    const auto it = trialId.isEmpty() ? _trialInfo.cend() : _trialInfo.constFind(trialId);
    if (it != _trialInfo.cend())
        setCurrentTrial(*it->trial);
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

bool ScoreScatterWidget::isCurrent(int component) const {
    const auto it = _scatterTrials.find(component);
    return _scatters.count(component) && it != _scatterTrials.end() && it->second == trialCount();
}

bool ScoreScatterWidget::lacksScatter() const {
    const TreeNode* node = currentNode();
    if (!node || node->isLeaf() || !_given) return false;
    for (int c : shownComponents())
        if (!isCurrent(c)) return true;
    return false;
}

void ScoreScatterWidget::scheduleCompute() {
    update();
    if (!lacksScatter()) {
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
    if (!lacksScatter()) return;
    std::vector<int> components;
    for (int c : shownComponents())
        if (!isCurrent(c)) components.push_back(c);
    const auto dataIt = _dataByPhase.find(_phase);
    const PhaseCurves read = dataIt == _dataByPhase.end() ? PhaseCurves{} : dataIt->second;
    // The worker gets the trials it has not read yet: pointers to the copies appendTrials() made.
    ScatterTrials trials;
    trials.given = _given;
    trials.firstAppended = std::max(read.trialsRead, _given->trials.size());
    trials.appended.assign(_appended.begin() + std::ptrdiff_t(trials.firstAppended - _given->trials.size()),
                           _appended.end());
    const std::size_t total = trialCount();
    const std::shared_ptr<const Model> model = _model;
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
            out.data = grownPhaseCurves(read, trials, total, phase, pm.tSpanSeconds, pm.rateHz);
            for (int c : components)
                out.scatters[c] = std::make_shared<const ComponentScatter>(
                    computeComponentScatter(pm, pm.tree.node(nodeId), *out.data.data, c, model->settings));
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
        PhaseCurves& kept = _dataByPhase[result.phase];
        if (result.data.data && result.data.trialsRead >= kept.trialsRead) kept = result.data;
        if (result.phase == _phase && result.nodeId == _nodeId) {
            for (const auto& [c, s] : result.scatters) {
                _scatters[c] = s;
                _scatterTrials[c] = result.data.trialsRead;
                _regionImages[c] = regionImage(*s);
            }
            _error = result.error;
            rescoreCurrent();
        }
    }
    // The node or component may have changed meanwhile, or more trials arrived: compute what the
    // view still lacks (all the trials appended during the computation at once).
    _pendingCompute = false;
    if (_error.isEmpty() && lacksScatter()) {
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
            const double p = s.classifier->sigmoid.probability(s.decisionGrid(r, c));
            // Side from the model's walk; strength from how sure Platt's sigmoid is.
            const double a = 0.16 + 0.42 * std::min(1.0, std::abs(2.0 * p - 1.0));
            const QColor& side = s.walkGrid(r, c) > 0 ? pos : neg;
            line[c] = qRgb(int(255 + a * (side.red() - 255)), int(255 + a * (side.green() - 255)),
                           int(255 + a * (side.blue() - 255)));
        }
    }
    return image;
}

// --- geometry ------------------------------------------------------------------------------

double ScoreScatterWidget::legendWidth(const QSize& size) const {
    AxisStyle style;
    style.xLabel = QStringLiteral("PC1");
    style.yLabel = QStringLiteral("PC2");
    const QFontMetricsF fm(font());
    const QMarginsF m = axisMargins(fm, style);
    const double columns = _smallMultiples ? 3.0 : 1.0;
    const auto plotWidthBeside = [&](double legend) { return (size.width() - legend) / columns - m.left() - m.right(); };
    if (plotWidthBeside(kLegendWidth_px) >= kMinPlotWidthBesideLegend_px) return kLegendWidth_px;
    // The compact legend: state numbers and the sides' sets, as wide as its longest text.
    const TreeNode* node = currentNode();
    double text = std::max(fm.horizontalAdvance(QStringLiteral("f = \u00b10")), fm.horizontalAdvance(QStringLiteral("P = 0.5")));
    if (node)
        for (const auto* side : {&node->positiveStates, &node->negativeStates})
            text = std::max(text, fm.horizontalAdvance(stateSetLabel(*side, true)));
    const double compact = std::ceil(text) + 32;
    return plotWidthBeside(compact) >= kMinPlotWidthBesideLegend_px ? compact : 0.0;
}

QRectF ScoreScatterWidget::legendRect(const QSize& size) const {
    const double width = legendWidth(size);
    if (width <= 0) return {};
    const double top = titleHeight(size);
    return QRectF(size.width() - width, top, width, size.height() - top);
}

QRectF ScoreScatterWidget::panelRect(int index, const QSize& size) const {
    const double top = titleHeight(size);
    const QRectF area(0, top, std::max(50.0, size.width() - legendWidth(size)), std::max(50.0, size.height() - top));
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

AxisTicks ScoreScatterWidget::panelTicks(int index, Qt::Orientation axis, QSize size) const {
    const PlotMapping m = panelMapping(index, size);
    if (!m.isValid()) return {};
    const QFontMetricsF fm(font());
    const bool x = axis == Qt::Horizontal;
    const int maxTicks = x ? (_smallMultiples ? 4 : 7) : (_smallMultiples ? 4 : 6);
    return fittedTicks(x ? m.xMin() : m.yMin(), x ? m.xMax() : m.yMax(), x ? m.pixels().width() : m.pixels().height(),
                       fm, x, maxTicks, tickLabelGap(fm));
}

std::vector<QRectF> ScoreScatterWidget::tickLabelRects(int index, Qt::Orientation axis, QSize size) const {
    return snapid::widgets::tickLabelRects(panelMapping(index, size), panelTicks(index, axis, size), QFontMetricsF(font()),
                                           axis);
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

QString ScoreScatterWidget::shownTitle(QSize size) const {
    if (!size.isValid()) size = this->size();
    const QFontMetricsF fm(font());
    const double width = size.width() - 20;
    // The whole title when it fits, else without the figures (also in the tooltip), else that on
    // two lines, cut only when even they do not hold it.
    QString title = nodeTitle();
    if (fm.horizontalAdvance(title) <= width) return title;
    title = nodeTitle(true);
    if (fm.horizontalAdvance(title) <= width) return title;
    QTextLayout layout(title, font());
    layout.beginLayout();
    QTextLine first = layout.createLine();
    first.setLineWidth(width); // breaks where the text may break: spaces, anywhere in Japanese
    layout.endLayout();
    if (!first.isValid() || first.textLength() >= title.size()) return fm.elidedText(title, Qt::ElideRight, width);
    return title.left(first.textLength()).trimmed() + QLatin1Char('\n') +
           fm.elidedText(title.mid(first.textLength()).trimmed(), Qt::ElideRight, width);
}

double ScoreScatterWidget::titleHeight(QSize size) const {
    const QFontMetricsF fm(font());
    return fm.height() + shownTitle(size).count(QLatin1Char('\n')) * fm.lineSpacing() + 10;
}

QString ScoreScatterWidget::nodeTitle(bool compact) const {
    const TreeNode* node = currentNode();
    if (!node) return _model ? tr("No node selected") : tr("No model");
    if (node->isLeaf())
        return tr("%1 · node %2 is a leaf: %3")
            .arg(phaseLabelText(_phase)).arg(node->id).arg(stateLabelText(node->leafState()));
    if (compact)
        return tr("%1 · node %2 · %3: %4 vs %5")
            .arg(phaseLabelText(_phase)).arg(node->id).arg(channelLabelText(node->component))
            .arg(stateSetLabel(node->positiveStates, true), stateSetLabel(node->negativeStates, true));
    return tr("%1 · node %2 · split on %3: %4 vs %5 · LOO eq. (1) %6 · %n trial(s)", nullptr, node->sampleCount())
        .arg(phaseLabelText(_phase)).arg(node->id).arg(channelLabelText(node->component))
        .arg(stateSetLabel(node->positiveStates), stateSetLabel(node->negativeStates))
        .arg(node->looAccuracy, 0, 'f', 3);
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
