// SPDX-License-Identifier: Apache-2.0
// Editing a tree: every edit undoes to the exact model and redoes (also from the window's Edit
// menu), the editor's shortcuts, locks that survive retraining, cancelling a retraining, what is
// left without training data, and the dirty marker and diff against the deployed model.
#include "TreeEditorFixtures.h"

#include "common/FocusUndoGroup.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeDiff.h"

#include <QAction>
#include <QScopeGuard>
#include <QSet>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

using namespace snapid;
using namespace snapid::widgets;
using namespace snapid::widgets::treeeditor_test;

class TestTreeEditorEditing : public QObject, TreeEditorFixture {
    Q_OBJECT

private slots:
    void initTestCase() { setUpSuite("tst_widget_treeeditor_editing"); }
    void init() { resetViewSettings(); }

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
};

QTEST_MAIN(TestTreeEditorEditing)
#include "tst_widget_treeeditor_editing.moc"
