// SPDX-License-Identifier: Apache-2.0
// The score scatter: a tree node's training trials in fPCA scores (PC1 vs PC2) of one component,
// coloured by state, over the node SVM's decision regions (the sides the model's walk sends trials
// to); or all six components side by side.
#pragma once

#include "scorescatter/ComponentScatter.h"
#include "scorescatter/GrowingTrainingData.h"

#include "common/PlotAxis.h"

#include "method/Dataset.h"
#include "method/Model.h"
#include "method/Phase.h"

#include <QFutureWatcher>
#include <QHash>
#include <QImage>
#include <QPointer>
#include <QSet>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>

class QRubberBand;

namespace snapid::widgets {

class TrialSelection;

/// QPainter view of nodeScatter() (core/method/NodeScatter.h).
///
/// setModel() copies the model and the training dataset; appendTrials() copies only the trials a
/// live collection added; setNode() (the tree editor's selection) and setComponent() choose what
/// is shown. The scatters are computed on a worker thread
/// (QtConcurrent) with a "computing…" overlay, cached per node and component, and the shaded
/// regions are an image made once per result. Hover shows a trial's id, offset and state; a
/// click selects it in the shared TrialSelection; a rubber band asks to exclude the trials inside
/// (excludeRequested); excluded trials are drawn hollow. The current trial (TrialSelection's, or
/// one given with setCurrentTrial()) is drawn as a diamond with its score, decision value and
/// probability.
class ScoreScatterWidget : public QWidget {
    Q_OBJECT
public:
    explicit ScoreScatterWidget(QWidget* parent = nullptr);
    ~ScoreScatterWidget() override;

    /// Copies `model` and `training` (the data it was trained on; nullptr clears both).
    void setModel(const snapid::Model* model, const snapid::Dataset* training);
    /// The training dataset grew by its trials from `first` on: only they are copied (the model is
    /// kept), and the shown scatter is computed again from the curves read before and those of the
    /// new trials (GrowingTrainingData.h), equal to what setModel() with the whole dataset gives.
    /// Another dataset (not the one given, grown) is taken whole, as setModel() does.
    void appendTrials(const snapid::Dataset& training, std::size_t first);
    void setNode(snapid::Phase phase, int nodeId);
    snapid::Phase phase() const { return _phase; }
    int nodeId() const { return _nodeId; }
    /// The component shown in single mode (0..5, Fx..Tz); defaults to the node's split component.
    void setComponent(int component);
    int component() const { return _component; }
    /// All six components of the node in a 3 x 2 grid (the paper's figure of scores).
    void setSmallMultiples(bool on);
    bool smallMultiples() const { return _smallMultiples; }
    void setShowRegions(bool on);
    bool showRegions() const { return _showRegions; }

    void setSelection(TrialSelection* selection);
    void setExcludedTrials(const QSet<QString>& trialIds);
    /// The current trial, scored through each shown component's fPCA.
    void setCurrentTrial(const snapid::Trial& trial);
    /// The trial `trialId` of the training dataset (empty or unknown clears the point).
    void setCurrentTrial(const QString& trialId);
    void clearCurrentTrial();

    /// True from the start of a computation until its result is shown (or dropped).
    bool isComputing() const { return _computing || _pendingCompute; }
    /// The scatter of `component` when computed for the current node, else nullptr.
    const ComponentScatter* scatter(int component) const;
    /// The components drawn, in panel order.
    QVector<int> shownComponents() const;
    /// Where panel `index` (see shownComponents()) maps scores to pixels at `size` (default: own).
    PlotMapping panelMapping(int index, QSize size = {}) const;
    /// The ticks of panel `index`'s x (Qt::Horizontal) or y axis at `size`: as dense as their
    /// labels allow without touching (FittedAxisTicks.h).
    AxisTicks panelTicks(int index, Qt::Orientation axis, QSize size = {}) const;
    /// Where those ticks' labels are drawn.
    std::vector<QRectF> tickLabelRects(int index, Qt::Orientation axis, QSize size = {}) const;
    /// Pixel position of a training trial in panel `index`.
    std::optional<QPointF> pointPosition(const QString& trialId, int index = 0) const;
    /// The title as drawn at `size` (default: own): the node's whole title, the compact one, that
    /// on two lines ("\n"), its second line cut with "…" only when even two do not hold it.
    QString shownTitle(QSize size = {}) const;
    /// "PC1 (62 %)" for `component`'s axis `axis` (0 or 1).
    QString axisLabel(int component, int axis) const;

    struct CurrentPoint {
        QString trialId;
        Eigen::VectorXd scores;                   ///< in the component's fPCA
        std::optional<double> decisionValue;      ///< on the split component
        std::optional<double> probability;        ///< P(positive side)
    };
    /// The current trial's point in `component`, when one is set and could be scored.
    std::optional<CurrentPoint> currentPoint(int component) const;

    static QColor positiveSideColor() { return QColor(70, 130, 220); }
    static QColor negativeSideColor() { return QColor(235, 150, 60); }

