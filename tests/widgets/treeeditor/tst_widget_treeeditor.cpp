// SPDX-License-Identifier: Apache-2.0
// The tree editor as a user drives it: a tidy layout, clicking a node, the ranked candidates,
// undoable edits that restore the exact model, locks that survive retraining, the dirty marker
// and diff, the decision path, and export. Models are trained on synthetic data (SyntheticData).
#include "ExportChecks.h"
#include "SyntheticData.h"

#include "common/FocusUndoGroup.h"
#include "common/TrialSelection.h"
#include "treeeditor/SubtreeRetrainer.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeDiff.h"
#include "treeeditor/TreeEditorWidget.h"
#include "treeeditor/TreeLayout.h"
#include "treeeditor/TreeNodeInspector.h"

#include "method/AllocatorTuning.h"
#include "method/EditRecalibration.h"
#include "method/Identifier.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QAction>
#include <QCheckBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QFile>
#include <QFileInfo>
#include <QFontInfo>
#include <QImage>
#include <QScopeGuard>
#include <QSplitter>
#include <QUndoCommand>
#include <QVBoxLayout>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThreadPool>
#include <QUndoStack>

#include <random>

using namespace snapid;
using namespace snapid::widgets;

namespace {

constexpr int kRetrainTimeoutMs = 15000;

std::string jsonOf(const Model& m) { return modelToJson(m).dump(); }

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

class TestTreeEditor : public QObject {
    Q_OBJECT

    Dataset _data;
    Model _model;

    bool waitForRetrain(TreeEditorWidget& w, QSignalSpy& finished) {
        if (!finished.wait(kRetrainTimeoutMs)) return false;
        return !w.isRetraining() && finished.last().at(0).toBool();
    }

    // An edit that retrains off the GUI thread: started, then finished successfully.
    bool retrainingEdit(TreeEditorWidget& w, QSignalSpy& finished, bool started) {
        return started && waitForRetrain(w, finished);
    }

    // The editor on the trained model and its data, on screen at a size that shows every tree.
    bool showWithModel(TreeEditorWidget& w) {
        w.resize(1200, 700);
        w.setModel(_model, &_data, _model.settings);
        w.show();
        return QTest::qWaitForWindowExposed(&w);
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SnapID-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_widget_treeeditor"));
        snapid::tuneAllocatorForTraining();
        testing::SyntheticSpec spec;
        spec.states = {1, 2, 3, 4};
        spec.trialsPerState = 8;
        spec.probing = true;
        _data = testing::syntheticDataset(spec);
        _model = trainModel(_data, TrainingSettings{});
        QCOMPARE(int(_model.phases.size()), 3);
        QVERIFY(_model.phase(Phase::Assembly)->tree.internalNodeCount() >= 2);
    }

    // Each test starts from default view settings (the editor restores the last phase).
    void init() { QSettings().remove(QStringLiteral("views/treeeditor")); }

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

    void clickingANodeSelectsItAndListsRankedCandidates() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        const Tree& tree = _model.phase(Phase::Assembly)->tree;
        const TreeNode* target = tree.internalNodes().back(); // not the root, selected by default
        QVERIFY(target->id != 0);
        QSignalSpy selected(&w, &TreeEditorWidget::nodeSelected);
        const QRect r = w.canvas()->nodeRect(target->id);
        QVERIFY(!r.isEmpty());
        QTest::mouseClick(w.canvas(), Qt::LeftButton, {}, r.center());
        QCOMPARE(selected.count(), 1);
        QCOMPARE(selected.first().at(0).value<Phase>(), Phase::Assembly);
        QCOMPARE(selected.first().at(1).toInt(), target->id);
        QCOMPARE(w.selectedNode(), target->id);
        const TreeNodeInspector* inspector = w.inspector();
        QCOMPARE(inspector->candidateCount(), int(target->candidates.size()));
        QVERIFY(inspector->candidateCount() > 1);
        for (int row = 1; row < inspector->candidateCount(); ++row)
            QVERIFY(inspector->candidateScore(row - 1) >= inspector->candidateScore(row));
        QCOMPARE(inspector->currentSplitRow(), 0); // the chosen split is the best candidate
        QVERIFY(inspector->candidateTable()->item(0, 0)->toolTip().contains(QStringLiteral("current split")));
        // A click on empty space selects nothing new; a leaf can be selected too.
        QTest::mouseClick(w.canvas(), Qt::LeftButton, {}, QPoint(2, w.canvas()->height() - 2));
        QCOMPARE(selected.count(), 1);
        const int leaf = tree.node(target->id).positiveChild;
        QTest::mouseClick(w.canvas(), Qt::LeftButton, {}, w.canvas()->nodeRect(leaf).center());
        QCOMPARE(selected.count(), 2);
        QCOMPARE(inspector->candidateCount(), 0);
    }

