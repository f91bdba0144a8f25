// SPDX-License-Identifier: Apache-2.0
// The trial browser: the open dataset's trials in a table (id, offset, state, outcome), coloured by
// state, filtered by text and state, multi-select mirrored to the shared TrialSelection.
#pragma once

#include "method/Dataset.h"

#include <QPointer>
#include <QSet>
#include <QStringList>
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableView;

namespace snapid::widgets {

class TrialFilterProxy;
class TrialSelection;
class TrialSnapshotPreview;
class TrialTableModel;

/// Views never own documents: setDataset copies the rows. Exclusion is requested by signal; the
/// window applies it (undoably) and hands the new set back through setExcludedTrials.
class TrialBrowserWidget : public QWidget {
    Q_OBJECT
public:
    explicit TrialBrowserWidget(QWidget* parent = nullptr);
    ~TrialBrowserWidget() override;

    void setDataset(const snapid::Dataset* dataset);
    /// The dataset grew by its trials from `first` on (a running campaign's): they are added as
    /// rows (TrialTableModel::appendTrials), the rest of the table is kept as it is.
    void appendTrials(const snapid::Dataset& dataset, std::size_t first);
    /// The open dataset's folder: the current trial's camera snapshot (trials/<id>.jpg) shows
    /// under the table. Empty (the default) hides the preview. Setting it again re-reads the files.
    void setDatasetFolder(const QString& folder);
    QString datasetFolder() const;
    void setExcludedTrials(const QSet<QString>& ids);
    /// The shared selection: the table mirrors it and writes the user's selection into it.
    void setSelection(TrialSelection* selection);

    /// The ids of the selected rows, in view order.
    QStringList selectedTrialIds() const;

    void setTextFilter(const QString& text);
    /// TrialFilterProxy::kAnyState, kUnlabelled or 1..9.
    void setStateFilter(int state);
    /// Rows shown after filtering.
    int visibleTrialCount() const;

    QTableView* tableView() const { return _table; }
    QLineEdit* filterEdit() const { return _filter; }
    QComboBox* stateFilterBox() const { return _stateBox; }
    TrialTableModel* tableModel() const { return _model; }
    TrialFilterProxy* filterProxy() const { return _proxy; }
    TrialSnapshotPreview* snapshotPreview() const { return _preview; }
    QAction* excludeAction() const { return _exclude; }
    QAction* includeAction() const { return _include; }

    QSize sizeHint() const override;

signals:
    /// The user asked to exclude (or include back) these trials.
    void excludeRequested(const QStringList& ids);
    void includeRequested(const QStringList& ids);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void mirrorSelection();
    void onViewSelectionChanged();
    void createActions();
    void updateCount();
    void widenIdColumn();
    void widenColumnsToHeaders();
    void updateActions();
    void updateSnapshotPreview();

    TrialTableModel* _model = nullptr;
    TrialFilterProxy* _proxy = nullptr;
    QTableView* _table = nullptr;
    TrialSnapshotPreview* _preview = nullptr;
    QLineEdit* _filter = nullptr;
    QComboBox* _stateBox = nullptr;
    QLabel* _count = nullptr;
    QAction* _exclude = nullptr;
    QAction* _include = nullptr;
    QPointer<TrialSelection> _selection;
    bool _userColumnLayout = false; // column widths restored or fitted once: keep them
    bool _mirroring = false; // true while the table is updated from the shared selection
};

} // namespace snapid::widgets
