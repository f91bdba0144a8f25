// SPDX-License-Identifier: Apache-2.0
#include "trialbrowser/TrialTableModel.h"

#include "common/StateColors.h"

#include <QBrush>
#include <QFont>
#include <QPalette>

#include <limits>

namespace snapid::widgets {

TrialTableModel::TrialTableModel(QObject* parent) : QAbstractTableModel(parent) {}

TrialTableModel::Row TrialTableModel::rowFor(const snapid::Trial& trial) {
    Row row;
    row.id = QString::fromStdString(trial.id);
    if (trial.offset) {
        row.dx_mm = trial.offset->dx_mm;
        row.dthetaZ_deg = trial.offset->dtheta_z_deg;
    }
    row.state = trial.state;
    if (trial.outcome) row.outcome = QString::fromStdString(*trial.outcome);
    return row;
}

void TrialTableModel::setDataset(const snapid::Dataset* dataset) {
    beginResetModel();
    _rows.clear();
    _rowOfId.clear();
    if (dataset) {
        _rows.reserve(dataset->trials.size());
        for (const snapid::Trial& trial : dataset->trials) {
            _rowOfId.insert(QString::fromStdString(trial.id), static_cast<int>(_rows.size()));
            _rows.push_back(rowFor(trial));
        }
    }
    endResetModel();
}

bool TrialTableModel::appendTrials(const snapid::Dataset& dataset, std::size_t first) {
    if (first != _rows.size() || first > dataset.trials.size()) return false;
    if (first == dataset.trials.size()) return true;
    beginInsertRows({}, static_cast<int>(first), static_cast<int>(dataset.trials.size()) - 1);
    for (std::size_t i = first; i < dataset.trials.size(); ++i) {
        _rowOfId.insert(QString::fromStdString(dataset.trials[i].id), static_cast<int>(_rows.size()));
        _rows.push_back(rowFor(dataset.trials[i]));
    }
    endInsertRows();
    return true;
}

void TrialTableModel::setExcludedTrials(const QSet<QString>& ids) {
    if (ids == _excluded) return;
    _excluded = ids;
    if (!_rows.empty())
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int TrialTableModel::rowOf(const QString& trialId) const { return _rowOfId.value(trialId, -1); }

QString TrialTableModel::trialIdAt(int row) const {
    return row >= 0 && row < rowCount() ? _rows[static_cast<std::size_t>(row)].id : QString();
}

int TrialTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(_rows.size());
}

int TrialTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant TrialTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const Row& row = _rows[static_cast<std::size_t>(index.row())];
    const bool excluded = _excluded.contains(row.id);
    const auto optionalNumber = [](const auto& value) -> QVariant {
        return value ? QVariant(static_cast<double>(*value)) : QVariant(-std::numeric_limits<double>::infinity());
    };
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case IdColumn: return row.id;
        case DxColumn: return row.dx_mm ? QString::number(*row.dx_mm, 'f', 2) : QString();
        case DThetaZColumn: return row.dthetaZ_deg ? QString::number(*row.dthetaZ_deg, 'f', 2) : QString();
        case StateColumn: return row.state ? QString::number(*row.state) : tr("–");
        case OutcomeColumn:
            if (row.outcome == QLatin1String("success")) return tr("success");
            if (row.outcome == QLatin1String("failure")) return tr("failure");
            return row.outcome;
        }
        return {};
    case SortRole:
        switch (index.column()) {
        case DxColumn: return optionalNumber(row.dx_mm);
        case DThetaZColumn: return optionalNumber(row.dthetaZ_deg);
        case StateColumn: return optionalNumber(row.state);
        default: return data(index, Qt::DisplayRole);
        }
    case Qt::TextAlignmentRole:
        return index.column() == IdColumn || index.column() == OutcomeColumn
                   ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                   : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::DecorationRole:
        // The state's colour as a swatch in the state column; the row tint below repeats it.
        if (index.column() == StateColumn) return excluded ? QColor(Qt::lightGray) : stateColor(row.state);
        return {};
    case Qt::BackgroundRole: {
        if (excluded) return QBrush(QColor(235, 235, 235));
        QColor tint = stateColor(row.state);
        tint.setAlpha(48); // a light tint keeps the text readable in light and dark palettes
        return QBrush(tint);
    }
    case Qt::ForegroundRole:
        return excluded ? QVariant(QBrush(QColor(150, 150, 150))) : QVariant();
    case Qt::FontRole:
        if (excluded) {
            QFont font;
            font.setItalic(true);
            font.setStrikeOut(true);
            return font;
        }
        return {};
    case Qt::ToolTipRole:
        if (excluded) return tr("Trial %1 is excluded from training").arg(row.id);
        return index.column() == IdColumn ? QVariant(row.id) : QVariant(); // the whole id when the column cuts it
    case TrialIdRole: return row.id;
    case StateRole: return row.state ? QVariant(*row.state) : QVariant();
    case ExcludedRole: return excluded;
    }
    return {};
}

QVariant TrialTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case IdColumn: return tr("Trial");
    case DxColumn: return tr("dx (mm)");
    case DThetaZColumn: return tr("dθz (°)");
    case StateColumn: return tr("State");
    case OutcomeColumn: return tr("Outcome");
    }
    return {};
}

} // namespace snapid::widgets
