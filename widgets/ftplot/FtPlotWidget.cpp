// SPDX-License-Identifier: Apache-2.0
#include "ftplot/FtPlotWidget.h"

#include "ftplot/MinMaxDecimator.h"

#include "common/StateColors.h"
#include "common/TrialSelection.h"
#include "common/ViewExport.h"
#include "common/PhaseText.h"
#include "common/StateText.h"

#include "method/Channel.h"
#include "method/Dataset.h"
#include "method/State.h"

#include <QAction>
#include <QActionGroup>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFontMetricsF>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QRubberBand>
#include <QSettings>
#include <QTextStream>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace snapid::widgets {

namespace {

constexpr int kFrameIntervalMs = 33; // ~30 Hz: the repaint cap while streaming
constexpr double kPanelGap_px = 8.0;
const char* const kSettingsGroup = "views/ftplot";

QString channelLabel(int channel) {
    const ChannelInfo& info = channelInfo(channel);
    return QString::fromUtf8(info.label.data(), static_cast<int>(info.label.size()));
}

QString channelUnit(int channel) {
    const ChannelInfo& info = channelInfo(channel);
    return QString::fromUtf8(info.unit.data(), static_cast<int>(info.unit.size()));
}

QString phaseName(Phase phase) {
    const std::string_view key = phaseKey(phase);
    return QString::fromUtf8(key.data(), static_cast<int>(key.size()));
}

} // namespace

FtPlotWidget::FtPlotWidget(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setAttribute(Qt::WA_OpaquePaintEvent);
    _frameTimer.setInterval(kFrameIntervalMs);
    connect(&_frameTimer, &QTimer::timeout, this, &FtPlotWidget::onFrameTimer);
    loadSettings();
    createActions();
    retranslateUi();
}

FtPlotWidget::~FtPlotWidget() = default;

// --- live data ---------------------------------------------------------------------------------

void FtPlotWidget::appendSamples(const std::vector<cell::SensorSample>& samples) {
    if (samples.empty()) return;
    for (const cell::SensorSample& s : samples) _buffer.append(s);
    // Markers that fell out of the buffer go too.
    const double oldest = _buffer.firstTime_s();
    while (!_markers.isEmpty() && _markers.front().t_s + _tSpan_s < oldest) _markers.removeFirst();
    _dirty = true;
    if (!_frameTimer.isActive()) _frameTimer.start();
}

void FtPlotWidget::clearSamples() {
    _buffer.clear();
    _markers.clear();
    _dirty = true;
    update();
}

void FtPlotWidget::setBufferSeconds(double seconds) {
    _buffer.setCapacitySeconds(seconds);
    _window_s = std::min(_window_s, _buffer.capacitySeconds());
    saveSettings();
    update();
}

void FtPlotWidget::setTimeWindowSeconds(double seconds) {
    _window_s = std::clamp(seconds, 0.05, _buffer.capacitySeconds());
    _timeRange.reset();
    saveSettings();
    update();
}

void FtPlotWidget::setPhaseMarkers(const QVector<PhaseMarker>& markers) {
    _markers = markers;
    update();
}

void FtPlotWidget::addPhaseMarker(Phase phase) {
    _markers.push_back({_buffer.lastTime_s(), phase});
    _dirty = true;
    if (!_frameTimer.isActive()) _frameTimer.start();
}

void FtPlotWidget::setTSpan(double tSpanSeconds) {
    _tSpan_s = std::max(0.0, tSpanSeconds);
    update();
}

void FtPlotWidget::onFrameTimer() {
    if (!_dirty) {
        _frameTimer.stop(); // nothing arrived for a frame: idle until the next samples
        return;
    }
    _dirty = false;
    if (_mode == Mode::Live && !_paused) update();
}

// --- overlay -----------------------------------------------------------------------------------

