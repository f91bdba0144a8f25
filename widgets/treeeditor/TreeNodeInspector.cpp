// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeNodeInspector.h"

#include "common/ChannelText.h"
#include "common/PhaseText.h"
#include "common/StateText.h"

#include "treeeditor/AccuracyScale.h"
#include "treeeditor/TreeDiff.h"

#include "method/Channel.h"
#include "method/State.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace snapid::widgets {

namespace {

enum Column { RankColumn, ComponentColumn, PositiveColumn, RestColumn, Eq1Column, BalancedColumn, ColumnCount };
constexpr int kCellMargins = 8; // a cell's text margins, both sides

// The columns that give way, in this order, when the inspector is too narrow for all of them.
constexpr Column kOptionalColumns[] = {BalancedColumn, RestColumn};


std::vector<int> complementOf(const std::vector<int>& all, const std::vector<int>& part) {
    std::vector<int> rest;
    std::set_difference(all.begin(), all.end(), part.begin(), part.end(), std::back_inserter(rest));
    return rest;
}

} // namespace

TreeNodeInspector::TreeNodeInspector(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    _header = new QLabel(this);
    QFont bold = _header->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.1);
    _header->setFont(bold);
    // Long titles wrap instead of widening the inspector: the tree's canvas beside it keeps room.
    _header->setWordWrap(true);
    _details = new QLabel(this);
    _details->setWordWrap(true);
    _details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(_header);
    layout->addWidget(_details);

    auto* editRow = new QHBoxLayout;
    _lock = new QCheckBox(this);
    _collapse = new QCheckBox(this);
    _retrain = new QPushButton(this);
    editRow->addWidget(_lock);
    editRow->addWidget(_collapse);
    editRow->addStretch();
    editRow->addWidget(_retrain);
    layout->addLayout(editRow);

    auto* moveRow = new QHBoxLayout;
    _moveState = new QComboBox(this);
    _moveState->setObjectName(QStringLiteral("moveStateBox"));
    // As wide as its longest item: the inspector's minimum width keeps the state's text whole.
    _moveState->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    _move = new QPushButton(this);
    moveRow->addWidget(_moveState, 1);
    moveRow->addWidget(_move);
    layout->addLayout(moveRow);

    _candidatesTitle = new QLabel(this);
    _candidatesTitle->setWordWrap(true);
    layout->addWidget(_candidatesTitle);
    _table = new QTableWidget(0, ColumnCount, this);
    _table->setSelectionBehavior(QAbstractItemView::SelectRows);
    _table->setSelectionMode(QAbstractItemView::SingleSelection);
    _table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    _table->verticalHeader()->setVisible(false);
    // The state sets share the room the numbers leave; what a narrow column cuts is in the tooltip.
    _table->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed); // sized by _fitColumns
    _table->horizontalHeader()->setSectionResizeMode(PositiveColumn, QHeaderView::Stretch);
    _table->horizontalHeader()->setSectionResizeMode(RestColumn, QHeaderView::Stretch);
    _table->viewport()->installEventFilter(this);
    layout->addWidget(_table, 1);
    _useSplit = new QPushButton(this);
    layout->addWidget(_useSplit, 0, Qt::AlignRight);
    _hint = new QLabel(this);
    _hint->setWordWrap(true);
    _hint->setStyleSheet(QStringLiteral("color: #775500"));
    layout->addWidget(_hint);

    connect(_table, &QTableWidget::itemSelectionChanged, this, &TreeNodeInspector::_updateButtons);
    connect(_table, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        if (_useSplit->isEnabled() && row != _currentRow) emit candidateChosen(row);
    });
    connect(_useSplit, &QPushButton::clicked, this, [this] {
        const int row = _table->currentRow();
        if (row >= 0) emit candidateChosen(row);
    });
    connect(_move, &QPushButton::clicked, this, [this] {
        if (_moveState->currentIndex() >= 0) emit moveStateRequested(_moveState->currentData().toInt());
    });
    connect(_retrain, &QPushButton::clicked, this, &TreeNodeInspector::retrainRequested);
    connect(_lock, &QCheckBox::toggled, this, &TreeNodeInspector::lockToggled);
    connect(_collapse, &QCheckBox::toggled, this, &TreeNodeInspector::collapseToggled);
    retranslateUi();
    clear();
}

QSize TreeNodeInspector::sizeHint() const { return QSize(420, 520); }

bool TreeNodeInspector::eventFilter(QObject* watched, QEvent* event) {
    if (watched == _table->viewport() && event->type() == QEvent::Resize) _fitColumns();
    return QWidget::eventFilter(watched, event);
}

