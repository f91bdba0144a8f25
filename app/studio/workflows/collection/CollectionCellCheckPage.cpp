#include "workflows/collection/CollectionCellCheckPage.h"

#include "workflows/collection/CollectionWizard.h"

#include "CellSession.h"
#include "MainWindow.h"

#include "cell/SafetyLimits.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTime>
#include <QVBoxLayout>

namespace snapid::studio {

namespace {
const QString kZeroJob = QStringLiteral("collection: zero sensor");
const QString kJogJob = QStringLiteral("collection: jog");
constexpr double kJogSpeed_mm_s = 5.0;
constexpr double kJogForceStop_N = 20.0; // a jog never presses on the part
} // namespace

CollectionCellCheckPage::CollectionCellCheckPage(CollectionWizard& wizard) : _wizard(wizard) {
    setObjectName(QStringLiteral("collectionCellCheckPage"));
    setTitle(tr("Cell check"));
    setSubTitle(tr("Robot and sensor connected, the sensor zeroed, the start pose confirmed."));
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Start campaign"));

    _robot = new QLabel;
    _robot->setObjectName(QStringLiteral("checkRobot"));
    _sensor = new QLabel;
    _sensor->setObjectName(QStringLiteral("checkSensor"));
    _zero = new QPushButton(tr("Zero the sensor"));
    _zero->setObjectName(QStringLiteral("zeroSensorButton"));
    _zeroState = new QLabel(tr("not zeroed"));
    _zeroState->setObjectName(QStringLiteral("checkZero"));

    auto* status = new QGridLayout;
    status->addWidget(new QLabel(tr("Robot")), 0, 0);
    status->addWidget(_robot, 0, 1, 1, 2);
    status->addWidget(new QLabel(tr("Sensor")), 1, 0);
    status->addWidget(_sensor, 1, 1, 1, 2);
    status->addWidget(new QLabel(tr("Zero")), 2, 0);
    status->addWidget(_zeroState, 2, 1);
    status->addWidget(_zero, 2, 2);

    auto* jogBox = new QGroupBox(tr("Start pose"));
    auto* jogGrid = new QGridLayout(jogBox);
    _step = new QComboBox;
    _step->setObjectName(QStringLiteral("jogStep"));
    for (double step : {0.1, 0.5, 1.0}) _step->addItem(tr("%1 mm").arg(step), step);
    jogGrid->addWidget(new QLabel(tr("Step")), 0, 0);
    jogGrid->addWidget(_step, 0, 1);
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
    _jogState = new QLabel;
    _jogState->setObjectName(QStringLiteral("jogState"));
    _jogState->setWordWrap(true);
    jogGrid->addWidget(_jogState, 4, 0, 1, 4);
    _poseConfirmed = new QCheckBox(tr("The part in the gripper is at the nominal start pose above the fixture"));
    _poseConfirmed->setObjectName(QStringLiteral("startPoseConfirmed"));
    jogGrid->addWidget(_poseConfirmed, 5, 0, 1, 4);

    _limits = new QTableWidget(0, 2);
    _limits->setObjectName(QStringLiteral("limitsTable"));
    _limits->setHorizontalHeaderLabels({tr("Limit in force"), tr("Value")});
    _limits->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    _limits->verticalHeader()->hide();
    _limits->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto* left = new QVBoxLayout;
    left->addLayout(status);
    left->addWidget(jogBox);
    left->addStretch(1);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    layout->addWidget(_limits, 1);

    connect(_zero, &QPushButton::clicked, this, &CollectionCellCheckPage::zeroSensor);
    connect(_poseConfirmed, &QCheckBox::toggled, this, &QWizardPage::completeChanged);
    CellSession& session = _wizard.mainWindow().cellSession();
    connect(&session, &CellSession::jobFinished, this, &CollectionCellCheckPage::onJobFinished);
    connect(&session, &CellSession::busyChanged, this, &CollectionCellCheckPage::refresh);
    connect(&session, &CellSession::cellOpened, this, &CollectionCellCheckPage::refresh);
    connect(&session, &CellSession::cellFailed, this, &CollectionCellCheckPage::refresh);
}

double CollectionCellCheckPage::jogStep_mm() const { return _step->currentData().toDouble(); }

void CollectionCellCheckPage::initializePage() {
    const CellSession& session = _wizard.mainWindow().cellSession();
    const auto table = snapid::cell::safetyLimitsTable(session.safetyLimits());
    _limits->setRowCount(static_cast<int>(table.size()));
    for (int row = 0; row < static_cast<int>(table.size()); ++row) {
        const auto& info = table[static_cast<size_t>(row)];
        auto* name = new QTableWidgetItem(QString::fromStdString(info.key));
        name->setToolTip(QString::fromStdString(info.protects));
        _limits->setItem(row, 0, name);
        _limits->setItem(row, 1, new QTableWidgetItem(QStringLiteral("%1 %2").arg(info.value).arg(QString::fromStdString(info.unit))));
    }
    refresh();
}

void CollectionCellCheckPage::refresh() {
    const CellSession& session = _wizard.mainWindow().cellSession();
    const bool robot = session.robotConnected();
    const bool sensor = session.sensorConnected();
    _robot->setText(robot ? tr("✔ %1 connected").arg(session.robotName()) : tr("✘ not connected"));
    _sensor->setText(sensor ? tr("✔ connected") : tr("✘ not connected"));
    const bool idle = !session.isBusy() && robot && sensor;
    _zero->setEnabled(idle);
    for (QPushButton* b : _jogButtons) b->setEnabled(idle);
    _jogState->setText(tr("Jogged from the start pose: x %1 mm, y %2 mm, z %3 mm")
                           .arg(_jogX_mm, 0, 'f', 1)
                           .arg(_jogY_mm, 0, 'f', 1)
                           .arg(_jogZ_mm, 0, 'f', 1) +
                       (_jogError.isEmpty() ? QString() : QStringLiteral("\n") + tr("The last jog did not complete: %1").arg(_jogError)));
    emit completeChanged();
}

void CollectionCellCheckPage::zeroSensor() {
    CellSession& session = _wizard.mainWindow().cellSession();
    if (session.runJob(kZeroJob, [](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) { devices.sensor.zero(); }))
        _zeroState->setText(tr("zeroing…"));
}

void CollectionCellCheckPage::jog(double dx_mm, double dy_mm, double dz_mm) {
    CellSession& session = _wizard.mainWindow().cellSession();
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
    _jogX_mm += dx_mm;
    _jogY_mm += dy_mm;
    _jogZ_mm += dz_mm;
    refresh();
}

void CollectionCellCheckPage::goToStart() {
    CellSession& session = _wizard.mainWindow().cellSession();
    const bool queued = session.runJob(kJogJob, [](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) {
        snapid::cell::MotionSpeed speed;
        speed.speed_mm_s = kJogSpeed_mm_s * 2;
        devices.arm.moveToStartPose({}, speed);
    });
    if (!queued) return;
    _jogX_mm = _jogY_mm = _jogZ_mm = 0.0;
    refresh();
}

void CollectionCellCheckPage::onJobFinished(const QString& name, bool stopped, const QString& error) {
    if (name == kZeroJob) {
        _zeroed = !stopped && error.isEmpty();
        _zeroState->setText(_zeroed ? tr("✔ zeroed at %1").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")))
                                    : tr("✘ %1").arg(error.isEmpty() ? tr("stopped") : error));
    } else if (name == kJogJob) {
        _jogError = stopped || !error.isEmpty() ? (error.isEmpty() ? tr("stopped") : error) : QString();
    }
    refresh();
}

bool CollectionCellCheckPage::isComplete() const {
    const CellSession& session = _wizard.mainWindow().cellSession();
    return session.robotConnected() && session.sensorConnected() && _zeroed && _poseConfirmed->isChecked() && !session.isBusy();
}

} // namespace snapid::studio