void FtPlotWidget::setDataset(const Dataset* dataset) {
    _trials.clear();
    if (dataset) {
        for (const Trial& t : dataset->trials) {
            TrialCurves curves;
            curves.state = t.state;
            curves.phases = t.phases;
            _trials.insert(QString::fromStdString(t.id), std::move(curves));
        }
    }
    update();
}

void FtPlotWidget::setOverlayTrials(const QStringList& trialIds) {
    if (trialIds == _overlayIds) return;
    _overlayIds = trialIds;
    if (_mode == Mode::Overlay) _timeRange.reset();
    update();
}

void FtPlotWidget::setOverlayTrials(const Dataset* dataset, const QStringList& trialIds) {
    setDataset(dataset);
    _overlayIds.clear();
    setOverlayTrials(trialIds);
}

void FtPlotWidget::setOverlayPhase(Phase phase) {
    _overlayPhase = phase;
    _timeRange.reset();
    saveSettings();
    update();
}

void FtPlotWidget::setSelection(TrialSelection* selection) {
    if (_selection) disconnect(_selection, nullptr, this, nullptr);
    _selection = selection;
    if (!_selection) return;
    connect(_selection, &TrialSelection::selectionChanged, this, &FtPlotWidget::followSelection);
    connect(_selection, &TrialSelection::currentChanged, this, qOverload<>(&QWidget::update));
    followSelection();
}

void FtPlotWidget::followSelection() {
    if (_selection) setOverlayTrials(_selection->selected());
}

void FtPlotWidget::setExcludedTrials(const QSet<QString>& trialIds) {
    _excluded = trialIds;
    update();
}

// --- view state ------------------------------------------------------------------------------

void FtPlotWidget::setMode(Mode mode) {
    if (mode == _mode) return;
    _mode = mode;
    _timeRange.reset();
    _valueRanges.clear();
    if (_overlayAction) _overlayAction->setChecked(mode == Mode::Overlay);
    emit modeChanged(mode);
    update();
}

void FtPlotWidget::setPanelLayout(PanelLayout layout) {
    _layout = layout;
    _valueRanges.clear();
    if (_stripsAction) _stripsAction->setChecked(layout == PanelLayout::SixStrips);
    saveSettings();
    update();
}

void FtPlotWidget::setChannelVisible(int channel, bool visible) {
    if (channel < 0 || channel >= kChannelCount) return;
    _visible[static_cast<size_t>(channel)] = visible;
    _valueRanges.clear(); // panels change: manual value ranges no longer apply
    if (_channelActions[static_cast<size_t>(channel)]) _channelActions[static_cast<size_t>(channel)]->setChecked(visible);
    saveSettings();
    update();
}

void FtPlotWidget::setPaused(bool paused) {
    if (paused == _paused) return;
    _paused = paused;
    if (paused) {
        _pausedEnd_s = _buffer.lastTime_s();
    } else {
        _timeRange.reset(); // resuming follows the newest data again
    }
    if (_pauseAction) _pauseAction->setChecked(paused);
    emit pausedChanged(paused);
    update();
}

void FtPlotWidget::autoscale() {
    _timeRange.reset();
    _valueRanges.clear();
    update();
}

void FtPlotWidget::setTimeRange(double t0_s, double t1_s) {
    if (!(t1_s > t0_s)) return;
    if (_mode == Mode::Live) setPaused(true);
    _timeRange = std::make_pair(t0_s, t1_s);
    update();
}

void FtPlotWidget::zoomTime(double factor, double anchor_s) {
    const auto [t0, t1] = visibleTimeRange();
    const double f = std::clamp(factor, 1e-3, 1e3);
    setTimeRange(anchor_s - (anchor_s - t0) * f, anchor_s + (t1 - anchor_s) * f);
}

void FtPlotWidget::panTime(double dt_s) {
    const auto [t0, t1] = visibleTimeRange();
    setTimeRange(t0 + dt_s, t1 + dt_s);
}

void FtPlotWidget::setValueRange(int panel, double lo, double hi) {
    if (!(hi > lo)) return;
    _valueRanges.insert(panel, {lo, hi});
    update();
}

