// SPDX-License-Identifier: Apache-2.0
#include "trialbrowser/TrialFilterProxy.h"

#include "trialbrowser/TrialTableModel.h"

namespace snapid::widgets {

TrialFilterProxy::TrialFilterProxy(QObject* parent) : QSortFilterProxyModel(parent) {
    setSortRole(TrialTableModel::SortRole);
}

void TrialFilterProxy::setTextFilter(const QString& text) {
    if (text == _text) return;
    _text = text;
    invalidateFilter();
}

void TrialFilterProxy::setStateFilter(int state) {
    if (state == _state) return;
    _state = state;
    invalidateFilter();
}

bool TrialFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    const QAbstractItemModel* model = sourceModel();
    if (_state != kAnyState) {
        const QVariant state = model->index(sourceRow, TrialTableModel::StateColumn, sourceParent)
                                   .data(TrialTableModel::StateRole);
        const int value = state.isValid() ? state.toInt() : kUnlabelled;
        if (value != _state) return false;
    }
    const QString text = _text.trimmed();
    if (text.isEmpty()) return true;
    for (int column : {int(TrialTableModel::IdColumn), int(TrialTableModel::OutcomeColumn)})
        if (model->index(sourceRow, column, sourceParent).data().toString().contains(text, Qt::CaseInsensitive))
            return true;
    return false;
}

} // namespace snapid::widgets
