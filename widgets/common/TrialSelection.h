// SPDX-License-Identifier: Apache-2.0
// The trials the user has selected, shared by every view (browser, plot, scatter, viewer): one
// object, so a click in any view selects the trial everywhere.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

namespace snapid::widgets {

/// The selected trial ids (ordered as selected) and the current one (the last clicked, or empty).
/// Setting the same selection again emits nothing, so views can mirror it without loops.
class TrialSelection : public QObject {
    Q_OBJECT
public:
    explicit TrialSelection(QObject* parent = nullptr);

    const QStringList& selected() const { return _selected; }
    const QString& current() const { return _current; }
    bool isSelected(const QString& trialId) const { return _selected.contains(trialId); }

public slots:
    /// Replaces the selection; `current` defaults to the last id of `ids`.
    void select(const QStringList& ids, const QString& current = {});
    /// Selects one trial (a click).
    void selectOne(const QString& trialId);
    void clear();

signals:
    void selectionChanged(const QStringList& selected);
    void currentChanged(const QString& trialId);

private:
    QStringList _selected;
    QString _current;
};

} // namespace snapid::widgets
