// SPDX-License-Identifier: Apache-2.0
// The live force/torque plot: six channels streaming from the cell, or the selected trials of a
// dataset overlaid by state and aligned at phase start (the paper's profile figures).
#pragma once

#include "common/PlotAxis.h"
#include "ftplot/SampleBuffer.h"

#include "protocol/SensorSample.h"
#include "method/Phase.h"
#include "method/Profile.h"

#include <QColor>
#include <QHash>
#include <QPointer>
#include <QSet>
#include <QStringList>
#include <QTimer>
#include <QVector>
#include <QWidget>

#include <array>
#include <map>
#include <optional>
#include <vector>

class QAction;
class QRubberBand;

namespace snapid {
struct Dataset;
}

namespace snapid::widgets {

class TrialSelection;

/// A vertical line on the live time axis where a phase started.
struct PhaseMarker {
    double t_s = 0.0;                  ///< plot time (SampleBuffer's axis)
    snapid::Phase phase = snapid::Phase::Assembly;
};

/// A line the live plot draws over its curves: a phase's start or the assembly's t_span cut-off.
struct MarkerLine {
    double t_s = 0.0;   ///< plot time
    QString label;      ///< "assembly", "probe_px", ..., or "t_span 2 s"
    bool tSpan = false; ///< the cut-off (red), else a phase start (grey)
};

/// A text the plot writes in or above its panels and where: the painter draws from these, and the
/// tests check that none is cut, covers another or lies on a curve.
struct PlotLabel {
    QRectF rect;  ///< the text's box (a marker's: its white background, 2 px wider on each side)
    QString text;
    QColor color; ///< a marker's text colour; a legend entry's line colour (the status: invalid)
};

/// QPainter plot of the six F/T channels (Fx Fy Fz in N, Tx Ty Tz in N m).
///
/// Live mode: appendSamples() feeds a ring buffer sized in seconds; a timer repaints at most
/// ~30 times a second, never per sample; long buffers are drawn min/max-decimated per pixel
/// column. Overlay mode: the trials chosen with setOverlayTrials() (or the shared
/// TrialSelection) drawn together, one strip per channel, coloured by stateColor().
/// Controls: wheel zooms time around the cursor (Ctrl+wheel: the value axis), left drag zooms to a
/// rectangle, Shift+drag or middle drag pans, double-click or A autoscales, Space pauses,
/// 1..6 toggle the channels; the context menu holds every action and the exports.
class FtPlotWidget : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Live, Overlay };
    enum class PanelLayout { ForcesAndTorques, SixStrips };

    explicit FtPlotWidget(QWidget* parent = nullptr);
    ~FtPlotWidget() override;

    // --- live data -------------------------------------------------------------------------
    /// Appends samples (GUI thread). Only marks the view dirty: the frame timer repaints.
    void appendSamples(const std::vector<snapid::protocol::SensorSample>& samples);
    void clearSamples();
    const SampleBuffer& buffer() const { return _buffer; }
    void setBufferSeconds(double seconds);
    double bufferSeconds() const { return _buffer.capacitySeconds(); }
    /// Width of the live time window (s).
    void setTimeWindowSeconds(double seconds);
    double timeWindowSeconds() const { return _window_s; }
    void setPhaseMarkers(const QVector<PhaseMarker>& markers);
    /// Marks the start of `phase` at the newest sample's time (call when the phase starts).
    void addPhaseMarker(snapid::Phase phase);
    /// Marks the start of `phase` at `sensorTime_s` on the sensor's clock (as the samples' t_s),
    /// as the phase begins: the line (and t_span after an assembly start) shows while it streams.
    void markPhaseStart(snapid::Phase phase, double sensorTime_s);
    const QVector<PhaseMarker>& phaseMarkers() const { return _markers; }
    /// The lines the live view draws for the markers (phase starts, t_span after each assembly
    /// start), with their labels, in time order.
    QVector<MarkerLine> markerLines() const;
    /// The assembly cut-off: drawn t_span after each assembly marker (live) or at t_span (overlay);
    /// 0 hides it.
    void setTSpan(double tSpanSeconds);
    double tSpan() const { return _tSpan_s; }

    // --- overlay of recorded trials -----------------------------------------------------------
    /// Copies the trials of `dataset` (nullptr clears) as the source of overlays.
    void setDataset(const snapid::Dataset* dataset);
    /// Copies the trials of `dataset` from `first` on as well (the dataset grew by them).
    void appendTrials(const snapid::Dataset& dataset, std::size_t first);
    void setOverlayTrials(const QStringList& trialIds);
    void setOverlayTrials(const snapid::Dataset* dataset, const QStringList& trialIds);
    const QStringList& overlayTrials() const { return _overlayIds; }
    void setOverlayPhase(snapid::Phase phase);
    snapid::Phase overlayPhase() const { return _overlayPhase; }
    /// Follows the shared selection: its selected trials are the overlay, its current one is
    /// drawn on top, thicker.
    void setSelection(TrialSelection* selection);
    void setExcludedTrials(const QSet<QString>& trialIds);

    // --- view ---------------------------------------------------------------------------------
    void setMode(Mode mode);
    Mode mode() const { return _mode; }
    void setPanelLayout(PanelLayout layout);
    PanelLayout panelLayout() const { return _layout; }
    void setChannelVisible(int channel, bool visible);
    bool isChannelVisible(int channel) const { return _visible[static_cast<size_t>(channel)]; }
    /// Freezes the view; samples keep arriving into the buffer.
    void setPaused(bool paused);
    bool isPaused() const { return _paused; }
    /// Values fitted to the visible data, time back to the live window (or the whole overlay).
    void autoscale();
    /// Fixed time range (pauses the live view: a zoomed view does not scroll away).
    void setTimeRange(double t0_s, double t1_s);
    void zoomTime(double factor, double anchor_s);
    void panTime(double dt_s);
    void setValueRange(int panel, double lo, double hi);
    std::pair<double, double> visibleTimeRange() const;
    std::pair<double, double> visibleValueRange(int panel) const;

    int panelCount() const { return static_cast<int>(panels().size()); }
    QVector<int> panelChannels(int panel) const { return panels().value(panel); }
    /// Where `panel` maps data to pixels in a widget of `size` (default: the widget's own).
    PlotMapping panelMapping(int panel, QSize size = {}) const;
    /// The y-axis title `panel` shows in a widget of `size`: without its unit when the strip is
    /// too short for the whole title (one channel: the channel's label).
    QString panelAxisTitle(int panel, QSize size = {}) const;
    /// The marker labels of `panel` in a widget of `size`, where they are drawn: at the top of the
    /// panel, one row lower when they would cover another's, in a band its curves are kept out of
    /// (panelMapping() maps the values below it).
    QVector<PlotLabel> markerLabels(int panel, QSize size = {}) const;
    /// The tick values and titles of `panel`'s axes in a widget of `size`, where they are drawn.
    std::vector<AxisLabel> panelAxisLabels(int panel, QSize size = {}) const;
    /// The legend's texts in a widget of `size`: an entry per channel (live) or state (overlay),
    /// then the status; on more rows when one is too narrow, the status shortened, never cut.
    QVector<PlotLabel> legendLabels(QSize size = {}) const;
    static QColor channelColor(int channel);
    int repaintIntervalMs() const { return _frameTimer.interval(); }

    /// PNG or SVG by suffix, at the widget's size.
    bool exportImage(const QString& path);
    /// The visible data as CSV (header with units). Live: t and the visible channels; overlay:
    /// one row per sample of each overlaid trial, written atomically (an existing file is
    /// replaced whole or kept). Fills `error` on failure.
    bool exportCsv(const QString& path, QString* error = nullptr) const;
    /// Paints the whole view at `size` (the screen, the exports and the benchmark use it).
    void render(QPainter& painter, const QSize& size) const;

    QSize sizeHint() const override { return {900, 520}; }
    QSize minimumSizeHint() const override { return {320, 200}; }

