// SPDX-License-Identifier: Apache-2.0
#include "trialbrowser/TrialBrowserWidget.h"

#include "common/StateColors.h"
#include "common/TrialSelection.h"
#include "trialbrowser/TrialFilterProxy.h"
#include "trialbrowser/TrialSnapshotPreview.h"
#include "trialbrowser/TrialTableModel.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QSettings>
#include <QSplitter>
#include <QStyle>
#include <QStyleOptionHeader>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace snapid::widgets {

namespace {
const char* kSettingsGroup = "views/trialbrowser";

/// The width a section of `header` needs to show `text` whole, with the sort indicator on (any
/// column may become the sorted one); QHeaderView's own hint reserves the indicator's room
/// beside the text even in styles that draw it above, which pushed "Outcome" out of the view.
int headerWidthFor(const QHeaderView& header, const QString& text) {
    QStyleOptionHeader option;
    option.initFrom(&header);
    option.orientation = Qt::Horizontal;
    option.sortIndicator = QStyleOptionHeader::SortDown;
    option.rect = QRect(0, 0, 1000, header.height());
    const QRect label = header.style()->subElementRect(QStyle::SE_HeaderLabel, &option, &header);
    // QHeaderView::paintSection elides the text to the label's width less 4 px.
    return header.fontMetrics().horizontalAdvance(text) + 4 + (option.rect.width() - label.width());
}

QIcon swatch(const QColor& color) {
    QPixmap pixmap(16, 16);
    pixmap.fill(color);
    return QIcon(pixmap);
}
} // namespace

TrialBrowserWidget::TrialBrowserWidget(QWidget* parent) : QWidget(parent) {
    _model = new TrialTableModel(this);
    _proxy = new TrialFilterProxy(this);
    _proxy->setSourceModel(_model);

    _filter = new QLineEdit(this);
    _filter->setClearButtonEnabled(true);
    _filter->setObjectName(QStringLiteral("trialFilter"));
    _stateBox = new QComboBox(this);
    _stateBox->setObjectName(QStringLiteral("stateFilter"));
    _count = new QLabel(this);

    _table = new QTableView(this);
    _table->setObjectName(QStringLiteral("trialTable"));
    _table->setModel(_proxy);
    _table->setSelectionBehavior(QAbstractItemView::SelectRows);
    _table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    _table->setSortingEnabled(true);
    _table->sortByColumn(TrialTableModel::IdColumn, Qt::AscendingOrder);
    _table->verticalHeader()->hide();
    _table->horizontalHeader()->setStretchLastSection(true);
    _table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    // Column widths from the font, not pixels (high-DPI clean); the user's widths are restored below.
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    _table->horizontalHeader()->setDefaultSectionSize(em * 5);
    _table->horizontalHeader()->setMinimumSectionSize(em * 2);
    _table->setColumnWidth(TrialTableModel::IdColumn, em * 6);
    _table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + em / 2);
    _table->setContextMenuPolicy(Qt::ActionsContextMenu);
    _table->setAlternatingRowColors(false);
    _table->setTextElideMode(Qt::ElideMiddle); // ids differ at their end ("run_r0003_a2")

    createActions();

    auto* stateRow = new QHBoxLayout;
    stateRow->addWidget(_stateBox, 1);
    stateRow->addWidget(_count);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(_filter);
    layout->addLayout(stateRow);
    _preview = new TrialSnapshotPreview(this);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->setObjectName(QStringLiteral("trialBrowserSplit"));
    split->setChildrenCollapsible(false);
    split->addWidget(_table);
    split->addWidget(_preview);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    layout->addWidget(split, 1);

    retranslateUi();

    connect(_filter, &QLineEdit::textChanged, this, [this](const QString& text) {
        _proxy->setTextFilter(text);
        updateCount();
    });
    connect(_stateBox, &QComboBox::currentIndexChanged, this, [this] {
        _proxy->setStateFilter(_stateBox->currentData().toInt());
        updateCount();
    });
    connect(_table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &TrialBrowserWidget::onViewSelectionChanged);
    connect(_proxy, &QAbstractItemModel::modelReset, this, &TrialBrowserWidget::updateCount);
    connect(_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &TrialBrowserWidget::updateSnapshotPreview);

    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    QHeaderView* header = _table->horizontalHeader();
    _userColumnLayout = header->restoreState(settings.value(QStringLiteral("header")).toByteArray());
    widenColumnsToHeaders();
    updateCount();
    updateActions();
}

