// SPDX-License-Identifier: Apache-2.0
// The score scatter on a model trained on synthetic data: decision regions on the sides the
// model's walk sends trials to (the sign, or the probability where tst_node_walk's draw needs it), selection by click, exclusion by rubber band, the current trial's score, the exports.
#include "scorescatter/ContourLines.h"
#include "scorescatter/FittedAxisTicks.h"
#include "scorescatter/ScoreScatterWidget.h"

#include "common/StateColors.h"
#include "common/TrialSelection.h"

#include "method/AllocatorTuning.h"
#include "method/State.h"
#include "method/Trainer.h"
#include "method/Identifier.h"
#include "LabelledSets.h"
#include "SyntheticData.h"

#include <QApplication>
#include <QFile>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QToolTip>
#include <QImage>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace snapid;
using namespace snapid::widgets;

namespace {

// States whose information sits in known channels: Fz tells 1 from the rest, Fx 2 from {3, 4},
// Tz 3 from 4, so the root splits on Fz.
std::array<double, 6> knownAmplitudes(int state) {
    std::array<double, 6> a{0, 0, 10, 0, 0, 0};
    if (state == 1) a[2] = 25;
    if (state == 2) a[0] = 4;
    if (state == 3) a[5] = 0.15;
    if (state == 4) a[5] = -0.15;
    return a;
}

testing::SyntheticSpec spec(uint64_t seed) {
    testing::SyntheticSpec s;
    s.states = {1, 2, 3, 4};
    s.trialsPerState = 10;
    s.probing = false;
    s.seed = seed;
    s.amplitudeSpread = 0.05;
    s.amplitudeJitter = {1.2, 0.3, 5.0, 0.01, 0.01, 0.06}; // wide in Fz: the regions get room
    return s;
}

/// Empty when the label rectangles (in axis order) keep `gap` pixels between neighbours, else
/// the first pair that comes closer.
QString touchingLabels(const std::vector<QRectF>& rects, Qt::Orientation axis, double gap) {
    for (std::size_t i = 1; i < rects.size(); ++i) {
        const QRectF& a = rects[i - 1];
        const QRectF& b = rects[i];
        // x labels go left to right; y labels bottom to top (the larger value higher up).
        const double room = axis == Qt::Horizontal ? b.left() - a.right() : a.top() - b.bottom();
        if (room < gap - 1e-9)
            return QStringLiteral("labels %1 and %2 are %3 px apart").arg(i - 1).arg(i).arg(room, 0, 'f', 1);
    }
    return {};
}

/// Empty when `a` and `b` hold the same points, fit, classifier regions and level lines (exactly:
/// appending must give what the whole dataset gives), else the first field that differs.
QString firstDifference(const ComponentScatter& a, const ComponentScatter& b) {
    if (a.trialIds != b.trialIds) return QStringLiteral("trial ids");
    if (a.states != b.states || a.labels != b.labels) return QStringLiteral("states or sides");
    if (a.scores != b.scores) return QStringLiteral("scores");
    if (a.explainedRatio != b.explainedRatio || a.fpca.mean != b.fpca.mean || a.fpca.projection != b.fpca.projection)
        return QStringLiteral("fPCA");
    if (a.isSplitComponent != b.isSplitComponent || a.isSupportVector != b.isSupportVector)
        return QStringLiteral("split component or support vectors");
    if (a.x0 != b.x0 || a.x1 != b.x1 || a.y0 != b.y0 || a.y1 != b.y1) return QStringLiteral("view range");
    if (a.decisionGrid != b.decisionGrid) return QStringLiteral("decision grid");
    if (a.boundary != b.boundary || a.margins != b.margins) return QStringLiteral("level lines");
    return {};
}

void waitReady(ScoreScatterWidget& w) {
    QTRY_VERIFY_WITH_TIMEOUT(!w.isComputing(), 15000);
    QVERIFY(w.scatter(w.shownComponents().front()) != nullptr);
}

// A shaded pixel of panel 0's regions, sampled every 9 px away from the training points (14 px).
struct RegionPixel {
    QPointF pixel;
    bool looksPositive = false; ///< blue (the positive side) rather than orange
};

std::vector<RegionPixel> regionPixels(ScoreScatterWidget& view, const ComponentScatter& s) {
    const QImage image = view.grab().toImage();
    const PlotMapping m = view.panelMapping(0);
    std::vector<RegionPixel> out;
    for (double py = m.pixels().top() + 6; py < m.pixels().bottom() - 6; py += 9) {
        for (double px = m.pixels().left() + 6; px < m.pixels().right() - 6; px += 9) {
            bool nearPoint = false;
            for (int i = 0; i < s.pointCount() && !nearPoint; ++i)
                nearPoint = QLineF(m.toPixel(s.pc1(i), s.pc2(i)), QPointF(px, py)).length() < 14;
            if (nearPoint) continue;
            const QColor c = image.pixelColor(QPointF(px, py).toPoint());
            const bool looksPositive = c.blue() > c.red() + 20;
            if (looksPositive || c.red() > c.blue() + 20) out.push_back({QPointF(px, py), looksPositive});
        }
    }
    return out;
}

} // namespace

