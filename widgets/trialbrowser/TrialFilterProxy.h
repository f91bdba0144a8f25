// SPDX-License-Identifier: Apache-2.0
// The browser's filter: a text (trial id or outcome contains it) and a state, plus numeric sorting.
#pragma once

#include <QSortFilterProxyModel>
#include <QString>

namespace snapid::widgets {

class TrialFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    static constexpr int kAnyState = -1;
    static constexpr int kUnlabelled = 0;

    explicit TrialFilterProxy(QObject* parent = nullptr);

    /// Rows whose id or outcome contains `text` (case-insensitive); empty: every row.
    void setTextFilter(const QString& text);
    const QString& textFilter() const { return _text; }
    /// kAnyState, kUnlabelled or a state 1..9.
    void setStateFilter(int state);
    int stateFilter() const { return _state; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    QString _text;
    int _state = kAnyState;
};

} // namespace snapid::widgets
