// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/ModelRegistryPanel.h"

#include "CoreMessageText.h"
#include "workflows/retrain/RetrainReport.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace snapid::studio {

ModelRegistryPanel::ModelRegistryPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("modelRegistryPanel"));
    auto* layout = new QVBoxLayout(this);
    _table = new QTableWidget(0, ColumnCount, this);
    _table->setObjectName(QStringLiteral("registryTable"));
    _table->verticalHeader()->setVisible(false);
    _table->horizontalHeader()->setStretchLastSection(true);
    _table->setSelectionBehavior(QAbstractItemView::SelectRows);
    _table->setSelectionMode(QAbstractItemView::SingleSelection);
    _table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    layout->addWidget(_table, 1);
    _status = new QLabel(this);
    _status->setObjectName(QStringLiteral("registryStatus"));
    _status->setWordWrap(true);
    layout->addWidget(_status);
    auto* buttons = new QHBoxLayout;
    _rollback = new QPushButton(this);
    _rollback->setObjectName(QStringLiteral("rollbackButton"));
    _setNote = new QPushButton(this);
    _setNote->setObjectName(QStringLiteral("setNoteButton"));
    _deployEdited = new QPushButton(this);
    _deployEdited->setObjectName(QStringLiteral("deployEditedButton"));
    buttons->addWidget(_rollback);
    buttons->addWidget(_setNote);
    buttons->addStretch(1);
    buttons->addWidget(_deployEdited);
    layout->addLayout(buttons);

    connect(_table, &QTableWidget::itemSelectionChanged, this, &ModelRegistryPanel::_updateButtons);
    connect(_table, &QTableWidget::itemChanged, this, &ModelRegistryPanel::_onItemChanged);
    connect(_rollback, &QPushButton::clicked, this, [this] {
        if (const auto v = selectedVersion()) emit rollbackRequested(*v);
    });
    connect(_setNote, &QPushButton::clicked, this, [this] {
        if (const auto v = selectedVersion()) emit setNoteRequested(*v);
    });
    connect(_deployEdited, &QPushButton::clicked, this, &ModelRegistryPanel::deployEditedRequested);
    retranslateUi();
    _updateButtons();
}

void ModelRegistryPanel::setVersions(const std::vector<RegistryVersion>& versions, const QString& error) {
    const std::optional<int> selected = selectedVersion();
    _filling = true;
    _versions = versions;
    _table->setRowCount(static_cast<int>(versions.size()));
    int row = 0;
    for (auto it = versions.rbegin(); it != versions.rend(); ++it, ++row) {
        const RegistryVersion& v = *it;
        const auto item = [&](const QString& text, bool editable = false) {
            auto* cell = new QTableWidgetItem(text);
            cell->setData(Qt::UserRole, v.version);
            if (!editable) cell->setFlags(cell->flags() & ~Qt::ItemIsEditable);
            if (v.active) {
                QFont font = cell->font();
                font.setBold(true);
                cell->setFont(font);
            }
            return cell;
        };
        const QString version = v.active ? tr("● v%1 (active)").arg(v.version) : tr("v%1").arg(v.version);
        _table->setItem(row, VersionColumn, item(version));
        _table->setItem(row, DeployedColumn, item(QString::fromStdString(v.deployedAt)));
        _table->setItem(row, SourceColumn, item(modelSourceText(v.source)));
        QString validation = v.validationSuccess ? percentText(*v.validationSuccess) : tr("not validated");
        if (v.validationSuccess && !v.validationMethod.empty())
            validation += QStringLiteral(" (%1)").arg(coreMessageText(v.validationMethod));
        _table->setItem(row, ValidationColumn, item(validation));
        _table->setItem(row, NoteColumn, item(QString::fromStdString(v.note), true));
    }
    _table->resizeColumnsToContents();
    _filling = false;
    if (selected) selectVersion(*selected);
    if (!error.isEmpty()) _status->setText(error);
    else if (versions.empty()) _status->setText(tr("No model deployed yet: Model ▸ Retrain & Deploy trains and deploys one."));
    else _status->setText(tr("%n version(s).", nullptr, static_cast<int>(versions.size())));
    _updateButtons();
}

std::optional<int> ModelRegistryPanel::selectedVersion() const {
    const QList<QTableWidgetItem*> items = _table->selectedItems();
    if (items.isEmpty()) return std::nullopt;
    return items.front()->data(Qt::UserRole).toInt();
}

void ModelRegistryPanel::selectVersion(int version) {
    for (int row = 0; row < _table->rowCount(); ++row)
        if (_table->item(row, VersionColumn)->data(Qt::UserRole).toInt() == version) {
            _table->selectRow(row);
            return;
        }
}

void ModelRegistryPanel::setEditedModelAvailable(bool available) {
    _editedAvailable = available;
    _updateButtons();
}

void ModelRegistryPanel::setBusy(bool busy) {
    _busy = busy;
    _updateButtons();
}

void ModelRegistryPanel::_onItemChanged(QTableWidgetItem* item) {
    if (_filling || item->column() != NoteColumn) return;
    emit noteEdited(item->data(Qt::UserRole).toInt(), item->text());
}

void ModelRegistryPanel::_updateButtons() {
    const std::optional<int> selected = selectedVersion();
    bool selectedIsActive = false;
    for (const RegistryVersion& v : _versions)
        if (selected && v.version == *selected) selectedIsActive = v.active;
    _rollback->setEnabled(!_busy && selected && !selectedIsActive);
    _setNote->setEnabled(!_busy && selected.has_value());
    _deployEdited->setEnabled(!_busy && _editedAvailable);
}

void ModelRegistryPanel::retranslateUi() {
    _table->setHorizontalHeaderLabels({tr("Version"), tr("Deployed (UTC)"), tr("Source"), tr("Validation"), tr("Note")});
    _rollback->setText(tr("Rollback to this version"));
    _rollback->setToolTip(tr("Makes the selected version the active model again."));
    _setNote->setText(tr("Set note…"));
    _deployEdited->setText(tr("Deploy edited model"));
    _deployEdited->setToolTip(tr("Validates the tree editor's edited model and deploys it through the acceptance gate."));
}

void ModelRegistryPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

QSize ModelRegistryPanel::sizeHint() const {
    return {560, 260};
}

} // namespace snapid::studio
