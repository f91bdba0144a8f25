// SPDX-License-Identifier: Apache-2.0
// The tree editor's drawing: a tidy layout (no overlaps, children below and centred under their
// parents, folds), Fit at a legible scale with scrolling, the selected node kept in view, and the
// drawing exported as DOT, SVG and PNG.
#include "ExportChecks.h"
#include "TreeEditorFixtures.h"

#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeLayout.h"

#include <QFile>
#include <QFontInfo>
#include <QImage>
#include <QMouseEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QTemporaryDir>

#include <random>

using namespace snapid;
using namespace snapid::widgets;
using namespace snapid::widgets::treeeditor_test;

namespace {

// Every pair of drawn boxes is disjoint, and every child is below its parent.
void checkLayout(const TreeCanvas& canvas, const Tree& tree) {
    std::vector<std::pair<int, QRect>> boxes;
    for (const auto& n : tree.nodes) {
        const QRect r = canvas.nodeRect(n.id);
        if (!r.isEmpty()) boxes.emplace_back(n.id, r);
    }
    QVERIFY(!boxes.empty());
    for (size_t i = 0; i < boxes.size(); ++i)
        for (size_t j = i + 1; j < boxes.size(); ++j)
            QVERIFY2(!boxes[i].second.intersects(boxes[j].second),
                     qPrintable(QStringLiteral("nodes %1 and %2 overlap").arg(boxes[i].first).arg(boxes[j].first)));
    for (const auto& [id, r] : boxes) {
        const TreeNode& n = tree.node(id);
        if (n.parent < 0) continue;
        const QRect parent = canvas.nodeRect(n.parent);
        QVERIFY(!parent.isEmpty());
        QVERIFY2(r.top() > parent.bottom(), qPrintable(QStringLiteral("node %1 is not below its parent").arg(id)));
    }
}

// A random full binary tree of `leaves` leaves (layout only: no classifiers).
Tree randomShape(int leaves, std::mt19937& rng) {
    Tree t;
    std::vector<int> states(static_cast<size_t>(leaves));
    for (int i = 0; i < leaves; ++i) states[static_cast<size_t>(i)] = i + 1;
    TreeNode root;
    root.states = states;
    t.nodes.push_back(root);
    for (size_t i = 0; i < t.nodes.size(); ++i) {
        if (t.nodes[i].states.size() < 2) continue;
        const auto s = t.nodes[i].states;
        std::uniform_int_distribution<size_t> cut(1, s.size() - 1);
        const size_t k = cut(rng);
        TreeNode a, b;
        a.states.assign(s.begin(), s.begin() + static_cast<long>(k));
        b.states.assign(s.begin() + static_cast<long>(k), s.end());
        a.parent = b.parent = static_cast<int>(i);
        t.nodes[i].positiveStates = a.states;
        t.nodes[i].negativeStates = b.states;
        t.nodes[i].positiveChild = static_cast<int>(t.nodes.size());
        t.nodes[i].negativeChild = static_cast<int>(t.nodes.size()) + 1;
        t.nodes[i].component = 0;
        t.nodes.push_back(a);
        t.nodes.push_back(b);
    }
    for (size_t i = 0; i < t.nodes.size(); ++i) t.nodes[i].id = static_cast<int>(i);
    return t;
}

} // namespace

class TestTreeEditorLayout : public QObject, TreeEditorFixture {
    Q_OBJECT

private slots:
    void initTestCase() { setUpSuite("tst_widget_treeeditor_layout"); }
    void init() { resetViewSettings(); }

