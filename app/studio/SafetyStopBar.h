// SPDX-License-Identifier: Apache-2.0
// A latched safety stop as the user sees it: one line with its cause (the sensor named when the
// sensor caused it) and the button that acknowledges it. Hidden while nothing is latched. The
// status bar holds one; the arm stays stopped until the user presses the button.
#pragma once

#include "cell/SafeRobotArm.h"

#include <QWidget>


class QLabel;
class QPushButton;

namespace snapid::studio {

class CellSession;

/// The words for the session's latched stop's cause ("Stop pressed", "sensor stalled", ...), translated.
QString safetyStopCauseText(const CellSession& session, const snapid::cell::SafetyStopReport& stop);
/// The line the Studio shows for a latched stop: "Safety stop (CAUSE): REASON", with the sensor's
/// name for a sensor's fault ("Safety stop (sensor stalled, FT300 (URCap stream ...)): ...").
QString safetyStopLine(const CellSession& session, const snapid::cell::SafetyStopReport& stop);

class SafetyStopBar : public QWidget {
    Q_OBJECT
public:
    explicit SafetyStopBar(QWidget* parent = nullptr);

    /// Reads the session's latch (the status bar calls it at the snapshot rate). The button is
    /// enabled once the job that was stopped has ended.
    void showSession(const CellSession& session);
    /// The whole line shown (empty while hidden).
    QString text() const;

signals:
    /// The user pressed Acknowledge.
    void acknowledgeRequested();

private:
    void retranslateUi();
    void changeEvent(QEvent* event) override;

    QString _line; // the whole line (the label may show it elided)
    QLabel* _label = nullptr;
    QPushButton* _button = nullptr;
};

} // namespace snapid::studio