    void everyEditUndoesToTheExactModelAndRedoes() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        QSignalSpy edited(&w, &TreeEditorWidget::modelEdited);
        const Tree& tree = _model.phase(Phase::Assembly)->tree;
        const TreeNode& root = tree.root();

        struct Edit {
            const char* name;
            std::function<bool()> start;
            bool retrains;
        };
        const int moved = root.positiveStates.size() > 1 ? root.positiveStates.front() : root.negativeStates.front();
        const std::vector<Edit> edits = {
            {"choose candidate", [&] { return w.chooseCandidate(Phase::Assembly, 0, 1); }, true},
            {"move state", [&] { return w.moveStateToOtherSide(Phase::Assembly, 0, moved); }, true},
            {"lock", [&] { return w.setNodeLocked(Phase::Assembly, 0, true); }, false},
            {"retrain subtree", [&] { return w.retrainSubtree(Phase::Assembly, 0); }, true},
            {"collapse", [&] { return w.setSubtreeCollapsed(Phase::Assembly, 0, true); }, false},
            {"retrain probe_px", [&] { return w.retrainSubtree(Phase::ProbePx, 0); }, true},
        };
        for (const Edit& e : edits) {
            const std::string before = jsonOf(w.model());
            const int commands = w.undoStack()->count();
            QVERIFY2(e.start(), e.name);
            if (e.retrains) {
                // The work runs off the GUI thread: the call returns before the model changes.
                QVERIFY2(w.isRetraining(), e.name);
                QCOMPARE(w.undoStack()->count(), commands);
                QVERIFY2(jsonOf(w.model()) == before, e.name);
                QVERIFY2(waitForRetrain(w, finished), e.name);
            }
            QCOMPARE(w.undoStack()->count(), commands + 1);
            const std::string after = jsonOf(w.model());
            w.undoStack()->undo();
            QVERIFY2(jsonOf(w.model()) == before, e.name);
            w.undoStack()->redo();
            QVERIFY2(jsonOf(w.model()) == after, e.name);
        }
        // The first edit really changed the root's split; undoing everything restores the model.
        while (w.undoStack()->canUndo()) w.undoStack()->undo();
        QVERIFY(jsonOf(w.model()) == jsonOf(_model));
        QVERIFY(!w.isDirty());
        QVERIFY(edited.count() > 0);
        QVERIFY(!w.isSubtreeCollapsed(Phase::Assembly, 0));

