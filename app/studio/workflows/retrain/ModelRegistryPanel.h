// SPDX-License-Identifier: Apache-2.0
// The model registry of the project as a table: every deployed version with its date, source,
// validation success and note, the active one marked; Rollback, Set note and Deploy edited model.
#pragma once

#include "workflows/retrain/RegistryAdapter.h"

#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;

namespace snapid::studio {

class ModelRegistryPanel : public QWidget {
    Q_OBJECT
public:
    enum Column { VersionColumn, DeployedColumn, SourceColumn, ValidationColumn, NoteColumn, ColumnCount };

    explicit ModelRegistryPanel(QWidget* parent = nullptr);

    /// Shows `versions` (oldest first; the newest on top). An empty `error` clears the message.
    void setVersions(const std::vector<RegistryVersion>& versions, const QString& error = {});
    const std::vector<RegistryVersion>& versions() const { return _versions; }
    /// The version of the selected row, if any.
    std::optional<int> selectedVersion() const;
    void selectVersion(int version);
    /// Deploy edited model is offered while the tree editor holds edits.
    void setEditedModelAvailable(bool available);
    void setBusy(bool busy);

    void retranslateUi();
    QSize sizeHint() const override;

signals:
    void rollbackRequested(int version);
    void noteEdited(int version, const QString& note);
    void setNoteRequested(int version);
    void deployEditedRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void _onItemChanged(QTableWidgetItem* item);
    void _updateButtons();

    std::vector<RegistryVersion> _versions;
    bool _filling = false;
    bool _busy = false;
    bool _editedAvailable = false;
    QTableWidget* _table = nullptr;
    QLabel* _status = nullptr;
    QPushButton* _rollback = nullptr;
    QPushButton* _setNote = nullptr;
    QPushButton* _deployEdited = nullptr;
};

} // namespace snapid::studio