std::pair<double, double> FtPlotWidget::visibleTimeRange() const {
    if (_timeRange) return *_timeRange;
    if (_mode == Mode::Overlay) {
        double longest = 0.0;
        for (const QString& id : _overlayIds) {
            const auto it = _trials.constFind(id);
            if (it == _trials.constEnd()) continue;
            const auto p = it->phases.find(_overlayPhase);
            if (p != it->phases.end()) longest = std::max(longest, p->second.durationSeconds());
        }
        return {0.0, longest > 0.0 ? longest : std::max(1.0, _tSpan_s)};
    }
    if (_buffer.empty()) return {0.0, _window_s};
    const double end = _paused ? _pausedEnd_s : _buffer.lastTime_s();
    // Less data than the window: start at the first sample and let the curve grow to the right.
    if (end - _window_s < _buffer.firstTime_s()) return {_buffer.firstTime_s(), _buffer.firstTime_s() + _window_s};
    return {end - _window_s, end};
}

std::pair<double, double> FtPlotWidget::visibleValueRange(int panel) const {
    const auto manual = _valueRanges.constFind(panel);
    if (manual != _valueRanges.constEnd()) return *manual;
    const auto [t0, t1] = visibleTimeRange();
    return autoValueRange(panels().value(panel), t0, t1);
}

