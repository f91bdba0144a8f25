// SPDX-License-Identifier: Apache-2.0
// The inspector of one tree node (TreeNode <-> TreeNodeInspector): its split and accuracies, its
// ranked candidate splits, and the edit requests (use a candidate, move a state, retrain, lock,
// collapse) that the tree editor turns into undoable commands.
#pragma once

#include "method/Phase.h"
#include "method/Tree.h"

#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace snapid::widgets {

class TreeNodeInspector : public QWidget {
    Q_OBJECT
public:
    explicit TreeNodeInspector(QWidget* parent = nullptr);

    /// Shows `node` of `phase`. `canRetrain`: training data are there (otherwise only lock and
    /// collapse are offered); `busy`: a retraining runs, edits wait.
    void showNode(Phase phase, const TreeNode& node, bool folded, bool canRetrain, bool busy);
    void clear();
    bool hasNode() const { return _node.has_value(); }

    /// The candidate list as shown: one row per candidate, in the node's ranked order.
    QTableWidget* candidateTable() const { return _table; }
    int candidateCount() const;
    double candidateScore(int row) const; ///< eq. (1) of the row's candidate
    /// The row of the node's current split, or -1 when the list does not hold it.
    int currentSplitRow() const { return _currentRow; }

    void retranslateUi();
    QSize sizeHint() const override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

signals:
    void candidateChosen(int candidateIndex);
    void moveStateRequested(int state);
    void retrainRequested();
    void lockToggled(bool locked);
    void collapseToggled(bool folded);

private:
    void _refresh();
    void _fillCandidates(const TreeNode& n);
    int _columnWidth(int column) const; ///< its header and cells whole
    int _naturalWidth() const; ///< of the shown columns, their headers and cells whole
    void _fitColumns();
    void _updateButtons();

    std::optional<TreeNode> _node; ///< what is shown (without its classifier)
    Phase _phase = Phase::Assembly;
    bool _folded = false;
    bool _canRetrain = false;
    bool _busy = false;
    int _currentRow = -1;

    QLabel* _header = nullptr;
    QLabel* _details = nullptr;
    QLabel* _candidatesTitle = nullptr;
    QTableWidget* _table = nullptr;
    QPushButton* _useSplit = nullptr;
    QComboBox* _moveState = nullptr;
    QPushButton* _move = nullptr;
    QPushButton* _retrain = nullptr;
    QCheckBox* _lock = nullptr;
    QCheckBox* _collapse = nullptr;
    QLabel* _hint = nullptr;
};

} // namespace snapid::widgets
