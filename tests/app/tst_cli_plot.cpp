// SPDX-License-Identifier: Apache-2.0
// snapid plot scores shades the sides the model's walk sends a trial to (core walkScore), as the
// identifier decides and the Studio's score scatter draws: on a node walked by probability the
// regions part at P = 1/2, not at the decision value's sign.
#include "CliRun.h"
#include "LabelledSets.h"

#include "method/Identifier.h"
#include "method/ModelFormat.h"
#include "method/NodeScatter.h"
#include "method/Trainer.h"

#include <QColor>
#include <QImage>
#include <QRectF>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>

using namespace snapid;
using snapid::testing::runSnapid;

class TestCliPlot : public QObject {
    Q_OBJECT

private slots:
    // tst_node_walk's 3-state ladder draw 27 (method.md 14.4), trained as a user would: its root's
    // held-out decisions do not separate its trials, so the default walk (sign-else-probability)
    // sends them by the root sigmoid's side of P = 1/2. In the band between f = 0 and P = 1/2
    // the figure must have the walk's colour (it had the sign's before plot followed the walk).
    void regionsFollowTheWalkWhereTheNodeIsWalkedByProbability() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString train = dir.filePath("train"), model = dir.filePath("model.json"), png = dir.filePath("scores.png");
        saveDataset(testing::ladderReplicaTrain(27), train.toStdString());
        const double tSpan = testing::shapeDurationSeconds(testing::ladderReplicaShape(27));
        const testing::CliRun t = runSnapid({"train", train, "-o", model, "--t-span", QString::number(tSpan), "--threads", "2"});
        QVERIFY2(t.exitCode == 0, qPrintable(t.err));
        const testing::CliRun p = runSnapid({"plot", "scores", model, train, "-o", png, "--node", "0"});
        QVERIFY2(p.exitCode == 0, qPrintable(p.err));

        const Model m = loadModel(model.toStdString());
        const PhaseModel& pm = *m.phase(Phase::Assembly);
        const TreeNode& root = pm.tree.root();
        const NodeWalk walk = treeWalk(pm);
        QCOMPARE(walk, NodeWalk::SignElseProbability);
        QVERIFY(walksByProbability(root, walk));
        QCOMPARE(root.classifier.featureCount(), 2);

        // The split component's panel as PlotCommand lays it out (3 x 2 panels of 420 x 360,
        // PngPlot's plot area inset 62, 28, 12, 42) over the scores' range with a 5 % margin.
        const Dataset data = loadDataset(train.toStdString());
        const NodeScatter s = nodeScatter(pm, root, phaseTrainingData(data, Phase::Assembly, pm.tSpanSeconds, pm.rateHz),
                                          root.component, m.settings);
        QVERIFY(s.isSplitComponent);
        const int c = root.component;
        const QRectF plot = QRectF((c % 3) * 420, (c / 3) * 360, 420, 360).adjusted(62, 28, -12, -42);
        const auto padded = [](const Eigen::VectorXd& v) {
            const double pad = 0.05 * (v.maxCoeff() - v.minCoeff() + 1e-12);
            return std::array<double, 2>{v.minCoeff() - pad, v.maxCoeff() + pad};
        };
        const std::array<double, 2> xRange = padded(s.scores.col(0)), yRange = padded(s.scores.col(1));
        const double x0 = xRange[0], x1 = xRange[1], y0 = yRange[0], y1 = yRange[1];
        const auto dataAt = [&](double px, double py) {
            Eigen::VectorXd v(2);
            v << x0 + (px - plot.left()) / plot.width() * (x1 - x0), y0 + (plot.bottom() - py) / plot.height() * (y1 - y0);
            return v;
        };
        const auto walkAt = [&](double px, double py) { return walkScore(root, root.classifier.decisionValue(dataAt(px, py)), walk); };

        const QImage image(png);
        QVERIFY(!image.isNull());
        int band = 0, walkSide = 0, signSide = 0;
        for (int py = int(plot.top()) + 3; py < int(plot.bottom()) - 3; ++py)
            for (int px = int(plot.left()) + 3; px < int(plot.right()) - 3; ++px) {
                const double f = root.classifier.decisionValue(dataAt(px + 0.5, py + 0.5));
                const double w = walkScore(root, f, walk);
                if ((f > 0) == (w > 0)) continue; // outside the band: the sign and the walk agree
                // Away from the dotted boundary and from the points (drawn in the states' colours).
                bool near = false;
                for (const QPointF d : {QPointF(4, 0), QPointF(-4, 0), QPointF(0, 4), QPointF(0, -4)})
                    near = near || (walkAt(px + 0.5 + d.x(), py + 0.5 + d.y()) > 0) != (w > 0);
                for (Eigen::Index i = 0; i < s.scores.rows() && !near; ++i) {
                    const double sx = plot.left() + (s.scores(i, 0) - x0) / (x1 - x0) * plot.width();
                    const double sy = plot.bottom() - (s.scores(i, 1) - y0) / (y1 - y0) * plot.height();
                    near = std::hypot(sx - px, sy - py) < 9;
                }
                if (near) continue;
                const QColor col = image.pixelColor(px, py);
                const bool blue = col.blue() > col.red() + 25 && col.blue() > 200;
                const bool orange = col.red() > col.blue() + 25 && col.red() > 230 && col.green() > 180;
                if (!blue && !orange) continue; // a grid line
                ++band;
                const bool positiveColour = blue;
                walkSide += positiveColour == (w > 0);
                signSide += positiveColour == (f > 0);
            }
        const QString counts = QStringLiteral("band pixels %1: the walk's colour %2, the sign's %3").arg(band).arg(walkSide).arg(signSide);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(band > 200, qPrintable(counts));
        QVERIFY2(walkSide >= 0.98 * band, qPrintable(counts));
    }
};

QTEST_GUILESS_MAIN(TestCliPlot)
#include "tst_cli_plot.moc"
