// SPDX-License-Identifier: Apache-2.0
#include "ExcludedTrials.h"

#include <QCoreApplication>

namespace snapid::studio {

void ExcludedTrials::setIds(const QSet<QString>& ids) {
    if (ids == _ids) return;
    _ids = ids;
    emit changed(_ids);
}

SetTrialsExcludedCommand::SetTrialsExcludedCommand(ExcludedTrials& excluded, const QStringList& ids, bool exclude)
    : _excluded(excluded), _before(excluded.ids()), _after(excluded.ids()) {
    for (const QString& id : ids) {
        if (exclude)
            _after.insert(id);
        else
            _after.remove(id);
    }
    // (The count in a variable: lupdate does not see a translate() call with a cast argument.)
    const int count = static_cast<int>(ids.size());
    const QString what =
        count == 1 ? ids.front() : QCoreApplication::translate("SetTrialsExcludedCommand", "%n trials", nullptr, count);
    setText(exclude ? QCoreApplication::translate("SetTrialsExcludedCommand", "Exclude %1").arg(what)
                    : QCoreApplication::translate("SetTrialsExcludedCommand", "Include %1").arg(what));
}

void SetTrialsExcludedCommand::redo() { _excluded.setIds(_after); }

void SetTrialsExcludedCommand::undo() { _excluded.setIds(_before); }

} // namespace snapid::studio
