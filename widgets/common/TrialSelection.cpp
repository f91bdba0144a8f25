// SPDX-License-Identifier: Apache-2.0
#include "common/TrialSelection.h"

namespace snapid::widgets {

TrialSelection::TrialSelection(QObject* parent) : QObject(parent) {}

void TrialSelection::select(const QStringList& ids, const QString& current) {
    QStringList unique;
    for (const QString& id : ids)
        if (!id.isEmpty() && !unique.contains(id)) unique.append(id);
    const QString newCurrent = !current.isEmpty() && unique.contains(current)
                                   ? current
                                   : (unique.isEmpty() ? QString() : unique.last());
    if (unique != _selected) {
        _selected = unique;
        emit selectionChanged(_selected);
    }
    if (newCurrent != _current) {
        _current = newCurrent;
        emit currentChanged(_current);
    }
}

void TrialSelection::selectOne(const QString& trialId) { select(QStringList{trialId}, trialId); }

void TrialSelection::clear() { select({}); }

} // namespace snapid::widgets