int TreeNodeInspector::_columnWidth(int column) const {
    // The header's text as QHeaderView paints it: inside the style's margins, less 4 px it elides by
    // (sectionSizeHint measures some CJK fallback glyphs narrower than they are drawn).
    const QHeaderView* header = _table->horizontalHeader();
    const QString title = _table->horizontalHeaderItem(column) ? _table->horizontalHeaderItem(column)->text() : QString();
    const int margin = header->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, header);
    int width = std::max(header->sectionSizeHint(column),
                         QFontMetrics(header->font()).horizontalAdvance(title) + 2 * margin + 6);
    for (int row = 0; row < _table->rowCount(); ++row)
        if (const QTableWidgetItem* item = _table->item(row, column))
            width = std::max(width, QFontMetrics(item->font()).horizontalAdvance(item->text()) + kCellMargins);
    return width;
}

int TreeNodeInspector::_naturalWidth() const {
    int total = 0;
    for (int col = 0; col < ColumnCount; ++col)
        if (!_table->isColumnHidden(col)) total += _columnWidth(col);
    return total;
}

/// All columns when they fit the table's width, else without the optional ones (their values stay
/// in each row's tooltip): the table never scrolls sideways at the dock's default width.
void TreeNodeInspector::_fitColumns() {
    const int room = _table->viewport()->width();
    for (Column col : kOptionalColumns) _table->setColumnHidden(col, false);
    for (Column col : kOptionalColumns) {
        if (_naturalWidth() <= room) break;
        _table->setColumnHidden(col, true);
    }
    for (int col : {RankColumn, ComponentColumn, Eq1Column, BalancedColumn})
        if (!_table->isColumnHidden(col)) _table->horizontalHeader()->resizeSection(col, _columnWidth(col));
}

void TreeNodeInspector::retranslateUi() {
    _table->setHorizontalHeaderLabels({tr("Rank"), tr("Comp."), tr("C (+)"), tr("Rest (\u2212)"), tr("eq. (1)"),
                                       tr("Balanced")});
    _useSplit->setText(tr("Use this split"));
    _useSplit->setToolTip(tr("Rebuild this node's subtree with the selected candidate split"));
    // Short, beside the combo whose items say where the state goes ("state 3 → rest (−)").
    _move->setText(tr("Move"));
    _move->setToolTip(tr("Keep the component, move the chosen state to the other child, rebuild below"));
    _moveState->setToolTip(tr("The state to move to the other side of the split: C (+) or the rest (\u2212)"));
    _retrain->setText(tr("Retrain subtree"));
    _retrain->setToolTip(tr("Grow this node's subtree again from the training data; locked nodes keep their split"));
    _lock->setText(tr("Lock"));
    _lock->setToolTip(tr("Retraining keeps this node's split"));
    _collapse->setText(tr("Collapse"));
    _collapse->setToolTip(tr("Hide the subtree under this node in the drawing (the model does not change)"));
    // Short, so that it takes one line beside the canvas; what is ranked, in its tooltip.
    _candidatesTitle->setText(tr("Ranked candidate splits"));
    _candidatesTitle->setToolTip(tr("Ranked candidate splits (component \u00d7 bipartition, eq. (1) of the selection scheme)"));
    _refresh();
}

void TreeNodeInspector::clear() {
    _node.reset();
    _refresh();
}

void TreeNodeInspector::showNode(Phase phase, const TreeNode& node, bool folded, bool canRetrain, bool busy) {
    TreeNode copy = node;
    copy.fpca.reset();
    copy.classifier = {};
    _node = std::move(copy);
    _phase = phase;
    _folded = folded;
    _canRetrain = canRetrain;
    _busy = busy;
    _refresh();
}

int TreeNodeInspector::candidateCount() const { return _table->rowCount(); }

double TreeNodeInspector::candidateScore(int row) const {
    const QTableWidgetItem* item = _table->item(row, Eq1Column);
    return item ? item->data(Qt::UserRole).toDouble() : 0.0;
}