        // The window's Edit > Undo / Redo (a FocusUndoGroup's actions) drive this stack while the
        // editor has the focus, and the window's own stack elsewhere.
        QWidget window;
        auto* box = new QVBoxLayout(&window);
        auto* elsewhere = new QWidget(&window); // not a line edit: it would take Ctrl+Z for its own text
        elsewhere->setFocusPolicy(Qt::StrongFocus);
        elsewhere->setMinimumSize(100, 20);
        box->addWidget(elsewhere);
        w.setParent(&window);
        const auto unparent = qScopeGuard([&w] { w.setParent(nullptr); }); // before the window deletes it
        box->addWidget(&w);
        QUndoStack windowStack;
        FocusUndoGroup group;
        group.setDefaultStack(&windowStack);
        group.addScopedStack(w.undoStack(), &w);
        QAction* undo = group.createUndoAction(&window);
        undo->setShortcut(QKeySequence::Undo);
        QAction* redo = group.createRedoAction(&window);
        redo->setShortcut(QKeySequence::Redo);
        window.addAction(undo);
        window.addAction(redo);
        auto* windowEdit = new QUndoCommand(QStringLiteral("window edit"));
        windowStack.push(windowEdit);
        window.show();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        w.canvas()->setFocus();
        QTRY_COMPARE(group.activeStack(), w.undoStack());
        QTest::keyClick(w.canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(w.undoStack()->index() == 1);
        const std::string chosen = jsonOf(w.model());
        QVERIFY(chosen != jsonOf(_model));
        QCOMPARE(w.model().phase(Phase::Assembly)->tree.root().component, root.candidates[1].component);
        QCOMPARE(w.model().phase(Phase::Assembly)->tree.root().positiveStates, root.candidates[1].positiveStates);
        // The forced split keeps the node's ranked alternatives for the inspector.
        QCOMPARE(w.model().phase(Phase::Assembly)->tree.root().candidates.size(), root.candidates.size());
        QTest::keyClick(w.canvas(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(jsonOf(w.model()) == jsonOf(_model));
        QCOMPARE(windowStack.index(), 1);
        elsewhere->setFocus();
        QTRY_COMPARE(group.activeStack(), &windowStack);
        QTest::keyClick(elsewhere, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(windowStack.index(), 0);
        QCOMPARE(w.undoStack()->index(), 0);
    }

    void theEditorsShortcutsAreItsOwnAndUnambiguous() {
        // The window's keys (Undo, Redo, Run One Trial, Retrain & Deploy, Reset Layout...) are not
        // bound in the editor: a key bound twice in one focus chain does nothing (Qt's ambiguity).
        const QList<QKeySequence> window{QKeySequence(QKeySequence::Undo), QKeySequence(QKeySequence::Redo),
                                         QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::Key_R),
                                         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
                                         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0)};
        TreeEditorWidget w;
        QSet<QString> seen;
        for (const QAction* a : w.actions())
            for (const QKeySequence& key : a->shortcuts()) {
                QVERIFY2(!window.contains(key), qPrintable(key.toString()));
                QVERIFY2(!seen.contains(key.toString()), qPrintable(key.toString()));
                seen.insert(key.toString());
                QCOMPARE(a->shortcutContext(), Qt::WidgetWithChildrenShortcut);
            }
        QVERIFY(seen.contains(QKeySequence(Qt::CTRL | Qt::Key_T).toString())); // Retrain subtree
    }

    void selectingATrialDrawsItsPath() {
        TreeEditorWidget w;
        TrialSelection selection;
        w.setSelection(&selection);
        QVERIFY(showWithModel(w));
        const TreeCanvas* canvas = w.canvas();
        QVERIFY(!canvas->isOnPath(0));
        const Trial& trial = _data.trials.back();
        selection.selectOne(QString::fromStdString(trial.id));
        const Decision d = identifyTrial(_model, trial.phases, IdentifySettings{}, trial.id);
        int at = 0;
        for (const NodeVisit& v : d.assembly.visits) {
            QVERIFY(canvas->isOnPath(at));
            at = v.positiveSide ? _model.phase(Phase::Assembly)->tree.node(at).positiveChild
                                : _model.phase(Phase::Assembly)->tree.node(at).negativeChild;
        }
        QVERIFY(canvas->isOnPath(at));
        QCOMPARE(_model.phase(Phase::Assembly)->tree.node(at).leafState(), d.assembly.state);
        // A run's decision replaces it and stays when the selection is cleared; a trial's goes.
        selection.clear();
        QVERIFY(!canvas->isOnPath(0));
        w.setDecision(d, IdentifySettings{});
        selection.clear();
        QVERIFY(canvas->isOnPath(0));
        // An unknown trial (not in the model's dataset) draws nothing and keeps what was there.
        selection.selectOne(QStringLiteral("no-such-trial"));
        QVERIFY(canvas->isOnPath(0));
    }

    void aFoldedInspectorComesBack() {
        // A splitter state saved with the inspector folded away (an older version let it fold and
        // saved "collapsible" with it) is not restored as folded; resetLayout() gives 3:1.
        {
            QSplitter old(Qt::Horizontal);
            old.addWidget(new QWidget);
            old.addWidget(new QWidget);
            old.setChildrenCollapsible(true);
            old.resize(1000, 400);
            old.setSizes({1000, 0});
            QSettings().setValue(QStringLiteral("views/treeeditor/splitter"), old.saveState());
        }
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        auto* splitter = w.findChild<QSplitter*>();
        QVERIFY(splitter);
        QVERIFY(!splitter->childrenCollapsible());
        QVERIFY2(w.inspector()->width() > 50, qPrintable(QString::number(w.inspector()->width())));
        splitter->setSizes({splitter->width() - 60, 60});
        w.resetLayout();
        QTRY_VERIFY(w.inspector()->width() > splitter->width() / 6);
        QVERIFY(!QSettings().contains(QStringLiteral("views/treeeditor/splitter")));
    }

    void theInspectorsControlsDriveTheEdits() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        const TreeNode& root = _model.phase(Phase::Assembly)->tree.root();
        QCOMPARE(w.selectedNode(), 0);
        TreeNodeInspector* inspector = w.inspector();
        QPushButton* use = nullptr;
        QCheckBox* lock = nullptr;
        for (auto* b : inspector->findChildren<QPushButton*>())
            if (b->text() == QStringLiteral("Use this split")) use = b;
        for (auto* c : inspector->findChildren<QCheckBox*>())
            if (c->text() == QStringLiteral("Lock")) lock = c;
        QVERIFY(use && lock);
        QVERIFY(!use->isEnabled()); // no candidate picked yet
        inspector->candidateTable()->selectRow(2);
        QVERIFY(use->isEnabled());
        QTest::mouseClick(use, Qt::LeftButton);
        QVERIFY(waitForRetrain(w, finished));
        QCOMPARE(w.model().phase(Phase::Assembly)->tree.root().positiveStates, root.candidates[2].positiveStates);
        QCOMPARE(inspector->currentSplitRow(), 2);
        QTest::mouseClick(lock, Qt::LeftButton);
        QVERIFY(w.model().phase(Phase::Assembly)->tree.root().locked);
        QCOMPARE(w.undoStack()->count(), 2);
        QVERIFY(w.canvas()->grab().toImage().size().isValid());
    }

