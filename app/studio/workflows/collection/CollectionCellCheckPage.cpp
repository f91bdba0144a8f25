// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/CollectionCellCheckPage.h"
#include "CoreMessageText.h"

#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/StartPoseShift.h"
#include "workflows/collection/TaughtStartArm.h"

#include "CellSession.h"
#include "workflows/WorkflowContext.h"

#include "cell/SafeRobotArm.h"
#include "cell/SafetyLimits.h"
#include "common/SafetyLimitText.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QTableWidget>
#include <QTime>
#include <QVBoxLayout>

namespace snapid::studio {

namespace {
const QString kZeroJob = QStringLiteral("collection: zero sensor");
const QString kJogJob = QStringLiteral("collection: jog");
const QString kHomeJob = QStringLiteral("collection: go to the start pose");
const QString kTeachJob = QStringLiteral("collection: teach the start pose");
constexpr double kJogSpeed_mm_s = 5.0;
constexpr double kJogForceStop_N = 20.0; // a jog never presses on the part
} // namespace

CollectionCellCheckPage::CollectionCellCheckPage(CollectionWizard& wizard) : _wizard(wizard) {
    setObjectName(QStringLiteral("collectionCellCheckPage"));
    setTitle(tr("Cell check"));
    setSubTitle(tr("Robot and sensor connected, the sensor zeroed, the start pose confirmed or taught."));
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Start campaign"));

    QGridLayout* status = buildStatusRows();
    QGridLayout* zeroRow = buildZeroRow(); // below the start pose, where the trials start
    QGroupBox* jogBox = buildStartPoseBox();
    buildLimitsTable();
    auto* left = new QVBoxLayout;
    left->addLayout(status);
    left->addWidget(jogBox);
    left->addLayout(zeroRow);
    left->addStretch(1);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    layout->addWidget(_limits, 1);

    connect(_zero, &QPushButton::clicked, this, &CollectionCellCheckPage::zeroSensor);
    connect(_poseConfirmed, &QCheckBox::toggled, this, &QWizardPage::completeChanged);
    CellSession& session = _wizard.context().cellSession();
    connect(&session, &CellSession::jobFinished, this, &CollectionCellCheckPage::onJobFinished);
    connect(&session, &CellSession::busyChanged, this, &CollectionCellCheckPage::refresh);
    connect(&session, &CellSession::cellOpened, this, &CollectionCellCheckPage::refresh);
    connect(&session, &CellSession::cellFailed, this, &CollectionCellCheckPage::refresh);
}

QGridLayout* CollectionCellCheckPage::buildStatusRows() {
    _robot = new QLabel;
    _robot->setObjectName(QStringLiteral("checkRobot"));
    _sensor = new QLabel;
    _sensor->setObjectName(QStringLiteral("checkSensor"));
    auto* status = new QGridLayout;
    status->addWidget(new QLabel(tr("Robot")), 0, 0);
    status->addWidget(_robot, 0, 1, 1, 2);
    status->addWidget(new QLabel(tr("Sensor")), 1, 0);
    status->addWidget(_sensor, 1, 1, 1, 2);
    return status;
}

QGridLayout* CollectionCellCheckPage::buildZeroRow() {
    _zero = new QPushButton(tr("Zero the sensor"));
    _zero->setObjectName(QStringLiteral("zeroSensorButton"));
    _zeroState = new QLabel(tr("not zeroed"));
    _zeroState->setObjectName(QStringLiteral("checkZero"));
    // Zero after the start pose: the sensor is zeroed where the trials start, the part free of contact.
    _zero->setToolTip(tr("Zeroes the sensor where the arm is: go to the start pose first, the part free of contact"));
    auto* zeroRow = new QGridLayout;
    zeroRow->addWidget(new QLabel(tr("Zero")), 0, 0);
    zeroRow->addWidget(_zeroState, 0, 1);
    zeroRow->addWidget(_zero, 0, 2);
    zeroRow->addWidget(new QLabel(tr("Zero at the start pose: press <i>Go to the start pose</i> first.")), 1, 0, 1, 3);
    return zeroRow;
}

QGroupBox* CollectionCellCheckPage::buildStartPoseBox() {
    auto* jogBox = new QGroupBox(tr("Start pose"));
    auto* jogGrid = new QGridLayout(jogBox);
    _step = new QComboBox;
    _step->setObjectName(QStringLiteral("jogStep"));
    for (double step : {0.1, 0.5, 1.0}) _step->addItem(tr("%1 mm").arg(step), step);
    jogGrid->addWidget(new QLabel(tr("Step")), 0, 0);
    jogGrid->addWidget(_step, 0, 1);
    addJogButtons(jogGrid);
    _jogState = new QLabel;
    _jogState->setObjectName(QStringLiteral("jogState"));
    _jogState->setWordWrap(true);
    jogGrid->addWidget(_jogState, 4, 0, 1, 4);
    _poseConfirmed = new QCheckBox(tr("The part in the gripper is at the nominal start pose above the fixture"));
    _poseConfirmed->setObjectName(QStringLiteral("startPoseConfirmed"));
    jogGrid->addWidget(_poseConfirmed, 5, 0, 1, 4);
    _startPose = new QLabel;
    _startPose->setObjectName(QStringLiteral("taughtStartPose"));
    _startPose->setWordWrap(true);
    jogGrid->addWidget(_startPose, 6, 0, 1, 4);
    _teach = new QPushButton(tr("Teach start pose"));
    _teach->setObjectName(QStringLiteral("teachStartPose")); // its tool tip follows the state (refresh)
    _resetPose = new QPushButton(tr("Reset to nominal"));
    _resetPose->setObjectName(QStringLiteral("resetStartPose"));
    _resetPose->setToolTip(tr("The trials start from the nominal start pose again"));
    jogGrid->addWidget(_teach, 7, 0, 1, 2);
    jogGrid->addWidget(_resetPose, 7, 2, 1, 2);
    connect(_teach, &QPushButton::clicked, this, &CollectionCellCheckPage::teachStartPose);
    connect(_resetPose, &QPushButton::clicked, this, &CollectionCellCheckPage::resetStartPose);
    return jogBox;
}

void CollectionCellCheckPage::addJogButtons(QGridLayout* jogGrid) {
    struct JogButton {
        const char* name;
        QString text;
        double dx, dy, dz;
        int row, column;
    };
    const JogButton buttons[] = {
        {"jogXMinus", tr("−x"), -1, 0, 0, 2, 0}, {"jogXPlus", tr("+x"), 1, 0, 0, 2, 2},
        {"jogYPlus", tr("+y"), 0, 1, 0, 1, 1},   {"jogYMinus", tr("−y"), 0, -1, 0, 3, 1},
        {"jogUp", tr("Up (−z)"), 0, 0, -1, 1, 3}, {"jogDown", tr("Down (+z)"), 0, 0, 1, 3, 3},
    };
    for (const JogButton& b : buttons) {
        auto* button = new QPushButton(b.text);
        button->setObjectName(QLatin1String(b.name));
        jogGrid->addWidget(button, b.row, b.column);
        _jogButtons.append(button);
        const double dx = b.dx, dy = b.dy, dz = b.dz;
        connect(button, &QPushButton::clicked, this, [this, dx, dy, dz] {
            jog(dx * jogStep_mm(), dy * jogStep_mm(), dz * jogStep_mm());
        });
    }
    auto* home = new QPushButton(tr("Go to the start pose"));
    home->setObjectName(QStringLiteral("jogHome"));
    jogGrid->addWidget(home, 2, 1);
    _jogButtons.append(home);
    connect(home, &QPushButton::clicked, this, &CollectionCellCheckPage::goToStart);
}

void CollectionCellCheckPage::buildLimitsTable() {
    _limits = new QTableWidget(0, 2);
    _limits->setObjectName(QStringLiteral("limitsTable"));
    _limits->setHorizontalHeaderLabels({tr("Limit in force"), tr("Value")});
    _limits->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    _limits->verticalHeader()->hide();
    _limits->setEditTriggers(QAbstractItemView::NoEditTriggers);
}

double CollectionCellCheckPage::jogStep_mm() const { return _step->currentData().toDouble(); }

void CollectionCellCheckPage::initializePage() {
    const CellSession& session = _wizard.context().cellSession();
    const auto table = snapid::cell::safetyLimitsTable(session.safetyLimits());
    _limits->setRowCount(static_cast<int>(table.size()));
    for (int row = 0; row < static_cast<int>(table.size()); ++row) {
        const auto& info = table[static_cast<size_t>(row)];
        const QString key = QString::fromStdString(info.key);
        auto* name = new QTableWidgetItem(snapid::widgets::safetyLimitName(key));
        name->setToolTip(QStringLiteral("%1: %2").arg(key, QString::fromStdString(info.protects)));
        _limits->setItem(row, 0, name);
        _limits->setItem(row, 1, new QTableWidgetItem(QStringLiteral("%1 %2").arg(info.value).arg(QString::fromStdString(info.unit))));
    }
    refresh();
}

void CollectionCellCheckPage::refresh() {
    const CellSession& session = _wizard.context().cellSession();
    const bool robot = session.robotConnected();
    const bool sensor = session.sensorConnected();
    _robot->setText(robot ? tr("✔ %1 connected").arg(session.robotName()) : tr("✘ not connected"));
    _sensor->setText(sensor ? tr("✔ connected") : tr("✘ not connected"));
    const bool idle = !session.isBusy() && robot && sensor;
    _zero->setEnabled(idle);
    for (QPushButton* b : _jogButtons) b->setEnabled(idle);
    const StartPoseShift& shift = _wizard.startPoseShift();
    _teach->setEnabled(idle && _fromStartPose);
    _teach->setToolTip(_fromStartPose ? tr("The jogged pose becomes the start pose of this campaign's trials (kept in the project)")
                                      : tr("Go to the start pose first, then jog"));
    _resetPose->setEnabled(!session.isBusy() && !shift.isNominal());
    _startPose->setText(tr("Start pose of the trials: %1").arg(shift.isNominal() ? tr("nominal") : tr("taught, %1").arg(startPoseShiftText(shift))) +
                        (_teachError.isEmpty() ? QString() : QStringLiteral("\n") + tr("Not taught: %1").arg(_teachError)));
    _jogState->setText(tr("Jogged from the start pose: x %1 mm, y %2 mm, z %3 mm")
                           .arg(_jogX_mm, 0, 'f', 1)
                           .arg(_jogY_mm, 0, 'f', 1)
                           .arg(_jogZ_mm, 0, 'f', 1) +
                       (_jogError.isEmpty() ? QString() : QStringLiteral("\n") + tr("The last jog did not complete: %1").arg(_jogError)));
    emit completeChanged();
}

void CollectionCellCheckPage::zeroSensor() {
    CellSession& session = _wizard.context().cellSession();
    if (session.runJob(kZeroJob, [](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) { devices.sensor.zero(); },
                       false))
        _zeroState->setText(tr("zeroing…"));
}

void CollectionCellCheckPage::jog(double dx_mm, double dy_mm, double dz_mm) {
    CellSession& session = _wizard.context().cellSession();
    const bool queued = session.runJob(kJogJob, [dx_mm, dy_mm, dz_mm](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) {
        snapid::cell::RelativeMove move;
        move.dx_mm = dx_mm;
        move.dy_mm = dy_mm;
        move.dz_mm = dz_mm;
        snapid::cell::MotionSpeed speed;
        speed.speed_mm_s = kJogSpeed_mm_s;
        snapid::cell::StopCondition stop;
        stop.force_N = kJogForceStop_N;
        devices.arm.moveRelative(move, speed, stop);
    });
    if (!queued) return;
    _teachError.clear();
    _jogX_mm += dx_mm;
    _jogY_mm += dy_mm;
    _jogZ_mm += dz_mm;
    refresh();
}

void CollectionCellCheckPage::goToStart() {
    CellSession& session = _wizard.context().cellSession();
    const StartPoseShift shift = _wizard.startPoseShift(); // the taught start pose, when one is
    const bool queued = session.runJob(kHomeJob, [shift](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) {
        snapid::cell::MotionSpeed speed;
        speed.speed_mm_s = kJogSpeed_mm_s * 2;
        TaughtStartArm(devices.arm, shift).moveToStartPose({}, speed);
    });
    if (!queued) return;
    _jogX_mm = _jogY_mm = _jogZ_mm = 0.0;
    _teachError.clear();
    refresh();
}

void CollectionCellCheckPage::teachStartPose() {
    QPointer<CollectionCellCheckPage> self(this);
    const bool queued = _wizard.context().cellSession().runJob(
        kTeachJob, [self](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) {
            const snapid::cell::TaskPose tcp = devices.arm.tcpPose(); // the measured pose, not the commanded jogs
            std::optional<snapid::cell::TaskPose> nominal;
            if (const snapid::cell::SafetyEnvelope* envelope = snapid::cell::safetyEnvelopeOf(devices.arm))
                nominal = envelope->nominalStart();
            // Queued before the session's jobFinished: the pose is known when the job is reported done.
            QMetaObject::invokeMethod(self, [self, tcp, nominal] { if (self) self->onPoseRead(tcp, nominal); },
                                      Qt::QueuedConnection);
        },
        false);
    if (queued) _teachError.clear();
    refresh();
}

void CollectionCellCheckPage::onPoseRead(const snapid::cell::TaskPose& tcp, const std::optional<snapid::cell::TaskPose>& nominalStart) {
    if (!nominalStart) {
        _teachError = tr("the arm has no safety envelope to teach against");
        return;
    }
    const std::optional<StartPoseShift> shift = shiftOfPose(tcp, *nominalStart);
    if (!shift) {
        _teachError = tr("the tool is rotated from the nominal orientation; go to the start pose and jog in x, y and z only");
        return;
    }
    std::vector<snapid::cell::PoseOffset> offsets;
    if (_wizard.plan())
        for (const auto& trial : _wizard.plan()->trials) offsets.push_back(trial.offset);
    const snapid::cell::SafetyVerdict verdict = startPoseShiftVerdict(_wizard.context().cellSession().safetyLimits(), *shift, offsets);
    if (!verdict.allowed) {
        _teachError = tr("a trial's start pose would leave the safety envelope: %1").arg(coreMessageText(verdict.reason));
        qCWarning(lcCollection).noquote() << tr("Collection: start pose not taught: %1").arg(_teachError);
        return;
    }
    _wizard.setStartPoseShift(*shift);
    _jogX_mm = _jogY_mm = _jogZ_mm = 0.0; // the arm is at the (new) start pose
    qCInfo(lcCollection).noquote() << tr("Collection: start pose taught: %1").arg(startPoseShiftText(*shift));
}

void CollectionCellCheckPage::resetStartPose() {
    if (_wizard.startPoseShift().isNominal()) return;
    _wizard.setStartPoseShift({});
    _fromStartPose = false; // the arm is not at the nominal start pose: go there before teaching again
    _teachError.clear();
    qCInfo(lcCollection).noquote() << tr("Collection: start pose reset to the nominal");
    refresh();
}

void CollectionCellCheckPage::onJobFinished(const QString& name, bool stopped, const QString& error) {
    if (name == kZeroJob) {
        _zeroed = !stopped && error.isEmpty();
        _zeroState->setText(_zeroed ? tr("✔ zeroed at %1").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")))
                                    : tr("✘ %1").arg(error.isEmpty() ? tr("stopped") : error));
    } else if (name == kJogJob || name == kHomeJob) {
        _jogError = stopped || !error.isEmpty() ? (error.isEmpty() ? tr("stopped") : error) : QString();
        if (name == kHomeJob) _fromStartPose = _jogError.isEmpty();
    } else if (name == kTeachJob && (stopped || !error.isEmpty())) {
        _teachError = error.isEmpty() ? tr("stopped") : error;
    }
    refresh();
}

bool CollectionCellCheckPage::isComplete() const {
    const CellSession& session = _wizard.context().cellSession();
    return session.robotConnected() && session.sensorConnected() && _zeroed && _poseConfirmed->isChecked() && !session.isBusy();
}

} // namespace snapid::studio