class TestScoreScatter : public QObject {
    Q_OBJECT
    Dataset _training;
    Model _model;

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SnapID-tests"));
        tuneAllocatorForTraining();
        _training = testing::syntheticDataset(spec(5), knownAmplitudes);
        TrainingSettings settings;
        // The paper's fixed settings (p = 2 at every node): the region test samples the root's
        // classifier on the PC1-PC2 plane; the search may choose p = 1 there.
        settings.search = false;
        _model = trainModel(_training, settings);
        QVERIFY(_model.phase(Phase::Assembly));
        QVERIFY(!_model.phase(Phase::Assembly)->tree.root().isLeaf());
    }
    void init() { QSettings().clear(); }

    void contourOfAPlaneIsAStraightLine() {
        Eigen::MatrixXd grid(5, 7); // f = x - 0.3 on [0, 1] x [0, 1]
        for (int r = 0; r < 5; ++r)
            for (int c = 0; c < 7; ++c) grid(r, c) = c / 6.0 - 0.3;
        const auto segments = contourSegments(grid, 0, 1, 0, 1, 0.0);
        QCOMPARE(int(segments.size()), 4);
        for (const QLineF& l : segments) {
            QVERIFY(std::abs(l.x1() - 0.3) < 1e-12 && std::abs(l.x2() - 0.3) < 1e-12);
        }
    }

    void regionsFollowTheClassifiersSign() {
        ScoreScatterWidget view;
        view.resize(800, 600);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        QVERIFY(view.isComputing()); // off the GUI thread
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        waitReady(view);
        const TreeNode& root = _model.phase(Phase::Assembly)->tree.root();
        QCOMPARE(view.shownComponents(), QVector<int>{root.component});
        const ComponentScatter* s = view.scatter(root.component);
        QVERIFY(s->isSplitComponent);
        QCOMPARE(s->pointCount(), 40);
        QVERIFY(view.axisLabel(root.component, 0).contains(QRegularExpression(QStringLiteral("^PC1 \\(\\d+ %\\)$"))));
        QVERIFY(std::count(s->isSupportVector.begin(), s->isSupportVector.end(), true) > 0);

        const PlotMapping m = view.panelMapping(0);
        int positive = 0, negative = 0, agree = 0;
        for (const RegionPixel& p : regionPixels(view, *s)) {
            Eigen::VectorXd x(2);
            x << m.toDataX(p.pixel.x()), m.toDataY(p.pixel.y());
            const double f = root.classifier.decisionValue(x); // the model's own classifier
            if (std::abs(f) < 0.25 || std::abs(std::abs(f) - 1.0) < 0.25) continue; // boundary and margin lines
            (f > 0 ? positive : negative)++;
            agree += (f > 0) == p.looksPositive;
        }
        QVERIFY2(positive > 20 && negative > 20, qPrintable(QStringLiteral("%1 %2").arg(positive).arg(negative)));
        QVERIFY2(agree >= 0.98 * (positive + negative),
                 qPrintable(QStringLiteral("%1 of %2").arg(agree).arg(positive + negative)));
    }

    // tst_node_walk's 3-state ladder draw 27 (method.md 14.4): its root's held-out decisions do
    // not separate its trials, so the default walk (sign-else-probability) sends them by the root
    // sigmoid's side of P = 1/2, not by the decision value's sign. The regions, the boundary and
    // the legend follow the walk (core walkScore), and the walk and the sign disagree on part of
    // the view: the test fails on regions drawn by the sign.
    void regionsFollowTheWalkWhereTheNodeIsWalkedByProbability() {
        const Dataset training = testing::ladderReplicaTrain(27);
        TrainingSettings settings; // as tst_node_walk: `snapid train --t-span 0.38`, the default walk
        settings.tSpanSeconds = testing::shapeDurationSeconds(testing::ladderReplicaShape(27));
        QCOMPARE(settings.walk, NodeWalk::SignElseProbability);
        TrainingControl control;
        control.threads = 2;
        const Model model = trainModel(training, settings, control);
        const PhaseModel& pm = *model.phase(Phase::Assembly);
        const TreeNode& root = pm.tree.root();
        QVERIFY(walksByProbability(root, treeWalk(pm)));

        ScoreScatterWidget view;
        view.resize(800, 600);
        view.setModel(&model, &training);
        view.setNode(Phase::Assembly, 0);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        waitReady(view);
        const ComponentScatter* s = view.scatter(root.component);
        QVERIFY(s->isSplitComponent && s->walkedByProbability);
        QCOMPARE(s->classifier->featureCount(), 2);
        const auto walkAt = [&](double x, double y) {
            Eigen::VectorXd v(2);
            v << x, y;
            const double f = root.classifier.decisionValue(v);
            return std::pair{f, walkScore(root, f, treeWalk(pm))};
        };
        // The boundary drawn is the walk's (P = 1/2), not f = 0.
        QVERIFY(!s->boundary.empty());
        for (const QLineF& l : s->boundary) {
            const auto [f, w] = walkAt(l.x1(), l.y1());
            const double p = root.classifier.sigmoid.probability(f);
            QVERIFY2(std::abs(w) < 0.02 * (1.0 + std::abs(f)) && std::abs(p - 0.5) < 0.01,
                     qPrintable(QStringLiteral("f %1, walk %2, P %3").arg(f).arg(w).arg(p)));
        }

        const PlotMapping m = view.panelMapping(0);
        int counted = 0, agree = 0, signDisagrees = 0;
        for (const RegionPixel& p : regionPixels(view, *s)) {
            const auto [f, w] = walkAt(m.toDataX(p.pixel.x()), m.toDataY(p.pixel.y()));
            // Away from the lines: the same side of the boundary and the margins 5 px around.
            bool nearLine = false;
            for (const QPointF d : {QPointF(5, 0), QPointF(-5, 0), QPointF(0, 5), QPointF(0, -5)}) {
                const auto [fn, wn] = walkAt(m.toDataX(p.pixel.x() + d.x()), m.toDataY(p.pixel.y() + d.y()));
                nearLine = nearLine || (wn > 0) != (w > 0) || (std::abs(fn) > 1) != (std::abs(f) > 1);
            }
            if (nearLine) continue;
            ++counted;
            agree += (w > 0) == p.looksPositive;
            signDisagrees += (f > 0) != (w > 0);
        }
        const QString counts = QStringLiteral("%1 agree of %2, sign disagrees with the walk at %3").arg(agree).arg(counted).arg(signDisagrees);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(signDisagrees > 0.05 * counted, qPrintable(counts));
        QVERIFY2(agree >= 0.98 * counted, qPrintable(counts));
    }

    // The PC1 axis of a narrow scatter showed "-15-10-5": the tick step comes from the labels'
    // widths (heights on y), so neighbours never touch on an axis of any length.
    void tickLabelsKeepTheirGapOnAnyAxisLength() {
        const QFontMetricsF fm(QApplication::font());
        const double gap = tickLabelGap(fm);
        QVERIFY(gap > 0);
        const std::pair<double, double> ranges[] = {{-17.3, 16.8}, {-1234.5, 9876.5}, {0.00123, 0.00561}, {-0.8, 250.0}};
        for (double length : {150.0, 300.0, 600.0}) {
            for (const auto& [lo, hi] : ranges) {
                for (Qt::Orientation axis : {Qt::Horizontal, Qt::Vertical}) {
                    const bool x = axis == Qt::Horizontal;
                    const PlotMapping m(QRectF(80, 10, x ? length : 200, x ? 200 : length), x ? lo : 0, x ? hi : 1,
                                        x ? 0 : lo, x ? 1 : hi);
                    const AxisTicks ticks = fittedTicks(lo, hi, length, fm, x, 7, gap);
                    const QString where = QStringLiteral("[%1, %2] on %3 px (%4)").arg(lo).arg(hi).arg(length).arg(x ? QLatin1String("x") : QLatin1String("y"));
                    QVERIFY2(ticks.values.size() > 1, qPrintable(where));
                    const QString problem = touchingLabels(tickLabelRects(m, ticks, fm, axis), axis, gap);
                    QVERIFY2(problem.isEmpty(), qPrintable(where + QStringLiteral(": ") + problem));
                }
            }
        }
        // Counting ticks alone (niceTicks) runs the scatter's labels together at 150 px.
        const PlotMapping narrow(QRectF(80, 10, 150, 200), -17.3, 16.8, 0, 1);
        QVERIFY(!touchingLabels(tickLabelRects(narrow, niceTicks(-17.3, 16.8, 7), fm, Qt::Horizontal), Qt::Horizontal, gap)
                     .isEmpty());

        // The widget's own panels, its plot 150, 300 and 600 px wide (and as high), single and
        // small multiples.
        ScoreScatterWidget view;
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        waitReady(view);
        const QSize probe(900, 700);
        const QSizeF plot = view.panelMapping(0, probe).pixels().size();
        const QSizeF around = QSizeF(probe) - plot; // legend, title and axis margins
        for (int length : {150, 300, 600}) {
            const QSize size = (around + QSizeF(length, length)).toSize();
            QVERIFY(std::abs(view.panelMapping(0, size).pixels().width() - length) <= 1.0);
            for (Qt::Orientation axis : {Qt::Horizontal, Qt::Vertical}) {
                const std::vector<QRectF> rects = view.tickLabelRects(0, axis, size);
                QVERIFY2(rects.size() > 1, qPrintable(QString::number(length)));
                const QString problem = touchingLabels(rects, axis, gap);
                QVERIFY2(problem.isEmpty(), qPrintable(QStringLiteral("%1 px: %2").arg(length).arg(problem)));
            }
        }
        // Docks too narrow for the full legend and a plot beside it (1280x800's and 1600x1000's
        // default layouts): the compact legend, or none, leaves the plot 120 px or more.
        for (const QSize narrowDock : {QSize(370, 360), QSize(300, 360), QSize(230, 360)}) {
            const double width = view.panelMapping(0, narrowDock).pixels().width();
            QVERIFY2(width >= 120, qPrintable(QStringLiteral("%1 px wide: a plot of %2").arg(narrowDock.width()).arg(width)));
            const std::vector<QRectF> rects = view.tickLabelRects(0, Qt::Horizontal, narrowDock);
            QVERIFY(rects.size() > 1);
            QVERIFY(touchingLabels(rects, Qt::Horizontal, gap).isEmpty());
        }
        // The title: whole when it fits, the compact one, then that on two lines, never cut here.
        QVERIFY(!view.shownTitle(QSize(1200, 600)).contains(QLatin1Char('\n')));
        const QString twoLines = view.shownTitle(QSize(200, 400));
        QVERIFY2(twoLines.count(QLatin1Char('\n')) == 1 && !twoLines.contains(QChar(0x2026)), qPrintable(twoLines));
        QVERIFY(view.panelMapping(0, QSize(200, 400)).pixels().top() > view.panelMapping(0, QSize(1200, 400)).pixels().top());
        view.setSmallMultiples(true);
        waitReady(view);
        for (int panel = 0; panel < 6; ++panel)
            for (Qt::Orientation axis : {Qt::Horizontal, Qt::Vertical}) {
                const std::vector<QRectF> rects = view.tickLabelRects(panel, axis, QSize(760, 560));
                QVERIFY(!rects.empty());
                QVERIFY2(touchingLabels(rects, axis, gap).isEmpty(), qPrintable(touchingLabels(rects, axis, gap)));
            }
    }

    void appendedTrialsGiveTheScatterOfTheWholeDataset() {
        // The training trials, then a second campaign of the part (new ids, one unlabelled): the
        // model is trained on the first 40 of the 80 trials a live collection shows.
        Dataset whole = _training;
        for (Trial t : testing::syntheticDataset(spec(77), knownAmplitudes).trials) {
            t.id = "more-" + t.id;
            whole.trials.push_back(std::move(t));
        }
        whole.trials[45].state.reset();
        for (bool smallMultiples : {false, true}) { // the split component; and the five fPCAs fitted on the trials
            ScoreScatterWidget pushed, appended;
            pushed.setSmallMultiples(smallMultiples);
            appended.setSmallMultiples(smallMultiples);
            Dataset growing = whole;
            growing.trials.resize(30);
            appended.setModel(&_model, &growing);
            appended.setNode(Phase::Assembly, 0);
            waitReady(appended);
            // One trial at a time, as a campaign records them, while the previous scatter computes:
            // the one shown stays until the new one replaces it.
            for (std::size_t n = 31; n <= 60; ++n) {
                growing.trials.push_back(whole.trials[n - 1]);
                appended.appendTrials(growing, n - 1);
                QVERIFY(appended.isComputing());
                QVERIFY(appended.scatter(appended.shownComponents().front()));
            }
            waitReady(appended);
            // Ten at once after it finished, then the rest.
            for (std::size_t first : {std::size_t(60), std::size_t(70)}) {
                growing.trials.insert(growing.trials.end(), whole.trials.begin() + std::ptrdiff_t(first),
                                      whole.trials.begin() + std::ptrdiff_t(first + 10));
                appended.appendTrials(growing, first);
                waitReady(appended);
            }
            pushed.setModel(&_model, &whole);
            // Every internal node of the tree, from the curves read while appending.
            for (const TreeNode& node : _model.phase(Phase::Assembly)->tree.nodes) {
                if (node.isLeaf()) continue;
                pushed.setNode(Phase::Assembly, node.id);
                appended.setNode(Phase::Assembly, node.id);
                waitReady(pushed);
                waitReady(appended);
                QCOMPARE(appended.shownComponents(), pushed.shownComponents());
                for (int c : pushed.shownComponents()) {
                    const QString difference = firstDifference(*appended.scatter(c), *pushed.scatter(c));
                    QVERIFY2(difference.isEmpty(), qPrintable(QStringLiteral("node %1, component %2: %3")
                                                                  .arg(node.id).arg(c).arg(difference)));
                }
            }
            pushed.setNode(Phase::Assembly, 0);
            appended.setNode(Phase::Assembly, 0);
            waitReady(pushed);
            waitReady(appended);
            const int c = pushed.shownComponents().front();
            QCOMPARE(appended.scatter(c)->pointCount(), 79); // all 80 but the unlabelled one
            // An appended trial is found by its id, and scored as the whole dataset's view scores it.
            appended.setCurrentTrial(QString::fromStdString(whole.trials[70].id));
            pushed.setCurrentTrial(QString::fromStdString(whole.trials[70].id));
            QVERIFY(appended.currentPoint(c).has_value());
            QCOMPARE(appended.currentPoint(c)->trialId, pushed.currentPoint(c)->trialId);
            QVERIFY(appended.currentPoint(c)->scores == pushed.currentPoint(c)->scores);
        }
    }

    void clickSelectsAndRubberBandAsksToExclude() {
        TrialSelection selection;
        ScoreScatterWidget view;
        view.resize(800, 600);
        view.setSelection(&selection);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        waitReady(view);
        const ComponentScatter* s = view.scatter(view.shownComponents().front());
        // A point with no neighbour within the hit radius.
        int lonely = -1;
        for (int i = 0; i < s->pointCount() && lonely < 0; ++i) {
            const QPointF p = *view.pointPosition(s->trialIds[i]);
            bool alone = true;
            for (int k = 0; k < s->pointCount() && alone; ++k)
                alone = k == i || QLineF(p, *view.pointPosition(s->trialIds[k])).length() > 10;
            if (alone) lonely = i;
        }
        QVERIFY(lonely >= 0);
        // Hover: the tooltip names the trial and its state.
        const QPoint at = view.pointPosition(s->trialIds[lonely])->toPoint();
        QHelpEvent help(QEvent::ToolTip, at, view.mapToGlobal(at));
        QCoreApplication::sendEvent(&view, &help);
        QTRY_VERIFY(QToolTip::isVisible());
        QVERIFY(QToolTip::text().contains(s->trialIds[lonely]));
        QVERIFY(QToolTip::text().contains(QString::fromStdString(stateLabel(s->states[static_cast<size_t>(lonely)])).toHtmlEscaped()));
        QToolTip::hideText();

        QSignalSpy clicked(&view, &ScoreScatterWidget::trialClicked);
        QTest::mouseClick(&view, Qt::LeftButton, {}, view.pointPosition(s->trialIds[lonely])->toPoint());
        QCOMPARE(selection.current(), s->trialIds[lonely]);
        QCOMPARE(selection.selected(), QStringList{s->trialIds[lonely]});
        QCOMPARE(clicked.count(), 1);

        // Rubber band over the left half of the plot.
        const PlotMapping m = view.panelMapping(0);
        const QPoint from = m.pixels().topLeft().toPoint() + QPoint(3, 3);
        const QPoint to(int(m.pixels().center().x()), int(m.pixels().bottom()) - 3);
        QStringList expected;
        for (int i = 0; i < s->pointCount(); ++i)
            if (QRectF(QRect(from, to)).contains(*view.pointPosition(s->trialIds[i]))) expected << s->trialIds[i];
        QVERIFY(!expected.isEmpty());
        QSignalSpy exclude(&view, &ScoreScatterWidget::excludeRequested);
        QTest::mousePress(&view, Qt::LeftButton, {}, from);
        for (int k = 1; k <= 4; ++k) {
            const QPointF at = QPointF(from) + (QPointF(to) - QPointF(from)) * (k / 4.0);
            QMouseEvent move(QEvent::MouseMove, at, view.mapToGlobal(at), Qt::NoButton, Qt::LeftButton, {});
            QCoreApplication::sendEvent(&view, &move);
        }
        QTest::mouseRelease(&view, Qt::LeftButton, {}, to);
        QCOMPARE(exclude.count(), 1);
        QStringList got = exclude.front().front().toStringList();
        got.sort();
        expected.sort();
        QCOMPARE(got, expected);

        // Excluded trials are drawn hollow: the centre of the lonely point shows the background.
        view.setExcludedTrials({s->trialIds[lonely]});
        selection.clear();
        const QImage image = view.grab().toImage();
        const QColor centre = image.pixelColor(view.pointPosition(s->trialIds[lonely])->toPoint());
        QVERIFY(centre != stateColor(s->states[static_cast<size_t>(lonely)]));
    }

    void currentTrialIsScoredThroughTheNodesFpca() {
        ScoreScatterWidget view;
        view.resize(800, 600);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        waitReady(view);
        const Dataset other = testing::syntheticDataset(spec(77), knownAmplitudes);
        const Trial& trial = other.trials.front();
        view.setCurrentTrial(trial);
        const PhaseModel& pm = *_model.phase(Phase::Assembly);
        const TreeNode& root = pm.tree.root();
        const auto point = view.currentPoint(root.component);
        QVERIFY(point.has_value());
        const Eigen::MatrixXd grid = resampleProfile(trial.phase(Phase::Assembly), pm.tSpanSeconds, pm.rateHz, "test");
        const Eigen::VectorXd expected = pm.fpcaOf(root).scores(grid.col(root.component));
        QVERIFY((point->scores - expected).norm() < 1e-9);
        QVERIFY(point->probability.has_value());
        QCOMPARE(*point->probability, root.classifier.probability(expected));
        QCOMPARE(*point->decisionValue, root.classifier.decisionValue(expected));
        // A training trial through the shared selection lands on its own point.
        TrialSelection selection;
        view.setSelection(&selection);
        const ComponentScatter* s = view.scatter(root.component);
        selection.selectOne(s->trialIds[3]);
        QVERIFY((view.currentPoint(root.component)->scores - s->scores.row(3).transpose()).norm() < 1e-9);
    }

    void smallMultiplesShowAllSixComponents() {
        ScoreScatterWidget view;
        view.resize(1100, 700);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        view.setSmallMultiples(true);
        waitReady(view);
        QCOMPARE(view.shownComponents().size(), 6);
        const int split = _model.phase(Phase::Assembly)->tree.root().component;
        for (int c = 0; c < 6; ++c) {
            QVERIFY(view.scatter(c));
            QCOMPARE(view.scatter(c)->isSplitComponent, c == split);
            QCOMPARE(view.scatter(c)->pointCount(), 40);
        }
        // The same trials in every panel, each in its own place.
        QVERIFY(view.panelMapping(0).pixels().right() <= view.panelMapping(1).pixels().left());
        QVERIFY(view.pointPosition(view.scatter(0)->trialIds[0], 5).has_value());
        // A leaf has no scatter: the view says so instead of computing.
        int leaf = -1;
        const auto& nodes = _model.phase(Phase::Assembly)->tree.nodes;
        for (const TreeNode& n : nodes)
            if (n.isLeaf()) leaf = n.id;
        view.setNode(Phase::Assembly, leaf);
        QVERIFY(!view.isComputing());
        QVERIFY(!view.scatter(0));
    }

    void exportsValidPngAndSvg() {
        QTemporaryDir dir;
        ScoreScatterWidget view;
        view.resize(640, 480);
        view.setModel(&_model, &_training);
        view.setNode(Phase::Assembly, 0);
        waitReady(view);
        const QString png = dir.filePath(QStringLiteral("s.png")), svg = dir.filePath(QStringLiteral("s.svg"));
        QVERIFY(view.exportImage(png));
        QVERIFY(view.exportImage(svg));
        QCOMPARE(QImage(png).size(), QSize(640, 480));
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("<svg") && text.contains("</svg>") && text.contains("<image"));
    }
};

QTEST_MAIN(TestScoreScatter)
#include "tst_widget_scorescatter.moc"
