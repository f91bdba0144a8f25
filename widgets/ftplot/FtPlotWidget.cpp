// SPDX-License-Identifier: Apache-2.0
#include "ftplot/FtPlotWidget.h"

#include "common/ChannelText.h"
#include "common/PhaseText.h"
#include "common/TrialSelection.h"

#include "method/Channel.h"
#include "method/Dataset.h"

#include <QAction>
#include <QFontMetricsF>
#include <QSettings>

#include <algorithm>
#include <limits>

namespace snapid::widgets {

namespace {

constexpr int kFrameIntervalMs = 33; // ~30 Hz: the repaint cap while streaming
/// The gap between stacked panels: a text line, so that the lowest tick label of one and the
/// highest of the next never run together.
double panelGap(const QFontMetricsF& fm) { return std::max(8.0, fm.height()); }
const char* const kSettingsGroup = "views/ftplot";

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

void FtPlotWidget::appendSamples(const std::vector<protocol::SensorSample>& samples) {
    if (samples.empty()) return;
    for (const protocol::SensorSample& s : samples) _buffer.append(s);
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

void FtPlotWidget::markPhaseStart(Phase phase, double sensorTime_s) {
    _markers.push_back({_buffer.plotTime_s(sensorTime_s), phase});
    _dirty = true;
    if (!_frameTimer.isActive()) _frameTimer.start();
}

QVector<MarkerLine> FtPlotWidget::markerLines() const {
    QVector<MarkerLine> lines;
    for (const PhaseMarker& marker : _markers) {
        lines.push_back({marker.t_s, phaseLabelText(marker.phase), false});
        if (marker.phase == Phase::Assembly && _tSpan_s > 0)
            lines.push_back({marker.t_s + _tSpan_s, tSpanText(), true});
    }
    std::stable_sort(lines.begin(), lines.end(), [](const MarkerLine& a, const MarkerLine& b) { return a.t_s < b.t_s; });
    return lines;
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
    if (dataset) appendTrials(*dataset, 0);
    update();
}

void FtPlotWidget::appendTrials(const Dataset& dataset, std::size_t first) {
    for (std::size_t i = first; i < dataset.trials.size(); ++i) {
        const Trial& t = dataset.trials[i];
        TrialCurves curves;
        curves.state = t.state;
        curves.phases = t.phases;
        _trials.insert(QString::fromStdString(t.id), std::move(curves));
    }
    // Only an overlay can show them (a selected trial that was not in the dataset before).
    if (_mode == Mode::Overlay) update();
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
            if (const TrialCurves* t = overlayTrial(id)) longest = std::max(longest, t->phases.at(_overlayPhase).durationSeconds());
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
            const TrialCurves* it = overlayTrial(id);
            if (!it) continue;
            const Profile& prof = it->phases.at(_overlayPhase);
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

const FtPlotWidget::TrialCurves* FtPlotWidget::overlayTrial(const QString& id) const {
    const auto it = _trials.constFind(id);
    return it != _trials.constEnd() && it->phases.count(_overlayPhase) ? &*it : nullptr;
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

QString FtPlotWidget::panelTitle(const QVector<int>& channels) const {
    if (channels.size() == 1) return tr("%1 [%2]").arg(channelLabelText(channels.front()), channelUnitText(channels.front()));
    if (!channels.isEmpty() && channels.front() < 3) return tr("Force [N]");
    return tr("Torque [N m]");
}

AxisStyle FtPlotWidget::panelAxisStyle(int panel, const QSize& size) const {
    const int n = panelCount();
    AxisStyle style;
    style.xLabel = tr("t [s]");
    style.yLabel = panelAxisTitle(panel, size);
    style.xTickLabels = panel == n - 1;
    style.maxYTicks = n > 3 ? 3 : 5;
    return style;
}

QRectF FtPlotWidget::panelRect(int panel, const QSize& size) const {
    return panelRect(panel, size, legendRect(size).height());
}

QRectF FtPlotWidget::panelRect(int panel, const QSize& size, double legendHeight) const {
    const QVector<QVector<int>> all = panels();
    if (panel < 0 || panel >= all.size()) return {};
    const QFontMetricsF fm(font());
    AxisStyle style;
    style.xLabel = tr("t [s]");
    style.yLabel = panelTitle(all[panel]);
    const QMarginsF inner = axisMargins(fm, style);
    const double top = legendHeight + 2;
    const int n = static_cast<int>(all.size());
    const double gap = panelGap(fm);
    const double available = size.height() - top - inner.bottom() - gap * (n - 1) - inner.top();
    const double h = std::max(10.0, available / n);
    const double y = top + inner.top() + panel * (h + gap);
    return QRectF(inner.left(), y, std::max(10.0, size.width() - inner.left() - inner.right()), h);
}

PlotMapping FtPlotWidget::panelMapping(int panel, QSize size) const {
    if (!size.isValid()) size = this->size();
    const QRectF rect = panelRect(panel, size);
    if (rect.isNull()) return {};
    const auto [t0, t1] = visibleTimeRange();
    auto [v0, v1] = visibleValueRange(panel);
    // The marker labels' rows at the top are kept free of curves: the values map below them.
    int rows = 0;
    layoutMarkerLabels(rect, t0, t1, &rows);
    if (rows > 0) {
        const double band = rows * QFontMetricsF(font()).height() + 2;
        v1 += (v1 - v0) * band / (rect.height() - band);
    }
    return PlotMapping(rect, t0, t1, v0, v1);
}

std::vector<AxisLabel> FtPlotWidget::panelAxisLabels(int panel, QSize size) const {
    if (!size.isValid()) size = this->size();
    if (panel < 0 || panel >= panelCount()) return {};
    return axisLabels(QFontMetricsF(font()), panelMapping(panel, size), panelAxisStyle(panel, size));
}

QVector<PlotLabel> FtPlotWidget::markerLabels(int panel, QSize size) const {
    if (!size.isValid()) size = this->size();
    const QRectF rect = panelRect(panel, size);
    if (rect.isNull()) return {};
    const auto [t0, t1] = visibleTimeRange();
    return layoutMarkerLabels(rect, t0, t1);
}

int FtPlotWidget::panelAt(const QPointF& pos) const {
    for (int p = 0; p < panelCount(); ++p) {
        const QRectF r = panelMapping(p).pixels();
        const double gap = panelGap(QFontMetricsF(font()));
        if (pos.y() >= r.top() - gap / 2 && pos.y() <= r.bottom() + gap / 2) return p;
    }
    return -1;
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
    settings.setValue(QStringLiteral("overlay_phase"), phaseKeyText(_overlayPhase));
}

} // namespace snapid::widgets
