// SPDX-License-Identifier: Apache-2.0
// The status bar: a latched safety stop with its Acknowledge button, robot and sensor connection,
// robot and safety mode, sensor rate, the active model version and the safety limits in force.
#pragma once

#include "cell/SafetyLimits.h"

#include <QStatusBar>

class QLabel;

namespace snapid::studio {

class CellSession;
class SafetyStopBar;

class StudioStatusBar : public QStatusBar {
    Q_OBJECT
public:
    explicit StudioStatusBar(QWidget* parent = nullptr);

    /// Reads the session's connection, modes and rate (called from the snapshot timer).
    void showCell(const CellSession& session);
    /// Empty: no model.
    void setModelVersion(const QString& version);
    void setSafetyLimits(const snapid::cell::SafetyLimits& limits);

    // For tests: the texts shown.
    QString connectionText() const;
    QString modeText() const;
    QString rateText() const;
    QString modelText() const;
    QString limitsText() const;
    SafetyStopBar* safetyStopBar() const { return _stop; }

private:
    SafetyStopBar* _stop = nullptr;
    QLabel* _connection = nullptr;
    QLabel* _mode = nullptr;
    QLabel* _rate = nullptr;
    QLabel* _model = nullptr;
    QLabel* _limits = nullptr;
};

} // namespace snapid::studio