// Exclude (Delete) and include (Shift+Delete), on the table and in its context menu.
void TrialBrowserWidget::createActions() {
    _exclude = new QAction(this);
    _exclude->setShortcut(QKeySequence::Delete);
    _exclude->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    _include = new QAction(this);
    _include->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_Delete));
    _include->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    _table->addAction(_exclude);
    _table->addAction(_include);
    addAction(_exclude);
    addAction(_include);
    connect(_exclude, &QAction::triggered, this, [this] {
        const QStringList ids = selectedTrialIds();
        if (!ids.isEmpty()) emit excludeRequested(ids);
    });
    connect(_include, &QAction::triggered, this, [this] {
        const QStringList ids = selectedTrialIds();
        if (!ids.isEmpty()) emit includeRequested(ids);
    });
}

TrialBrowserWidget::~TrialBrowserWidget() {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    settings.setValue(QStringLiteral("header"), _table->horizontalHeader()->saveState());
}

void TrialBrowserWidget::retranslateUi() {
    _filter->setPlaceholderText(tr("Filter trials (id or outcome)"));
    _filter->setToolTip(tr("Shows the trials whose id or outcome contains this text"));
    _stateBox->setToolTip(tr("Shows the trials of one state only"));
    const int current = _stateBox->currentIndex();
    const QSignalBlocker block(_stateBox);
    _stateBox->clear();
    _stateBox->addItem(tr("All states"), TrialFilterProxy::kAnyState);
    _stateBox->addItem(swatch(stateColor(std::nullopt)), tr("Unlabelled"), TrialFilterProxy::kUnlabelled);
    const QString names[] = {tr("success"),          tr("dx > 0"),          tr("dx < 0"),
                             tr("dθz > 0"),          tr("dθz < 0"),         tr("dx > 0, dθz > 0"),
                             tr("dx > 0, dθz < 0"),  tr("dx < 0, dθz > 0"), tr("dx < 0, dθz < 0")};
    for (int state = 1; state <= 9; ++state)
        _stateBox->addItem(swatch(stateColor(state)), tr("(%1) %2").arg(state).arg(names[state - 1]), state);
    _stateBox->setCurrentIndex(current < 0 ? 0 : current);
    _exclude->setText(tr("E&xclude from training"));
    _exclude->setToolTip(tr("Excludes the selected trials from training (undoable)"));
    _include->setText(tr("&Include in training"));
    _include->setToolTip(tr("Includes the selected excluded trials again (undoable)"));
    widenColumnsToHeaders(); // the headers' new words
    updateCount();
}

void TrialBrowserWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

QSize TrialBrowserWidget::sizeHint() const {
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    return {em * 28, em * 30};
}

void TrialBrowserWidget::setDataset(const snapid::Dataset* dataset) {
    _model->setDataset(dataset);
    // Until the user sizes the columns, they fit the first rows' texts (and their headers).
    if (!_userColumnLayout && _model->rowCount() > 0) {
        const auto* view = static_cast<const QAbstractItemView*>(_table);
        for (int column = 0; column < TrialTableModel::ColumnCount; ++column)
            _table->setColumnWidth(column, std::max(view->sizeHintForColumn(column),
                                                    headerWidthFor(*_table->horizontalHeader(),
                                                                   _model->headerData(column, Qt::Horizontal).toString())));
        _userColumnLayout = true;
    }
    widenIdColumn();
    mirrorSelection(); // the rows are new: select what the shared selection holds
    updateCount();
    _preview->reload(); // a reloaded dataset may have new snapshots
    updateSnapshotPreview();
}

void TrialBrowserWidget::appendTrials(const snapid::Dataset& dataset, std::size_t first) {
    if (!_userColumnLayout || !_model->appendTrials(dataset, first)) {
        setDataset(&dataset); // the columns never fitted yet, or not a continuation of the rows shown
        return;
    }
    // Only the new ids can widen the id column (measuring the column reads up to 1000 rows).
    int idWidth = 0;
    for (std::size_t i = first; i < dataset.trials.size(); ++i)
        idWidth = std::max(idWidth, _table->sizeHintForIndex(_proxy->mapFromSource(
                                        _model->index(static_cast<int>(i), TrialTableModel::IdColumn))).width());
    if (_table->columnWidth(TrialTableModel::IdColumn) < idWidth) _table->setColumnWidth(TrialTableModel::IdColumn, idWidth);
    // The rows shown keep their selection; a new one may be named by the shared selection.
    bool named = false;
    for (std::size_t i = first; i < dataset.trials.size() && _selection && !named; ++i) {
        const QString id = QString::fromStdString(dataset.trials[i].id);
        named = _selection->isSelected(id) || _selection->current() == id;
    }
    if (named) mirrorSelection();
    updateCount();
}