    bool exportImage(const QString& path);
    void render(QPainter& painter, const QSize& size) const;
    QSize sizeHint() const override { return {760, 560}; }
    QSize minimumSizeHint() const override { return {300, 200}; } // as low as the F/T plot beside it

signals:
    void excludeRequested(const QStringList& trialIds);
    void trialClicked(const QString& trialId);
    /// A computation finished and the view shows its result.
    void scatterReady();
    void componentChanged(int component);

public slots:
    void retranslateUi();

protected:
    void paintEvent(QPaintEvent* event) override;
    bool event(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    static constexpr const char* kSettingsGroup = "views/scorescatter";
    static constexpr double kPointRadius_px = 4.0;
    static constexpr double kHitRadius_px = 7.0;
    static constexpr double kLegendWidth_px = 190.0;
    /// A plot narrower than this beside the legend takes the compact legend (state numbers, the
    /// sides' sets, the boundary and margins), and without any when even that leaves it narrower:
    /// a plot of a few pixels shows nothing (the hover still names each trial's state).
    static constexpr double kMinPlotWidthBesideLegend_px = 120.0;
    /// "{1, 2}"; `ranges`: three or more consecutive states as one, "{2–9}"
    static QString stateSetLabel(const std::vector<int>& states, bool ranges = false);
    struct Computed {
        int generation = 0;
        snapid::Phase phase = snapid::Phase::Assembly;
        int nodeId = 0;
        PhaseCurves data;
        std::map<int, std::shared_ptr<const ComponentScatter>> scatters;
        QString error;
    };
    struct TrialInfo {
        std::optional<snapid::Offset> offset;
        std::optional<int> state;
        const snapid::Trial* trial = nullptr; ///< in _given or _appended
    };
    struct Hit {
        int panel = -1;
        int point = -1;
    };

    const snapid::TreeNode* currentNode() const;
    std::size_t trialCount() const { return _given ? _given->trials.size() + _appended.size() : 0; }
    /// The scatter of `component` is shown and of every trial given and appended.
    bool isCurrent(int component) const;
    /// A shown component's scatter is not current (and the node has one).
    bool lacksScatter() const;
    void addTrialInfo(const snapid::Trial& trial);
    /// Drops every result of the previous documents and computes the current node's again.
    void recompute();
    void scheduleCompute();
    void startCompute();
    void onComputed();
    void rescoreCurrent();
    QImage regionImage(const ComponentScatter& s) const;
    QRectF panelRect(int index, const QSize& size) const;
    /// The title's lines and the space under them: where the legend and the panels start.
    double titleHeight(QSize size) const;
    /// kLegendWidth_px, the compact legend's width (< kLegendWidth_px), or 0 (no legend) at `size`.
    double legendWidth(const QSize& size) const;
    QRectF legendRect(const QSize& size) const; ///< empty without a legend
    Hit hitTest(const QPointF& pos) const;
    int panelAt(const QPointF& pos) const;
    /// The node in a line; `compact` leaves out the accuracy and the trial count (narrow docks).
    QString nodeTitle(bool compact = false) const;
    void drawPanel(QPainter& painter, int index, const QSize& size) const;
    void drawRegionImage(QPainter& painter, const PlotMapping& m, int component, const ComponentScatter& s) const;
    void drawPanelTitle(QPainter& painter, const PlotMapping& m, int component, const ComponentScatter* s) const;
    void drawBoundaries(QPainter& painter, const PlotMapping& m, const ComponentScatter& s) const;
    void drawPoints(QPainter& painter, const PlotMapping& m, const ComponentScatter& s) const;
    void drawCurrentPoint(QPainter& painter, const PlotMapping& m, int component) const;
    /// The legend in `rect`: the compact one when `rect` is narrower than kLegendWidth_px.
    void drawLegend(QPainter& painter, const QRectF& rect) const;
    void loadSettings();
    void saveSettings() const;
    void exportWithDialog(const QString& suffix);

    std::shared_ptr<const snapid::Model> _model;
    std::shared_ptr<const snapid::Dataset> _given; ///< setModel()'s copy; null: no training data
    std::vector<std::shared_ptr<const snapid::Trial>> _appended; ///< appendTrials()' copies, in order
    QHash<QString, TrialInfo> _trialInfo;
    std::map<snapid::Phase, PhaseCurves> _dataByPhase;
    snapid::Phase _phase = snapid::Phase::Assembly;
    int _nodeId = 0;
    int _component = -1; ///< -1: the node's split component
    bool _smallMultiples = false;
    bool _showRegions = true;

    // Results for the current node, per component, and their region images.
    std::map<int, std::shared_ptr<const ComponentScatter>> _scatters;
    std::map<int, std::size_t> _scatterTrials; ///< the trials each of _scatters was computed on
    std::map<int, QImage> _regionImages;
    QString _error;
    int _generation = 0;
    bool _pendingCompute = false;
    bool _computing = false; ///< a worker runs and its result has not been taken yet
    QFutureWatcher<Computed> _watcher;

    QPointer<TrialSelection> _selection;
    QSet<QString> _excluded;
    std::optional<snapid::Trial> _currentTrial;
    std::map<int, CurrentPoint> _currentPoints;
    QString _currentError;

    QRubberBand* _rubberBand = nullptr;
    QPoint _pressPos;
    int _pressPanel = -1;
    bool _dragging = false;
};

} // namespace snapid::widgets
