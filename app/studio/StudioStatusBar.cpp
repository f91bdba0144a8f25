// SPDX-License-Identifier: Apache-2.0
#include "StudioStatusBar.h"

#include "CellSession.h"
#include "SafetyStopBar.h"

#include "common/SafetyLimitText.h"

#include <QFrame>

#include <cmath>
#include <QLabel>

namespace snapid::studio {

namespace {
// Called ~30 times a second: a label only changes (and relays out the bar) when its text does.
void setIfChanged(QLabel* label, const QString& text) {
    if (label->text() != text) label->setText(text);
}

QLabel* permanentLabel(QStatusBar* bar, const QString& name) {
    if (!bar->findChildren<QLabel*>().isEmpty()) {
        auto* separator = new QFrame(bar);
        separator->setFrameShape(QFrame::VLine);
        separator->setFrameShadow(QFrame::Sunken);
        bar->addPermanentWidget(separator);
    }
    auto* label = new QLabel(bar);
    label->setObjectName(name);
    label->setTextFormat(Qt::PlainText);
    bar->addPermanentWidget(label);
    return label;
}
} // namespace

StudioStatusBar::StudioStatusBar(QWidget* parent) : QStatusBar(parent) {
    // First and permanent: a message in the bar never hides it.
    _stop = new SafetyStopBar(this);
    addPermanentWidget(_stop);
    _connection = permanentLabel(this, QStringLiteral("statusConnection"));
    _mode = permanentLabel(this, QStringLiteral("statusMode"));
    _rate = permanentLabel(this, QStringLiteral("statusRate"));
    _model = permanentLabel(this, QStringLiteral("statusModel"));
    _limits = permanentLabel(this, QStringLiteral("statusLimits"));
    setModelVersion({});
}

void StudioStatusBar::showCell(const CellSession& session) {
    _stop->showSession(session);
    const QString yes = tr("connected"), no = tr("disconnected");
    const bool isVirtual = session.kind() == CellSession::Kind::Virtual;
    const QString cell = QString::fromStdString(session.description().name);
    if (session.isConnecting())
        setIfChanged(_connection, tr("cell %1 · connecting…").arg(cell));
    else if (isVirtual)
        setIfChanged(_connection, tr("virtual cell · robot %1 · sensor %2")
                                      .arg(session.robotConnected() ? yes : no, session.sensorConnected() ? yes : no));
    else
        setIfChanged(_connection, tr("cell %1 · robot %2 %3 · sensor %4")
                                      .arg(cell, session.robotName(), session.robotConnected() ? yes : no,
                                           session.sensorConnected() ? yes : no));
    if (_connection->toolTip() != session.lastError()) _connection->setToolTip(session.lastError());
    setIfChanged(_mode, tr("Robot: %1 · Safety: %2").arg(session.robotMode(), session.safetyMode()));
    // A style sheet change repolishes the label: only when the latch changes.
    const QString modeStyle = session.needsUser() ? QStringLiteral("color: #c00000; font-weight: bold;") : QString();
    if (_mode->styleSheet() != modeStyle) _mode->setStyleSheet(modeStyle);
    // The virtual cell's sensor runs with the arm; a real sensor streams all the time. The rate
    // in steps of 5 Hz: the smoothed figure jitters by a few Hz, and every change relays out the bar.
    const double measured_Hz = session.sensorRate_Hz();
    const double rate_Hz = measured_Hz >= 20.0 ? 5.0 * std::round(measured_Hz / 5.0) : std::round(measured_Hz);
    setIfChanged(_rate, session.isBusy() || (!isVirtual && session.sensorRate_Hz() > 0.0)
                            ? tr("Sensor: %1 Hz").arg(rate_Hz, 0, 'f', 0)
                            : tr("Sensor: idle"));
}

void StudioStatusBar::setModelVersion(const QString& version) {
    _model->setText(version.isEmpty() ? tr("Model: none") : tr("Model: %1").arg(version));
}

void StudioStatusBar::setSafetyLimits(const snapid::cell::SafetyLimits& limits) {
    _limits->setText(tr("Limits: |F| %1 N · |T| %2 N m · v %3 mm/s")
                         .arg(limits.abortForce_N, 0, 'g', 4)
                         .arg(limits.abortTorque_Nm, 0, 'g', 4)
                         .arg(limits.maxSpeed_mm_s, 0, 'g', 4));
    QStringList lines{tr("Safety limits in force:")};
    for (const auto& info : snapid::cell::safetyLimitsTable(limits))
        lines << tr("%1: %2 %3 — %4 (%5)")
                     .arg(snapid::widgets::safetyLimitName(QString::fromStdString(info.key)))
                     .arg(info.value, 0, 'g', 6)
                     .arg(QString::fromStdString(info.unit), QString::fromStdString(info.protects),
                          QString::fromStdString(info.key));
    _limits->setToolTip(lines.join(QLatin1Char('\n')));
}

QString StudioStatusBar::connectionText() const { return _connection->text(); }
QString StudioStatusBar::modeText() const { return _mode->text(); }
QString StudioStatusBar::rateText() const { return _rate->text(); }
QString StudioStatusBar::modelText() const { return _model->text(); }
QString StudioStatusBar::limitsText() const { return _limits->text(); }

} // namespace snapid::studio