std::pair<double, double> FtPlotWidget::autoValueRange(const QVector<int>& channels, double t0, double t1) const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (_mode == Mode::Live) {
        const size_t first = _buffer.lowerBound(t0), last = _buffer.lowerBound(t1);
        for (size_t i = first; i < last; ++i)
            for (int c : channels) {
                const double v = _buffer.at(i).wrench[static_cast<size_t>(c)];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    } else {
        for (const QString& id : _overlayIds) {
            const auto it = _trials.constFind(id);
            if (it == _trials.constEnd()) continue;
            const auto p = it->phases.find(_overlayPhase);
            if (p == it->phases.end()) continue;
            const Profile& prof = p->second;
            for (size_t i = 0; i < prof.size(); ++i) {
                if (prof.t[i] < t0 || prof.t[i] > t1) continue;
                for (int c : channels) {
                    const double v = prof.channels[static_cast<size_t>(c)][i];
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            }
        }
    }
    if (lo > hi) return {-1.0, 1.0};
    return paddedRange(lo, hi, 0.08);
}

QVector<QVector<int>> FtPlotWidget::panels() const {
    QVector<QVector<int>> result;
    if (_mode == Mode::Overlay || _layout == PanelLayout::SixStrips) {
        for (int c = 0; c < kChannelCount; ++c)
            if (_visible[static_cast<size_t>(c)]) result.push_back({c});
        return result;
    }
    QVector<int> forces, torques;
    for (int c = 0; c < 3; ++c)
        if (_visible[static_cast<size_t>(c)]) forces.push_back(c);
    for (int c = 3; c < 6; ++c)
        if (_visible[static_cast<size_t>(c)]) torques.push_back(c);
    if (!forces.isEmpty()) result.push_back(forces);
    if (!torques.isEmpty()) result.push_back(torques);
    return result;
}

QColor FtPlotWidget::channelColor(int channel) {
    static const std::array<QColor, 6> colors{QColor(214, 39, 40),  QColor(44, 160, 44),  QColor(31, 119, 180),
                                              QColor(255, 127, 14), QColor(140, 86, 75), QColor(148, 103, 189)};
    return colors[static_cast<size_t>(std::clamp(channel, 0, 5))];
}

QRectF FtPlotWidget::legendRect(const QSize& size) const {
    const QFontMetricsF fm(font());
    return QRectF(0, 0, size.width(), fm.height() + 10);
}

QString FtPlotWidget::panelTitle(const QVector<int>& channels) const {
    if (channels.size() == 1) return tr("%1 [%2]").arg(channelLabel(channels.front()), channelUnit(channels.front()));
    if (!channels.isEmpty() && channels.front() < 3) return tr("Force [N]");
    return tr("Torque [N m]");
}

PlotMapping FtPlotWidget::panelMapping(int panel, QSize size) const {
    if (!size.isValid()) size = this->size();
    const QVector<QVector<int>> all = panels();
    if (panel < 0 || panel >= all.size()) return {};
    const QFontMetricsF fm(font());
    AxisStyle style;
    style.xLabel = tr("t [s]");
    style.yLabel = panelTitle(all[panel]);
    const QMarginsF inner = axisMargins(fm, style);
    const QRectF legend = legendRect(size);
    const double top = legend.bottom() + 2;
    const double bottomMargin = inner.bottom();
    const int n = static_cast<int>(all.size());
    const double available = size.height() - top - bottomMargin - kPanelGap_px * (n - 1) - inner.top();
    const double h = std::max(10.0, available / n);
    const double y = top + inner.top() + panel * (h + kPanelGap_px);
    const QRectF rect(inner.left(), y, std::max(10.0, size.width() - inner.left() - inner.right()), h);
    const auto [t0, t1] = visibleTimeRange();
    const auto [v0, v1] = visibleValueRange(panel);
    return PlotMapping(rect, t0, t1, v0, v1);
}

int FtPlotWidget::panelAt(const QPointF& pos) const {
    for (int p = 0; p < panelCount(); ++p) {
        const QRectF r = panelMapping(p).pixels();
        if (pos.y() >= r.top() - kPanelGap_px / 2 && pos.y() <= r.bottom() + kPanelGap_px / 2) return p;
    }
    return -1;
}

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
        style.yLabel = panelTitle(all[p]);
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

/// A marker's label at the top of the panel, right of its line, or left of it near the edge.
void drawMarkerLabel(QPainter& painter, const PlotMapping& m, double x, const QString& label) {
    const QFontMetricsF fm(painter.font());
    const double w = fm.horizontalAdvance(label);
    const double left = x + 3 + w > m.pixels().right() - 2 ? x - 3 - w : x + 3;
    painter.drawText(QPointF(left, m.pixels().top() + fm.ascent() + 1), label);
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
    for (const PhaseMarker& marker : _markers) {
        const auto drawMarker = [&](double t, const QString& label, const QColor& color) {
            if (t < m.xMin() || t > m.xMax()) return;
            const double x = m.toPixelX(t);
            painter.setPen(QPen(color, 1.0, Qt::DashLine));
            painter.drawLine(QPointF(x, m.pixels().top()), QPointF(x, m.pixels().bottom()));
            painter.setPen(color);
            drawMarkerLabel(painter, m, x, label);
        };
        drawMarker(marker.t_s, phaseLabelText(marker.phase), QColor(90, 90, 90));
        if (marker.phase == Phase::Assembly && _tSpan_s > 0)
            drawMarker(marker.t_s + _tSpan_s, tr("t_span"), QColor(190, 60, 60));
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
        const auto it = _trials.constFind(id);
        if (it == _trials.constEnd()) continue;
        const auto p = it->phases.find(_overlayPhase);
        if (p == it->phases.end()) continue;
        const Profile& prof = p->second;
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
            return unit ? tr("%1 [%2]").arg(channelLabel(c), channelUnit(c)) : channelLabel(c);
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
            const auto it = _trials.constFind(id);
            if (it == _trials.constEnd() || !it->phases.count(_overlayPhase)) continue;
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

// --- interaction ---------------------------------------------------------------------------

void FtPlotWidget::wheelEvent(QWheelEvent* event) {
    const int panel = panelAt(event->position());
    if (panel < 0) return;
    const PlotMapping m = panelMapping(panel);
    const double steps = event->angleDelta().y() / 120.0;
    const double factor = std::pow(0.85, steps);
    if (event->modifiers() & Qt::ControlModifier) {
        const double anchor = m.toDataY(event->position().y());
        setValueRange(panel, anchor - (anchor - m.yMin()) * factor, anchor + (m.yMax() - anchor) * factor);
    } else {
        zoomTime(factor, m.toDataX(event->position().x()));
    }
    event->accept();
}

void FtPlotWidget::mousePressEvent(QMouseEvent* event) {
    _pressPos = event->position().toPoint();
    _pressPanel = panelAt(event->position());
    const bool pan = event->button() == Qt::MiddleButton ||
                     (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
    if (pan && _pressPanel >= 0) {
        _panning = true;
        _panStartRange = visibleTimeRange();
        setCursor(Qt::ClosedHandCursor);
    } else if (event->button() == Qt::LeftButton && _pressPanel >= 0) {
        if (!_rubberBand) _rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
        _rubberBand->setGeometry(QRect(_pressPos, QSize()));
        _rubberBand->show();
    }
    event->accept();
}

void FtPlotWidget::mouseMoveEvent(QMouseEvent* event) {
    if (_panning) {
        const PlotMapping m = panelMapping(std::max(0, _pressPanel));
        const double dt = -(event->position().x() - _pressPos.x()) * (_panStartRange.second - _panStartRange.first) /
                          std::max(1.0, m.pixels().width());
        setTimeRange(_panStartRange.first + dt, _panStartRange.second + dt);
    } else if (_rubberBand && _rubberBand->isVisible()) {
        _rubberBand->setGeometry(QRect(_pressPos, event->position().toPoint()).normalized());
    }
}

void FtPlotWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (_panning) {
        _panning = false;
        unsetCursor();
    } else if (_rubberBand && _rubberBand->isVisible()) {
        _rubberBand->hide();
        const QRect r = QRect(_pressPos, event->position().toPoint()).normalized();
        if (r.width() > 4 && _pressPanel >= 0) {
            const PlotMapping m = panelMapping(_pressPanel);
            if (r.height() > 4) setValueRange(_pressPanel, m.toDataY(r.bottom()), m.toDataY(r.top()));
            setTimeRange(m.toDataX(r.left()), m.toDataX(r.right()));
        }
    }
    event->accept();
}

void FtPlotWidget::mouseDoubleClickEvent(QMouseEvent* event) {
    autoscale();
    event->accept();
}

void FtPlotWidget::keyPressEvent(QKeyEvent* event) {
    const int key = event->key();
    if (key == Qt::Key_Space) {
        setPaused(!_paused);
    } else if (key == Qt::Key_A) {
        autoscale();
    } else if (key >= Qt::Key_1 && key <= Qt::Key_6) {
        const int c = key - Qt::Key_1;
        setChannelVisible(c, !isChannelVisible(c));
    } else if (key == Qt::Key_O) {
        setMode(_mode == Mode::Live ? Mode::Overlay : Mode::Live);
    } else if (key == Qt::Key_S) {
        setPanelLayout(_layout == PanelLayout::SixStrips ? PanelLayout::ForcesAndTorques : PanelLayout::SixStrips);
    } else {
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

void FtPlotWidget::createActions() {
    _pauseAction = new QAction(this);
    _pauseAction->setCheckable(true);
    connect(_pauseAction, &QAction::toggled, this, &FtPlotWidget::setPaused);
    _autoscaleAction = new QAction(this);
    connect(_autoscaleAction, &QAction::triggered, this, &FtPlotWidget::autoscale);
    _overlayAction = new QAction(this);
    _overlayAction->setCheckable(true);
    connect(_overlayAction, &QAction::toggled, this, [this](bool on) { setMode(on ? Mode::Overlay : Mode::Live); });
    _stripsAction = new QAction(this);
    _stripsAction->setCheckable(true);
    _stripsAction->setChecked(_layout == PanelLayout::SixStrips);
    connect(_stripsAction, &QAction::toggled, this,
            [this](bool on) { setPanelLayout(on ? PanelLayout::SixStrips : PanelLayout::ForcesAndTorques); });
    for (int c = 0; c < kChannelCount; ++c) {
        QAction* a = new QAction(this);
        a->setCheckable(true);
        a->setChecked(_visible[static_cast<size_t>(c)]);
        connect(a, &QAction::toggled, this, [this, c](bool on) { setChannelVisible(c, on); });
        _channelActions[static_cast<size_t>(c)] = a;
    }
    _exportPngAction = new QAction(this);
    connect(_exportPngAction, &QAction::triggered, this, [this] { exportWithDialog(QStringLiteral("png")); });
    _exportSvgAction = new QAction(this);
    connect(_exportSvgAction, &QAction::triggered, this, [this] { exportWithDialog(QStringLiteral("svg")); });
    _exportCsvAction = new QAction(this);
    connect(_exportCsvAction, &QAction::triggered, this, [this] { exportWithDialog(QStringLiteral("csv")); });
}

void FtPlotWidget::retranslateUi() {
    setToolTip(tr("Wheel: zoom time · Ctrl+wheel: zoom values · drag: zoom to a rectangle · "
                  "Shift+drag: pan · double-click: autoscale · right-click: options"));
    _pauseAction->setText(tr("&Pause\tSpace"));
    _autoscaleAction->setText(tr("&Autoscale\tA"));
    _overlayAction->setText(tr("&Overlay selected trials\tO"));
    _stripsAction->setText(tr("Six &strips\tS"));
    for (int c = 0; c < kChannelCount; ++c)
        _channelActions[static_cast<size_t>(c)]->setText(
            tr("%1 [%2]\t%3").arg(channelLabel(c), channelUnit(c)).arg(c + 1));
    _exportPngAction->setText(tr("Export &PNG…"));
    _exportSvgAction->setText(tr("Export S&VG…"));
    _exportCsvAction->setText(tr("Export &CSV…"));
    update();
}

void FtPlotWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

void FtPlotWidget::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    menu.addAction(_pauseAction);
    menu.addAction(_autoscaleAction);
    menu.addSeparator();
    menu.addAction(_overlayAction);
    QMenu* phases = menu.addMenu(tr("Overlay &phase"));
    for (Phase p : kAllPhases) {
        QAction* a = phases->addAction(phaseLabelText(p), this, [this, p] { setOverlayPhase(p); });
        a->setCheckable(true);
        a->setChecked(p == _overlayPhase);
    }
    menu.addAction(_stripsAction);
    QMenu* channels = menu.addMenu(tr("&Channels"));
    for (QAction* a : _channelActions) channels->addAction(a);
    QMenu* window = menu.addMenu(tr("Time &window"));
    for (double s : {2.0, 5.0, 10.0, 30.0, 60.0}) {
        QAction* a = window->addAction(tr("%1 s").arg(s), this, [this, s] { setTimeWindowSeconds(s); });
        a->setCheckable(true);
        a->setChecked(std::abs(s - _window_s) < 1e-9);
    }
    menu.addSeparator();
    menu.addAction(_exportPngAction);
    menu.addAction(_exportSvgAction);
    menu.addAction(_exportCsvAction);
    menu.exec(event->globalPos());
}

// --- settings and export -------------------------------------------------------------------

void FtPlotWidget::loadSettings() {
    QSettings settings;
    settings.beginGroup(QLatin1String(kSettingsGroup));
    _buffer.setCapacitySeconds(settings.value(QStringLiteral("buffer_s"), 60.0).toDouble());
    _window_s = std::clamp(settings.value(QStringLiteral("window_s"), 10.0).toDouble(), 0.05, _buffer.capacitySeconds());
    _layout = settings.value(QStringLiteral("layout")).toString() == QLatin1String("strips") ? PanelLayout::SixStrips
                                                                                           : PanelLayout::ForcesAndTorques;
    const QString channels = settings.value(QStringLiteral("channels"), QStringLiteral("111111")).toString();
    for (int c = 0; c < kChannelCount; ++c) _visible[static_cast<size_t>(c)] = c >= channels.size() || channels.at(c) != QLatin1Char('0');
    _overlayPhase = phaseFromKey(settings.value(QStringLiteral("overlay_phase")).toString().toStdString())
                        .value_or(Phase::Assembly);
}

void FtPlotWidget::saveSettings() const {
    QSettings settings;
    settings.beginGroup(QLatin1String(kSettingsGroup));
    settings.setValue(QStringLiteral("buffer_s"), _buffer.capacitySeconds());
    settings.setValue(QStringLiteral("window_s"), _window_s);
    settings.setValue(QStringLiteral("layout"), _layout == PanelLayout::SixStrips ? "strips" : "forces-torques");
    QString channels;
    for (bool v : _visible) channels += v ? QLatin1Char('1') : QLatin1Char('0');
    settings.setValue(QStringLiteral("channels"), channels);
    settings.setValue(QStringLiteral("overlay_phase"), phaseName(_overlayPhase));
}

bool FtPlotWidget::exportImage(const QString& path) {
    return exportPicture(path, size(), [this](QPainter& p, const QSize& s) { render(p, s); }, tr("SnapID F/T plot"));
}

bool FtPlotWidget::exportCsv(const QString& path, QString* error) const {
    QString reason;
    if (writeFileAtomically(path, [this](QIODevice& file, QString&) { return writeCsv(file); }, &reason)) return true;
    if (error) *error = tr("%1: cannot write: %2").arg(path, reason);
    return false;
}

bool FtPlotWidget::writeCsv(QIODevice& file) const {
    QTextStream out(&file);
    QVector<int> channels;
    for (int c = 0; c < kChannelCount; ++c)
        if (_visible[static_cast<size_t>(c)]) channels.push_back(c);
    const auto [t0, t1] = visibleTimeRange();
    const auto number = [](double v) { return QString::number(v, 'g', 9); };
    if (_mode == Mode::Overlay) out << "trial,state,";
    out << "t [s]";
    for (int c : channels) out << ',' << channelLabel(c) << " [" << channelUnit(c) << ']';
    out << '\n';
    if (_mode == Mode::Live) {
        for (size_t i = _buffer.lowerBound(t0); i < _buffer.size() && _buffer.at(i).t_s <= t1; ++i) {
            out << number(_buffer.at(i).t_s);
            for (int c : channels) out << ',' << number(_buffer.at(i).wrench[static_cast<size_t>(c)]);
            out << '\n';
        }
    } else {
        for (const QString& id : _overlayIds) {
            const auto it = _trials.constFind(id);
            if (it == _trials.constEnd()) continue;
            const auto p = it->phases.find(_overlayPhase);
            if (p == it->phases.end()) continue;
            const Profile& prof = p->second;
            const QString state = it->state ? QString::number(*it->state) : QString();
            for (size_t i = 0; i < prof.size(); ++i) {
                if (prof.t[i] < t0 || prof.t[i] > t1) continue;
                out << id << ',' << state << ',' << number(prof.t[i]);
                for (int c : channels) out << ',' << number(prof.channels[static_cast<size_t>(c)][i]);
                out << '\n';
            }
        }
    }
    out.flush();
    return out.status() == QTextStream::Ok;
}

void FtPlotWidget::exportWithDialog(const QString& suffix) {
    const QString filter = suffix == QLatin1String("csv") ? tr("CSV files (*.csv)")
                           : suffix == QLatin1String("svg") ? tr("SVG images (*.svg)")
                                                            : tr("PNG images (*.png)");
    QString path = QFileDialog::getSaveFileName(this, tr("Export the F/T plot"), QStringLiteral("ftplot.") + suffix, filter);
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1Char('.') + suffix, Qt::CaseInsensitive)) path += QLatin1Char('.') + suffix;
    QString error;
    const bool ok = suffix == QLatin1String("csv") ? exportCsv(path, &error) : exportImage(path);
    if (!ok) QMessageBox::warning(this, tr("Export failed"), error.isEmpty() ? tr("%1: cannot write the file").arg(path) : error);
}

} // namespace snapid::widgets