    void layoutHasNoOverlapsAndChildrenBelowParents() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        for (const auto& pm : _model.phases) {
            w.setCurrentPhase(pm.phase);
            checkLayout(*w.canvas(), pm.tree);
        }
        // Harder shapes than the trained trees: random trees of up to nine states, each node
        // centred over its children.
        std::mt19937 rng(5);
        for (int trial = 0; trial < 40; ++trial) {
            const Tree t = randomShape(2 + trial % 8, rng);
            const TreeLayout l = layoutTree(t, {}, 100.0, 10.0);
            QCOMPARE(l.nodes.size(), t.nodes.size());
            for (size_t i = 0; i < l.nodes.size(); ++i)
                for (size_t j = i + 1; j < l.nodes.size(); ++j)
                    if (l.nodes[i].depth == l.nodes[j].depth)
                        QVERIFY(std::abs(l.nodes[i].x - l.nodes[j].x) >= 110.0 - 1e-9);
            for (const auto& n : t.nodes) {
                if (n.isLeaf()) continue;
                const auto* p = l.find(n.id);
                const auto* a = l.find(n.positiveChild);
                const auto* b = l.find(n.negativeChild);
                QCOMPARE(a->depth, p->depth + 1);
                QVERIFY(a->x < p->x && p->x < b->x);
                QVERIFY(std::abs(p->x - (a->x + b->x) / 2) < 1e-9);
            }
        }
        // A folded node hides its subtree.
        const Tree t = randomShape(6, rng);
        const TreeLayout folded = layoutTree(t, {0}, 100.0, 10.0);
        QCOMPARE(int(folded.nodes.size()), 1);
        QVERIFY(folded.nodes.front().folded);
        QCOMPARE(folded.nodes.front().hiddenCount, int(t.nodes.size()) - 1);
    }

    // Fit fits a tree that can be read at the view's size (no scroll bars) and, in a view too small
    // for that, keeps the node text at 8 px with every node on the canvas the scroll bars reach; a
    // drag on empty space scrolls it.
    void fitKeepsTheTextLegibleAndScrolls() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        TreeCanvas* canvas = w.canvas();
        auto* scroll = w.findChild<QScrollArea*>(QStringLiteral("treeScroll"));
        QVERIFY(scroll && canvas->fitToView());
        QVERIFY(QFontInfo(canvas->font()).pixelSize() * canvas->legibleScale() >= 8.0 - 1e-9);
        w.resize(1400, 900);
        QTRY_COMPARE(canvas->size(), scroll->viewport()->size()); // the tree fits: nothing to scroll
        QVERIFY(canvas->scale() >= canvas->legibleScale());
        QCOMPARE(scroll->horizontalScrollBar()->maximum(), 0);

        w.resize(560, 260);
        QTRY_VERIFY(scroll->horizontalScrollBar()->maximum() > 0 || scroll->verticalScrollBar()->maximum() > 0);
        QVERIFY2(std::abs(canvas->scale() - canvas->legibleScale()) < 0.005, // the canvas's size is rounded up
                 qPrintable(QStringLiteral("scale %1, legible %2, canvas %3x%4, content %5x%6, viewport %7x%8")
                                .arg(canvas->scale()).arg(canvas->legibleScale()).arg(canvas->width()).arg(canvas->height())
                                .arg(canvas->contentSize().width()).arg(canvas->contentSize().height())
                                .arg(scroll->viewport()->width()).arg(scroll->viewport()->height())));
        for (const auto& n : canvas->layout().nodes)
            QVERIFY2(canvas->rect().contains(canvas->nodeRect(n.id)), qPrintable(QString::number(n.id)));
        QCOMPARE(scroll->horizontalScrollBar()->maximum(), canvas->width() - scroll->viewport()->width());

        // A drag from an empty corner of the view to the left and up scrolls right and down.
        scroll->horizontalScrollBar()->setValue(0);
        scroll->verticalScrollBar()->setValue(0);
        QCOMPARE(canvas->nodeAt(QPoint(4, 4)), -1);
        QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(4, 4));
        QMouseEvent move(QEvent::MouseMove, QPointF(4 - 30, 4 - 20), canvas->mapToGlobal(QPointF(4 - 30, 4 - 20)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(canvas, &move);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(4 - 30, 4 - 20));
        const int expectedX = std::min(30, scroll->horizontalScrollBar()->maximum());
        const int expectedY = std::min(20, scroll->verticalScrollBar()->maximum());
        QCOMPARE(scroll->horizontalScrollBar()->value(), expectedX);
        QCOMPARE(scroll->verticalScrollBar()->value(), expectedY);
        QVERIFY(expectedX + expectedY > 0);
    }

    // Issue 16: at a dock's size, where Fit scrolls, the selected node is wholly in the view (with
    // a margin) after the model is set and the editor shown, and again after each resize; a new
    // tree opens at its top.
    void theSelectedNodeStaysWhollyInView() {
        TreeEditorWidget w;
        w.resize(560, 260);
        w.setModel(_model, &_data, _model.settings);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        TreeCanvas* canvas = w.canvas();
        auto* scroll = w.findChild<QScrollArea*>(QStringLiteral("treeScroll"));
        QVERIFY(scroll && canvas->fitToView());
        const auto inView = [&](int id) {
            const QRect box = canvas->nodeRect(id).translated(canvas->pos()).adjusted(-4, -4, 4, 4);
            return !box.isEmpty() && scroll->viewport()->rect().contains(box);
        };
        const auto where = [&](int id) {
            const QRect box = canvas->nodeRect(id).translated(canvas->pos());
            return QStringLiteral("node #%1 at %2,%3 %4x%5 in a viewport %6x%7 (canvas %8x%9)")
                                  .arg(id).arg(box.x()).arg(box.y()).arg(box.width()).arg(box.height())
                                  .arg(scroll->viewport()->width()).arg(scroll->viewport()->height())
                                  .arg(canvas->width()).arg(canvas->height());
        };
        QTRY_VERIFY(scroll->horizontalScrollBar()->maximum() > 0 || scroll->verticalScrollBar()->maximum() > 0);
        QCOMPARE(canvas->selectedNode(), 0);
        QTRY_VERIFY2(inView(0), qPrintable(where(0)));
        QCOMPARE(scroll->verticalScrollBar()->value(), 0); // the root at the top of the view

        // The deepest node on the right, selected, then the editor made smaller and larger.
        const TreeLayoutNode* deep = canvas->layout().find(0);
        for (const auto& n : canvas->layout().nodes)
            if (std::pair(n.depth, n.x) > std::pair(deep->depth, deep->x)) deep = &n;
        const int deepId = deep->id;
        QVERIFY(deepId != 0);
        w.selectNode(Phase::Assembly, deepId);
        QTRY_VERIFY2(inView(deepId), qPrintable(where(deepId)));
        for (const QSize size : {QSize(480, 230), QSize(900, 320), QSize(520, 250)}) {
            w.resize(size);
            QTRY_VERIFY2(inView(deepId), qPrintable(where(deepId)));
        }
        // Another phase's tree opens at its top with its root selected and in view.
        w.setCurrentPhase(Phase::ProbePx);
        QTRY_VERIFY2(inView(0), qPrintable(where(0)));
        QCOMPARE(scroll->verticalScrollBar()->value(), 0);
    }

    void exportsDotSvgAndPng() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString dot = dir.filePath(QStringLiteral("trees.dot"));
        const QString svg = dir.filePath(QStringLiteral("tree.svg"));
        const QString png = dir.filePath(QStringLiteral("tree.png"));
        QString error;
        QVERIFY2(w.exportImage(dot, &error), qPrintable(error));
        QVERIFY2(w.exportImage(svg, &error), qPrintable(error));
        QVERIFY2(w.exportImage(png, &error), qPrintable(error));
        QFile dotFile(dot);
        QVERIFY(dotFile.open(QIODevice::ReadOnly));
        const QByteArray dotText = dotFile.readAll();
        QVERIFY(dotText.startsWith("digraph"));
        QVERIFY(dotText.contains("cluster_assembly") && dotText.contains("cluster_probe_nx"));
        QFile svgFile(svg);
        QVERIFY(svgFile.open(QIODevice::ReadOnly));
        const QByteArray svgText = svgFile.readAll();
        QVERIFY(svgText.contains("<svg"));
        QVERIFY(svgText.contains("assembly tree"));
        const QImage image(png);
        QCOMPARE(image.size(), w.canvas()->pictureSize()); // the title above the drawing
        int coloured = 0;
        for (int y = 0; y < image.height(); y += 4)
            for (int x = 0; x < image.width(); x += 4)
                if (image.pixelColor(x, y) != QColor(Qt::white)) ++coloured;
        QVERIFY(coloured > 100);
        QVERIFY(!w.exportImage(dir.filePath(QStringLiteral("tree.xyz")), &error));
        QVERIFY(error.contains(QStringLiteral("tree.xyz")));
        QVERIFY(!w.exportImage(QStringLiteral("/nonexistent-dir/tree.dot"), &error));

        for (const QString& path : {dot, svg, png}) {
            const QString problem = testing::checkExportReplacesWhole(
                path, [&w, &error](const QString& p) { return w.exportImage(p, &error); });
            QVERIFY2(problem.isEmpty(), qPrintable(problem + QLatin1Char(' ') + error));
        }
    }
};

QTEST_MAIN(TestTreeEditorLayout)
#include "tst_widget_treeeditor_layout.moc"