    void aLockedNodeSurvivesRetraining() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        const Tree& tree = _model.phase(Phase::Assembly)->tree;
        // A node under the root with alternatives: force its second candidate, then lock it.
        const TreeNode* node = nullptr;
        for (const TreeNode* n : tree.internalNodes())
            if (n->id != 0 && n->candidates.size() > 1) node = n;
        QVERIFY(node);
        const std::vector<int> states = node->states;
        const SplitCandidate alternative = node->candidates[1];
        auto find = [&](const Model& m) -> const TreeNode* {
            for (const auto& n : m.phase(Phase::Assembly)->tree.nodes)
                if (n.states == states) return &n;
            return nullptr;
        };
        QVERIFY(retrainingEdit(w, finished, w.chooseCandidate(Phase::Assembly, node->id, 1)));
        QCOMPARE(find(w.model())->positiveStates, alternative.positiveStates);
        QVERIFY(w.setNodeLocked(Phase::Assembly, find(w.model())->id, true));
        QVERIFY(retrainingEdit(w, finished, w.retrainSubtree(Phase::Assembly, 0)));
        const TreeNode* kept = find(w.model());
        QVERIFY(kept);
        QVERIFY(kept->locked);
        QCOMPARE(kept->component, alternative.component);
        QCOMPARE(kept->positiveStates, alternative.positiveStates);
        QVERIFY(kept->candidates.size() > 1); // its alternatives are still listed
        // Without the lock, retraining goes back to the best split.
        QVERIFY(w.setNodeLocked(Phase::Assembly, kept->id, false));
        QVERIFY(retrainingEdit(w, finished, w.retrainSubtree(Phase::Assembly, 0)));
        QCOMPARE(find(w.model())->component, node->component);
        QCOMPARE(find(w.model())->positiveStates, node->positiveStates);
    }

    void anEditRecalibratesTheModel() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        auto* progress = w.findChild<QProgressBar*>();
        QVERIFY(progress);
        const Tree& tree = _model.phase(Phase::ProbePx)->tree;
        const int last = static_cast<int>(tree.root().candidates.size()) - 1;
        QVERIFY(last > 0);
        // After the subtree, the recalibration runs on the worker and says so: the progress text
        // is read when the retrainer announces it (polling could miss it between two queued signals).
        auto* retrainer = w.findChild<snapid::widgets::SubtreeRetrainer*>();
        QVERIFY(retrainer);
        QString shown;
        connect(retrainer, &snapid::widgets::SubtreeRetrainer::recalibrationStarted, &w,
                [&] { shown = progress->format(); });
        QVERIFY(w.chooseCandidate(Phase::ProbePx, 0, last));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isRetraining(), 60000);
        QVERIFY2(shown.contains(QStringLiteral("recalibrating on 5 folds")), qPrintable(shown));
        QVERIFY(finished.count() == 1 && finished.last().at(0).toBool());
        QVERIFY2(finished.last().at(1).toString().contains(QStringLiteral("recalibrated on 5 folds")),
                 qPrintable(finished.last().at(1).toString()));
        // The edited model is the core's recalibration of the edited tree, line included.
        const Model& edited = w.model();
        Model expected = _model;
        expected.phase(Phase::ProbePx)->tree = edited.phase(Phase::ProbePx)->tree;
        const TreeEdit chosen{tree.root().states, true};
        QVERIFY(recalibrateAfterEdit(expected, &_data, Phase::ProbePx, &chosen).recalibrated);
        QVERIFY(jsonOf(edited) == jsonOf(expected));
        QVERIFY(jsonOf(edited) != jsonOf(_model));
        const auto& warnings = edited.phase(Phase::ProbePx)->trainingWarnings;
        QVERIFY(std::any_of(warnings.begin(), warnings.end(), [](const std::string& line) {
            return line.find("recalibrated on 5 out-of-fold trees") != std::string::npos;
        }));
        QVERIFY(std::none_of(warnings.begin(), warnings.end(), [](const std::string& line) {
            return line.find("not refitted") != std::string::npos;
        }));
        // Undo gives back the calibration the model had.
        w.undoStack()->undo();
        QVERIFY(jsonOf(w.model()) == jsonOf(_model));

        // A cancel during the recalibration (from its announcement, which always comes while the
        // job runs) leaves the model as it was.
        QObject::disconnect(retrainer, &snapid::widgets::SubtreeRetrainer::recalibrationStarted, &w, nullptr);
        bool runningWhenAnnounced = false;
        connect(retrainer, &snapid::widgets::SubtreeRetrainer::recalibrationStarted, &w, [&] {
            runningWhenAnnounced = w.isRetraining();
            w.cancelRetraining();
        });
        QVERIFY(w.chooseCandidate(Phase::ProbePx, 0, last));
        QVERIFY(finished.wait(kRetrainTimeoutMs));
        QVERIFY(runningWhenAnnounced);
        QCOMPARE(finished.last().at(0).toBool(), false);
        QVERIFY(jsonOf(w.model()) == jsonOf(_model));
    }

    void theRecalibrationIsAnnouncedOnceBeforeFinishedWhenTheEventLoopStarves() {
        // The GUI thread blocked for the whole job (a loaded machine at its worst): no poll runs,
        // the announcement and the result are both waiting when events are processed again, and
        // the announcement still comes, once, before the result.
        SubtreeRetrainer retrainer;
        QStringList order;
        connect(&retrainer, &SubtreeRetrainer::recalibrationStarted, this,
                [&](int folds) { order << QStringLiteral("recalibrating on %1").arg(folds); });
        connect(&retrainer, &SubtreeRetrainer::finished, this, [&](const RetrainResult& r) {
            order << (r.after && r.calibration.recalibrated ? QStringLiteral("finished") : r.error);
        });
        const PhaseModel& px = *_model.phase(Phase::ProbePx);
        RetrainJob job;
        job.before = _model;
        job.data = std::make_shared<const PhaseTrainingData>(
            phaseTrainingData(_data, Phase::ProbePx, px.tSpanSeconds, px.rateHz));
        job.training = std::make_shared<const Dataset>(_data);
        job.settings = _model.settings;
        job.phase = Phase::ProbePx;
        job.forced.component = px.tree.root().candidates.back().component;
        job.forced.positiveStates = px.tree.root().candidates.back().positiveStates;
        for (int round = 0; round < 2; ++round) { // a second job is announced too
            order.clear();
            QVERIFY(retrainer.start(job));
            QThreadPool::globalInstance()->waitForDone(); // the worker's pool; no event is processed
            QVERIFY(order.isEmpty());
            QTRY_VERIFY_WITH_TIMEOUT(!retrainer.isRunning(), kRetrainTimeoutMs);
            QCoreApplication::processEvents(); // nothing comes after the result
            QCOMPARE(order, QStringList({QStringLiteral("recalibrating on 5"), QStringLiteral("finished")}));
        }
    }

    // What the editor derives from its data: per phase, whether it can retrain (and why not) and
    // the nodes on the selected trial's path with their badges.
    QStringList derivedFromData(TreeEditorWidget& w) {
        QStringList out;
        const Phase shown = w.currentPhase();
        for (const PhaseModel& pm : w.model().phases) {
            w.setCurrentPhase(pm.phase);
            QStringList path;
            for (const TreeNode& n : pm.tree.nodes)
                if (w.canvas()->isOnPath(n.id)) path << QStringLiteral("%1 %2").arg(n.id).arg(w.canvas()->pathBadge(n.id));
            out << QStringLiteral("%1: '%2' path %3")
                       .arg(QString::fromUtf8(phaseKey(pm.phase).data()), w.retrainUnavailableReason(), path.join(u','));
        }
        w.setCurrentPhase(shown);
        return out;
    }

    void appendingTrialsEqualsTakingTheGrownDataset() {
        // A live collection shown in the editor, one trial at a time: after each the editor stands
        // as one given the whole grown dataset does. The dataset starts without the last two
        // training trials (retraining refused), grows back to them (allowed), then gets an
        // unlabelled trial (the selected one, not yet arrived: its path comes with it), a new
        // labelled one (refused again), one too short to read (its error) and a good one after it.
        std::vector<Trial> arriving(_data.trials.end() - 2, _data.trials.end());
        Trial unlabelled = _data.trials.front();
        unlabelled.id = "live-unlabelled";
        unlabelled.state.reset();
        Trial labelled = _data.trials[1];
        labelled.id = "live-labelled";
        Trial tooShort = _data.trials[2];
        tooShort.id = "live-short";
        Profile& a = tooShort.phases.at(Phase::Assembly);
        a.t.resize(10);
        for (auto& c : a.channels) c.resize(10);
        Trial after = _data.trials[3];
        after.id = "live-after";
        arriving.insert(arriving.end(), {unlabelled, labelled, tooShort, after});
        Dataset growing = _data;
        growing.trials.resize(_data.trials.size() - 2);

        TrialSelection selection;
        selection.selectOne(QString::fromStdString(unlabelled.id));
        TreeEditorWidget live;
        live.setSelection(&selection);
        live.resize(1200, 700);
        live.setModel(_model, &growing, _model.settings);
        QVERIFY(live.setNodeLocked(Phase::Assembly, 0, true)); // an edit: kept through the appends
        Model locked = _model;
        locked.phase(Phase::Assembly)->tree.nodes[0].locked = true;
        QVERIFY(!live.retrainUnavailableReason().isEmpty());
        QSignalSpy finished(&live, &TreeEditorWidget::retrainingFinished);
        QStringList seen;
        for (const Trial& t : arriving) {
            growing.trials.push_back(t);
            live.appendTrials(growing, growing.trials.size() - 1);
            TreeEditorWidget whole;
            whole.setSelection(&selection);
            whole.resize(1200, 700);
            whole.setModel(locked, &growing, _model.settings);
            const QStringList expected = derivedFromData(whole);
            QCOMPARE(derivedFromData(live), expected);
            seen << expected.front();
            QCOMPARE(live.undoStack()->count(), 1);
            QVERIFY(jsonOf(live.model()) == jsonOf(locked));
            // Back at the tree's own trials: a retraining starts, and the next trial does not stop it.
            if (t.id == _data.trials.back().id) QVERIFY(live.retrainSubtree(Phase::ProbePx, 0));
        }
        QVERIFY(seen[0].contains(QStringLiteral("(31 labelled trials) are not the 32 trials")));
        QCOMPARE(seen[1], QStringLiteral("assembly: '' path "));          // retraining allowed, no path yet
        QVERIFY2(seen[2].startsWith(QStringLiteral("assembly: '' path 0 ")), qPrintable(seen[2])); // the selected trial's
        QVERIFY(seen[3].contains(QStringLiteral("(33 labelled trials)")));
        QVERIFY(seen[4].contains(QStringLiteral("trial live-short, phase assembly")));
        QCOMPARE(seen[5], seen[4]);
        QVERIFY(finished.count() == 1 || finished.wait(kRetrainTimeoutMs));
        QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
        QCOMPARE(live.undoStack()->count(), 2);
        // Another dataset (not the one shown, grown) is taken whole.
        live.appendTrials(_data, 0);
        live.setCurrentPhase(Phase::Assembly);
        QVERIFY(live.retrainUnavailableReason().isEmpty());
    }

    void retrainingCanBeCancelled() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        const std::string before = jsonOf(w.model());
        QVERIFY(w.retrainSubtree(Phase::Assembly, 0));
        QVERIFY(w.isRetraining());
        QVERIFY(!w.retrainSubtree(Phase::Assembly, 0)); // one at a time
        w.cancelRetraining();
        QVERIFY(finished.wait(kRetrainTimeoutMs));
        QCOMPARE(finished.last().at(0).toBool(), false);
        QVERIFY(finished.last().at(1).toString().contains(QStringLiteral("cancelled")));
        QCOMPARE(w.undoStack()->count(), 0);
        QVERIFY(jsonOf(w.model()) == before);
    }

    void withoutTrainingDataOnlyLockAndCollapse() {
        TreeEditorWidget w;
        w.setModel(_model);
        QVERIFY(!w.retrainUnavailableReason().isEmpty());
        QVERIFY(!w.retrainSubtree(Phase::Assembly, 0));
        QVERIFY(!w.chooseCandidate(Phase::Assembly, 0, 1));
        QVERIFY(w.setNodeLocked(Phase::Assembly, 0, true));
        QVERIFY(w.setSubtreeCollapsed(Phase::Assembly, 0, true));
        QCOMPARE(w.undoStack()->count(), 2);
        // Data that are not the tree's training trials are refused too.
        testing::SyntheticSpec other;
        other.states = {1, 2, 3, 4};
        other.trialsPerState = 5;
        const Dataset wrong = testing::syntheticDataset(other);
        w.setModel(_model, &wrong, _model.settings);
        QVERIFY(w.retrainUnavailableReason().contains(QStringLiteral("not the")));
    }

    void dirtyMarkerAndDiffAgainstTheDeployedModel() {
        TreeEditorWidget w;
        w.setModel(_model, &_data, _model.settings);
        QSignalSpy dirty(&w, &TreeEditorWidget::dirtyChanged);
        QSignalSpy finished(&w, &TreeEditorWidget::retrainingFinished);
        w.setDeployedModel(_model);
        QVERIFY(!w.isDirty());
        QVERIFY(w.deployedDiff().isEmpty());
        QVERIFY(retrainingEdit(w, finished, w.chooseCandidate(Phase::Assembly, 0, 1)));
        QVERIFY(w.isDirty());
        QCOMPARE(dirty.count(), 1);
        QCOMPARE(dirty.last().at(0).toBool(), true);
        const QStringList diff = w.deployedDiff();
        QVERIFY(!diff.isEmpty());
        QVERIFY2(diff.first().contains(QStringLiteral("assembly #0")) && diff.first().contains(QStringLiteral("split")),
                 qPrintable(diff.join('\n')));
        // The structural changes name added and removed nodes (by state set) unless the new
        // split happens to produce the same sets.
        const auto changes = diffModels(_model, w.model());
        QVERIFY(std::any_of(changes.begin(), changes.end(), [](const TreeNodeChange& c) {
            return c.kind == TreeNodeChange::Kind::SplitChanged && c.nodeId == 0;
        }));
        // Undo: clean again, no diff.
        w.undoStack()->undo();
        QVERIFY(!w.isDirty());
        QCOMPARE(dirty.last().at(0).toBool(), false);
        QVERIFY(w.deployedDiff().isEmpty());
        // A window that hands the edited model back (mirroring modelEdited) keeps the history.
        QVERIFY(w.setNodeLocked(Phase::Assembly, 0, true));
        const int commands = w.undoStack()->count();
        w.setModel(w.model(), &_data);
        QCOMPARE(w.undoStack()->count(), commands);
        QVERIFY(w.isDirty());
        w.undoStack()->undo();
        QVERIFY(!w.isDirty());
        // Lock is an edit too; deploying the edited model clears the marker.
        QVERIFY(w.setNodeLocked(Phase::Assembly, 0, true));
        QVERIFY(w.isDirty());
        QVERIFY(w.deployedDiff().join('\n').contains(QStringLiteral("locked")));
        w.setDeployedModel(w.model());
        QVERIFY(!w.isDirty());
        QVERIFY(w.deployedDiff().isEmpty());
        // A fold is not a model edit.
        QVERIFY(w.setSubtreeCollapsed(Phase::Assembly, 0, true));
        QVERIFY(!w.isDirty());
    }

    void decisionPathIsHighlighted() {
        TreeEditorWidget w;
        QVERIFY(showWithModel(w));
        IdentifySettings settings;
        settings.accuracyThreshold = 0.9;
        const Trial& trial = _data.trials.front();
        const Decision d = identifyTrial(_model, trial.phases, settings, trial.id);
        QVERIFY(!d.assembly.visits.empty());
        w.setDecision(d, settings);
        const TreeCanvas* canvas = w.canvas();
        const Tree& tree = _model.phase(Phase::Assembly)->tree;
        // The badges follow the core's rule (the model's choice applied): some node is marked
        // exactly when the path is uncertain, and the marked ones are those under the thresholds.
        const IdentifySettings effective = effectiveSettings(d.assembly, settings);
        const bool uncertain = d.assembly.uncertain(settings);
        bool anyMarked = false;
        int at = 0;
        for (const NodeVisit& v : d.assembly.visits) {
            QCOMPARE(v.nodeId, at);
            QVERIFY(canvas->isOnPath(at));
            const bool under = uncertain && (effective.probabilityThreshold ? v.nodeId == d.assembly.visits.back().nodeId
                                                                            : v.underThresholds(effective));
            QCOMPARE(canvas->isUnderThreshold(at), under);
            anyMarked = anyMarked || canvas->isUnderThreshold(at);
            QVERIFY2(canvas->pathBadge(at).contains(QString::number(v.probability, 'f', 2)), qPrintable(canvas->pathBadge(at)));
            at = v.positiveSide ? tree.node(at).positiveChild : tree.node(at).negativeChild;
        }
        QCOMPARE(anyMarked, uncertain);
        QVERIFY(canvas->isOnPath(at));
        QCOMPARE(tree.node(at).leafState(), d.assembly.state);
        // Nodes off the path are not highlighted.
        int off = 0;
        for (const auto& n : tree.nodes)
            if (!canvas->isOnPath(n.id)) ++off;
        QCOMPARE(off, int(tree.nodes.size()) - int(d.assembly.visits.size()) - 1);
        // The highlight is drawn: the path colour (blue) at the top edge of the leaf's box.
        const QImage image = w.canvas()->grab().toImage();
        const QRect leafBox = canvas->nodeRect(at);
        bool blue = false;
        for (int y = leafBox.top() - 2; y <= leafBox.top() + 2; ++y) {
            const QColor c = image.pixelColor(leafBox.center().x(), y);
            blue = blue || (c.blue() > 120 && c.red() < 80);
        }
        QVERIFY(blue);
        // Another phase shows its own path (or none), clearing removes it.
        w.setCurrentPhase(Phase::ProbePx);
        QCOMPARE(canvas->isOnPath(0), d.probePx.has_value());
        w.clearDecision();
        QVERIFY(!canvas->isOnPath(0));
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

QTEST_MAIN(TestTreeEditor)
#include "tst_widget_treeeditor.moc"