void TreeNodeInspector::_refresh() {
    const QSignalBlocker blockTable(_table);
    const QSignalBlocker blockLock(_lock);
    const QSignalBlocker blockCollapse(_collapse);
    _table->setRowCount(0);
    _moveState->clear();
    _currentRow = -1;
    if (!_node) {
        _header->setText(tr("No node selected"));
        _details->setText(tr("Click a node of the tree to inspect it."));
        _lock->setChecked(false);
        _collapse->setChecked(false);
        _hint->clear();
        _updateButtons();
        return;
    }
    const TreeNode& n = *_node;
    const QString phase = phaseLabelText(_phase);
    if (n.isLeaf()) {
        _header->setText(tr("Leaf #%1 (%2)").arg(n.id).arg(phase));
        _details->setText(tr("State %1<br>%2 training trials reach it.")
                              .arg(stateLabelText(n.leafState()).toHtmlEscaped())
                              .arg(n.sampleCount()));
    } else {
        _header->setText(tr("Node #%1 (%2): %3").arg(n.id).arg(phase, channelLabelText(n.component)));
        const QColor c = accuracyColor(n.looAccuracy);
        _details->setText(
            tr("Split %1<br>LOO eq. (1) <b style=\"color:%2\">%3 %</b>, LOO balanced %4 %, selection eq. (1) %5 %<br>"
               "%6 training trials")
                .arg(splitText(n.component, n.positiveStates, n.negativeStates).toHtmlEscaped(), c.darker(120).name())
                .arg(100.0 * n.looAccuracy, 0, 'f', 1)
                .arg(100.0 * n.looBalancedAccuracy, 0, 'f', 1)
                .arg(100.0 * n.selectionAccuracy, 0, 'f', 1)
                .arg(n.sampleCount()));
        _fillCandidates(n);
        for (int s : n.states) {
            const bool positive = std::binary_search(n.positiveStates.begin(), n.positiveStates.end(), s);
            // Moving the only state of a side would leave that side empty.
            if ((positive ? n.positiveStates : n.negativeStates).size() < 2) continue;
            _moveState->addItem(positive ? tr("state %1 \u2192 rest (\u2212)").arg(s) : tr("state %1 \u2192 C (+)").arg(s), s);
        }
    }
    _lock->setChecked(n.locked);
    _collapse->setChecked(_folded);
    if (!_canRetrain && !n.isLeaf())
        _hint->setText(tr("No training data were given with this model: only lock and collapse are available."));
    else if (_busy)
        _hint->setText(tr("A retraining is running; edits wait until it ends."));
    else
        _hint->clear();
    _updateButtons();
}

/// One table row per split candidate, the current split's in bold; _currentRow becomes its row.
void TreeNodeInspector::_fillCandidates(const TreeNode& n) {
    _table->setRowCount(static_cast<int>(n.candidates.size()));
    for (size_t i = 0; i < n.candidates.size(); ++i) {
        const SplitCandidate& cand = n.candidates[i];
        const auto rest = complementOf(n.states, cand.positiveStates);
        const bool current = cand.component == n.component &&
                             (cand.positiveStates == n.positiveStates || cand.positiveStates == n.negativeStates);
        const int row = static_cast<int>(i);
        if (current && _currentRow < 0) _currentRow = row;
        const QString cells[ColumnCount] = {
            current ? tr("%1 \u2713").arg(i + 1) : QString::number(i + 1),
            channelLabelText(cand.component),
            stateSetText(cand.positiveStates),
            stateSetText(rest),
            QString::number(cand.eq1, 'f', 4),
            QString::number(cand.balanced, 'f', 4),
        };
        // The whole candidate in every cell's tooltip: a cut or hidden column's text stays readable.
        QString tip = tr("Rank %1: %2, C (+) %3 | rest (\u2212) %4\neq. (1) %5 \u00b7 balanced %6")
                          .arg(i + 1)
                          .arg(cells[ComponentColumn], cells[PositiveColumn], cells[RestColumn], cells[Eq1Column],
                               cells[BalancedColumn]);
        if (current) tip += QLatin1Char('\n') + tr("The node's current split.");
        for (int col = 0; col < ColumnCount; ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            item->setToolTip(tip);
            if (col == Eq1Column) {
                item->setData(Qt::UserRole, cand.eq1);
                item->setBackground(accuracyColor(cand.eq1).lighter(150));
            }
            if (current) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
            }
            _table->setItem(row, col, item);
        }
    }
    _fitColumns();
}

void TreeNodeInspector::_updateButtons() {
    const bool internal = _node && !_node->isLeaf();
    const bool edit = internal && _canRetrain && !_busy;
    const int row = _table->currentRow();
    _useSplit->setEnabled(edit && row >= 0 && row != _currentRow);
    _retrain->setEnabled(edit);
    // Moving a state must leave both sides non-empty.
    _move->setEnabled(edit && _moveState->count() > 0);
    _moveState->setEnabled(edit && _moveState->count() > 0);
    _lock->setEnabled(internal && !_busy);
    _collapse->setEnabled(internal);
}

} // namespace snapid::widgets
