// SPDX-License-Identifier: Apache-2.0
// The trials of one dataset as table rows: id, dx, dθz, state, outcome; excluded trials greyed.
#pragma once

#include "method/Dataset.h"

#include <QAbstractTableModel>
#include <QHash>
#include <QSet>
#include <QString>

#include <optional>
#include <vector>

namespace snapid::widgets {

/// A copy of what the browser shows of each trial (the dataset itself is not kept).
class TrialTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { IdColumn, DxColumn, DThetaZColumn, StateColumn, OutcomeColumn, ColumnCount };
    enum Role {
        TrialIdRole = Qt::UserRole + 1, ///< QString: the trial id of any cell of the row
        SortRole,                       ///< numbers as doubles (missing values sort first)
        StateRole,                      ///< int 1..9, or invalid when unlabelled
        ExcludedRole,                   ///< bool
    };

    explicit TrialTableModel(QObject* parent = nullptr);

    /// Replaces the rows with the trials of `dataset` (nullptr: no rows).
    void setDataset(const snapid::Dataset* dataset);
    /// Adds the trials of `dataset` from `first` on as new rows (rowsInserted, no reset): the
    /// dataset grew by them. False (nothing changed) when the model does not hold `first` rows.
    bool appendTrials(const snapid::Dataset& dataset, std::size_t first);
    void setExcludedTrials(const QSet<QString>& ids);
    const QSet<QString>& excludedTrials() const { return _excluded; }

    /// The row of `trialId`, or -1.
    int rowOf(const QString& trialId) const;
    QString trialIdAt(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    struct Row {
        QString id;
        std::optional<double> dx_mm;
        std::optional<double> dthetaZ_deg;
        std::optional<int> state;
        QString outcome;
    };
    static Row rowFor(const snapid::Trial& trial);

    std::vector<Row> _rows;
    QHash<QString, int> _rowOfId;
    QSet<QString> _excluded;
};

} // namespace snapid::widgets
