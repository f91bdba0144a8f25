// SPDX-License-Identifier: Apache-2.0
// The trials of the open dataset that training leaves out, and the undoable command that changes them.
#pragma once

#include <QObject>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QUndoCommand>

namespace snapid::studio {

/// The excluded set of the open dataset; the window saves it in the project on every change.
class ExcludedTrials : public QObject {
    Q_OBJECT
public:
    explicit ExcludedTrials(QObject* parent = nullptr) : QObject(parent) {}

    const QSet<QString>& ids() const { return _ids; }
    bool contains(const QString& id) const { return _ids.contains(id); }
    /// Replaces the set; emits changed() when it differs.
    void setIds(const QSet<QString>& ids);

signals:
    void changed(const QSet<QString>& ids);

private:
    QSet<QString> _ids;
};

/// Excludes (or includes back) trials: undo restores the set exactly as it was.
class SetTrialsExcludedCommand : public QUndoCommand {
public:
    SetTrialsExcludedCommand(ExcludedTrials& excluded, const QStringList& ids, bool exclude);

    void redo() override;
    void undo() override;

private:
    ExcludedTrials& _excluded;
    QSet<QString> _before;
    QSet<QString> _after;
};

} // namespace snapid::studio
