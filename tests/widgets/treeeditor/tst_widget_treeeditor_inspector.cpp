// SPDX-License-Identifier: Apache-2.0
// The tree editor's node inspector: a click selects a node and lists its ranked candidates, the
// inspector's own controls (Use this split, Lock) make the edits, and a splitter state that
// folded the inspector away does not hide it.
#include "TreeEditorFixtures.h"

#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeNodeInspector.h"

#include <QCheckBox>
#include <QImage>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QUndoStack>

using namespace snapid;
using namespace snapid::widgets;
using namespace snapid::widgets::treeeditor_test;

class TestTreeEditorInspector : public QObject, TreeEditorFixture {
    Q_OBJECT

private slots:
    void initTestCase() { setUpSuite("tst_widget_treeeditor_inspector"); }
    void init() { resetViewSettings(); }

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
};

QTEST_MAIN(TestTreeEditorInspector)
#include "tst_widget_treeeditor_inspector.moc"