signals:
    void pausedChanged(bool paused);
    void modeChanged(snapid::widgets::FtPlotWidget::Mode mode);

public slots:
    void retranslateUi();

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    bool writeCsv(QIODevice& file) const;
    struct TrialCurves {
        std::optional<int> state;
        std::map<snapid::Phase, snapid::Profile> phases;
    };

    /// The trial `id` when it has the overlay phase.
    const TrialCurves* overlayTrial(const QString& id) const;
    QVector<QVector<int>> panels() const;
    /// The legend's band along the top: as many rows as its entries need at `size`'s width.
    QRectF legendRect(const QSize& size) const;
    /// The legend's texts in a widget `width` wide, with an entry for the t_span line when
    /// `tSpanEntry`; `rows` gets the rows they take.
    QVector<PlotLabel> layoutLegend(int width, bool tSpanEntry, int* rows = nullptr) const;
    /// True when the overlay's t_span line shows but its strips are too short for its label: the
    /// legend names it instead.
    bool legendNamesTSpan(const QSize& size) const;
    /// The panel rectangle of `panel` in a widget of `size` (before any value mapping), below a
    /// legend `legendHeight` high (default: legendRect()'s).
    QRectF panelRect(int panel, const QSize& size) const;
    QRectF panelRect(int panel, const QSize& size, double legendHeight) const;
    AxisStyle panelAxisStyle(int panel, const QSize& size) const;
    QString tSpanText() const;
    /// The lines drawn over the curves in this mode: live, markerLines(); overlay, t_span.
    QVector<MarkerLine> shownMarkerLines() const;
    /// The labels of shownMarkerLines() in `rect` over times [t0, t1]; `rows` gets the text rows used.
    QVector<PlotLabel> layoutMarkerLabels(const QRectF& rect, double t0, double t1, int* rows = nullptr) const;
    void drawMarkers(QPainter& painter, const PlotMapping& mapping, const QVector<PlotLabel>& labels) const;
    std::pair<double, double> autoValueRange(const QVector<int>& channels, double t0, double t1) const;
    int panelAt(const QPointF& pos) const;
    void onFrameTimer();
    void followSelection();
    void createActions();
    void loadSettings();
    void saveSettings() const;
    void exportWithDialog(const QString& suffix);
    void drawLive(QPainter& painter, const PlotMapping& mapping, const QVector<int>& channels) const;
    void drawOverlay(QPainter& painter, const PlotMapping& mapping, int channel) const;
    void drawLegend(QPainter& painter, const QSize& size) const;
    QString panelTitle(const QVector<int>& channels) const;

    SampleBuffer _buffer;
    double _window_s = 10.0;
    QVector<PhaseMarker> _markers;
    double _tSpan_s = 0.0;

    QHash<QString, TrialCurves> _trials;
    QStringList _overlayIds;
    snapid::Phase _overlayPhase = snapid::Phase::Assembly;
    QSet<QString> _excluded;
    QPointer<TrialSelection> _selection;

    Mode _mode = Mode::Live;
    PanelLayout _layout = PanelLayout::ForcesAndTorques;
    std::array<bool, 6> _visible{true, true, true, true, true, true};
    bool _paused = false;
    double _pausedEnd_s = 0.0;
    std::optional<std::pair<double, double>> _timeRange;            ///< manual zoom/pan
    QHash<int, std::pair<double, double>> _valueRanges;             ///< manual, per panel

    QTimer _frameTimer;
    bool _dirty = false;

    // Mouse interaction.
    QRubberBand* _rubberBand = nullptr;
    QPoint _pressPos;
    bool _panning = false;
    std::pair<double, double> _panStartRange;
    int _pressPanel = -1;

    QAction* _pauseAction = nullptr;
    QAction* _autoscaleAction = nullptr;
    QAction* _overlayAction = nullptr;
    QAction* _stripsAction = nullptr;
    std::array<QAction*, 6> _channelActions{};
    QAction* _exportPngAction = nullptr;
    QAction* _exportSvgAction = nullptr;
    QAction* _exportCsvAction = nullptr;
};

} // namespace snapid::widgets
