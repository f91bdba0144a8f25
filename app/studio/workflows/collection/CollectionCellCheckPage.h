// SPDX-License-Identifier: Apache-2.0
// Wizard page 2: the cell is ready: robot and sensor connected, the sensor zeroed, the start pose
// confirmed or taught (jogged in small steps through the safety envelope from the start pose, then
// "Teach start pose" makes the jogged pose the campaign's start pose), the limits shown.
#pragma once

#include "cell/TaskFrame.h"

#include <QString>
#include <QWizardPage>

#include <optional>

class QCheckBox;
class QComboBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace snapid::studio {

class CollectionWizard;

class CollectionCellCheckPage : public QWizardPage {
    Q_OBJECT
public:
    explicit CollectionCellCheckPage(CollectionWizard& wizard);

    void initializePage() override;
    bool isComplete() const override;

private:
    // The page's sections, built once by the constructor.
    QGridLayout* buildStatusRows();
    QGridLayout* buildZeroRow();
    QGroupBox* buildStartPoseBox();
    /// The jog buttons (±x, ±y, up, down) and "Go to the start pose" in the start pose box.
    void addJogButtons(QGridLayout* jogGrid);
    void buildLimitsTable();

    void refresh();
    void zeroSensor();
    /// A small relative move on the worker (the session's safe arm); dz > 0 is down.
    void jog(double dx_mm, double dy_mm, double dz_mm);
    void goToStart();
    /// Reads the arm's pose on the worker; the job's end makes it the taught start pose.
    void teachStartPose();
    void resetStartPose();
    /// `nominalStart`: the safety envelope's (empty when the arm has none).
    void onPoseRead(const snapid::cell::TaskPose& tcp, const std::optional<snapid::cell::TaskPose>& nominalStart);
    void onJobFinished(const QString& name, bool stopped, const QString& error);
    double jogStep_mm() const;

    CollectionWizard& _wizard;
    QLabel* _robot = nullptr;
    QLabel* _sensor = nullptr;
    QLabel* _zeroState = nullptr;
    QLabel* _jogState = nullptr;
    QPushButton* _zero = nullptr;
    QComboBox* _step = nullptr;
    QList<QPushButton*> _jogButtons;
    QCheckBox* _poseConfirmed = nullptr;
    QLabel* _startPose = nullptr;
    QPushButton* _teach = nullptr;
    QPushButton* _resetPose = nullptr;
    bool _fromStartPose = false; ///< the arm went to the start pose here and only jogged since
    QTableWidget* _limits = nullptr;
    bool _zeroed = false;
    QString _jogError;   ///< why the last jog did not complete
    QString _teachError; ///< why the last teach was refused
    double _jogX_mm = 0.0, _jogY_mm = 0.0, _jogZ_mm = 0.0; ///< from the start pose, as commanded
};

} // namespace snapid::studio
