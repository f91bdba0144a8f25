// SPDX-License-Identifier: Apache-2.0
#include "SafetyStopBar.h"
#include "CoreMessageText.h"

#include "CellSession.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace snapid::studio {

namespace {
constexpr std::string_view kSafetyStopPrefix = "safety stop: ";
constexpr int kMaxLineWidth_em = 90; // the line's width in the bar, in average characters

QString withoutPrefix(const std::string& reason) {
    std::string_view r = reason;
    if (r.substr(0, kSafetyStopPrefix.size()) == kSafetyStopPrefix) r.remove_prefix(kSafetyStopPrefix.size());
    return coreMessageText(r);
}
} // namespace

QString safetyStopCauseText(const CellSession& session, const snapid::cell::SafetyStopReport& stop) {
    const std::string_view key = snapid::cell::safetyStopCauseKey(stop.cause);
    if (session.isStudioStop(stop)) return SafetyStopBar::tr("Stop pressed");
    if (key == "force-abort") return SafetyStopBar::tr("force limit");
    if (key == "torque-abort") return SafetyStopBar::tr("torque limit");
    if (key == "arm-fault") return SafetyStopBar::tr("arm fault");
    if (key == "arm-stopped") return SafetyStopBar::tr("the arm stopped by itself");
    if (key == "sensor-stalled") return SafetyStopBar::tr("sensor stalled");
    if (key == "reported") return SafetyStopBar::tr("fault reported");
    if (key == "sensor-dropped") return SafetyStopBar::tr("sensor connection lost");
    if (key == "sensor-saturated") return SafetyStopBar::tr("sensor saturated");
    if (key == "sensor-bad-frames") return SafetyStopBar::tr("sensor frames garbled");
    if (key == "robot-connection-lost") return SafetyStopBar::tr("robot connection lost");
    if (key == "protective-stop") return SafetyStopBar::tr("protective stop");
    if (key == "emergency-stop") return SafetyStopBar::tr("emergency stop");
    return QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size())); // a cause added later: its key
}

QString safetyStopLine(const CellSession& session, const snapid::cell::SafetyStopReport& stop) {
    const std::string_view key = snapid::cell::safetyStopCauseKey(stop.cause);
    const QString cause = safetyStopCauseText(session, stop);
    // A sensor's fault names the sensor (its cause, or a reason that speaks of it).
    if (key.substr(0, 6) == "sensor" || QString::fromStdString(stop.reason).contains(QLatin1String("sensor"), Qt::CaseInsensitive))
        return SafetyStopBar::tr("Safety stop (%1, %2): %3").arg(cause, session.sensorName(), withoutPrefix(stop.reason));
    return SafetyStopBar::tr("Safety stop (%1): %2").arg(cause, withoutPrefix(stop.reason));
}

SafetyStopBar::SafetyStopBar(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("safetyStopBar"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    _label = new QLabel(this);
    _label->setObjectName(QStringLiteral("safetyStopText"));
    _label->setTextFormat(Qt::PlainText);
    _label->setStyleSheet(QStringLiteral("color: #c00000; font-weight: bold;"));
    _button = new QPushButton(this);
    _button->setObjectName(QStringLiteral("acknowledgeSafetyStopButton"));
    connect(_button, &QPushButton::clicked, this, &SafetyStopBar::acknowledgeRequested);
    layout->addWidget(_label);
    layout->addWidget(_button);
    retranslateUi();
    hide();
}

void SafetyStopBar::showSession(const CellSession& session) {
    const std::optional<snapid::cell::SafetyStopReport> stop = session.safetyStop();
    setVisible(stop.has_value());
    if (!stop) return;
    const QString line = safetyStopLine(session, *stop);
    if (_line != line) {
        // Elided in the bar (a long reason must not widen the window), whole in the tool tip.
        _line = line;
        _label->setText(_label->fontMetrics().elidedText(line, Qt::ElideRight, kMaxLineWidth_em * fontMetrics().averageCharWidth()));
        _label->setToolTip(line);
        _button->setText(tr("Acknowledge: %1").arg(safetyStopCauseText(session, *stop)));
    }
    _button->setEnabled(!session.isBusy());
}

QString SafetyStopBar::text() const { return isHidden() ? QString() : _line; }

void SafetyStopBar::retranslateUi() {
    _button->setToolTip(tr("The arm stays stopped until you acknowledge: look at the cell first, then press to let it move again"));
    _line.clear(); // the next showSession() writes the line in the new language
}

void SafetyStopBar::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace snapid::studio