void TrialBrowserWidget::widenColumnsToHeaders() {
    // No width cuts a header ("Outco…"): not a saved one (another font or language), not the
    // defaults before the first rows size the columns, not after a language change.
    QHeaderView* header = _table->horizontalHeader();
    for (int column = 0; column < TrialTableModel::ColumnCount; ++column) {
        const int needed = headerWidthFor(*header, _model->headerData(column, Qt::Horizontal).toString());
        if (!header->isSectionHidden(column) && header->sectionSize(column) < needed) header->resizeSection(column, needed);
    }
}

void TrialBrowserWidget::widenIdColumn() {
    // Longer ids (a run's trials added later) widen the id column, whatever its saved width.
    const int idWidth = static_cast<const QAbstractItemView*>(_table)->sizeHintForColumn(TrialTableModel::IdColumn);
    if (_table->columnWidth(TrialTableModel::IdColumn) < idWidth) _table->setColumnWidth(TrialTableModel::IdColumn, idWidth);
}

void TrialBrowserWidget::setDatasetFolder(const QString& folder) {
    _preview->setDatasetFolder(folder);
    updateSnapshotPreview();
}

QString TrialBrowserWidget::datasetFolder() const { return _preview->datasetFolder(); }

void TrialBrowserWidget::updateSnapshotPreview() {
    _preview->showTrial(_table->currentIndex().data(TrialTableModel::TrialIdRole).toString());
}

void TrialBrowserWidget::setExcludedTrials(const QSet<QString>& ids) {
    _model->setExcludedTrials(ids);
    updateActions();
}

void TrialBrowserWidget::setSelection(TrialSelection* selection) {
    if (_selection) disconnect(_selection, nullptr, this, nullptr);
    _selection = selection;
    if (_selection) {
        connect(_selection, &TrialSelection::selectionChanged, this, &TrialBrowserWidget::mirrorSelection);
        connect(_selection, &TrialSelection::currentChanged, this, &TrialBrowserWidget::mirrorSelection);
    }
    mirrorSelection();
}

void TrialBrowserWidget::setTextFilter(const QString& text) { _filter->setText(text); }

void TrialBrowserWidget::setStateFilter(int state) {
    const int index = _stateBox->findData(state);
    if (index >= 0) _stateBox->setCurrentIndex(index);
}

int TrialBrowserWidget::visibleTrialCount() const { return _proxy->rowCount(); }

QStringList TrialBrowserWidget::selectedTrialIds() const {
    QModelIndexList rows = _table->selectionModel()->selectedRows(TrialTableModel::IdColumn);
    std::sort(rows.begin(), rows.end(), [](const QModelIndex& a, const QModelIndex& b) { return a.row() < b.row(); });
    QStringList ids;
    for (const QModelIndex& index : rows) ids << index.data(TrialTableModel::TrialIdRole).toString();
    return ids;
}

void TrialBrowserWidget::mirrorSelection() {
    if (!_selection || _mirroring) return;
    _mirroring = true;
    QItemSelection rows;
    for (const QString& id : _selection->selected()) {
        const int sourceRow = _model->rowOf(id);
        if (sourceRow < 0) continue;
        const QModelIndex proxyIndex = _proxy->mapFromSource(_model->index(sourceRow, 0));
        if (proxyIndex.isValid())
            rows.select(proxyIndex, proxyIndex.siblingAtColumn(TrialTableModel::ColumnCount - 1));
    }
    QItemSelectionModel* model = _table->selectionModel();
    model->select(rows, QItemSelectionModel::ClearAndSelect);
    const int currentRow = _model->rowOf(_selection->current());
    if (currentRow >= 0) {
        const QModelIndex current = _proxy->mapFromSource(_model->index(currentRow, 0));
        if (current.isValid()) {
            model->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
            _table->scrollTo(current);
        }
    }
    _mirroring = false;
    updateActions();
}

void TrialBrowserWidget::onViewSelectionChanged() {
    updateActions();
    if (_mirroring || !_selection) return;
    _mirroring = true;
    const QStringList ids = selectedTrialIds();
    const QString current = _table->currentIndex().data(TrialTableModel::TrialIdRole).toString();
    _selection->select(ids, ids.contains(current) ? current : QString());
    _mirroring = false;
}

void TrialBrowserWidget::updateCount() {
    _count->setText(tr("%1 of %2 trials").arg(_proxy->rowCount()).arg(_model->rowCount()));
}

void TrialBrowserWidget::updateActions() {
    bool anyExcluded = false, anyIncluded = false;
    for (const QString& id : selectedTrialIds()) {
        if (_model->excludedTrials().contains(id))
            anyExcluded = true;
        else
            anyIncluded = true;
    }
    _exclude->setEnabled(anyIncluded);
    _include->setEnabled(anyExcluded);
}

} // namespace snapid::widgets
