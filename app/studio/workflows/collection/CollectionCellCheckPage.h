// Wizard page 2: the cell is ready: robot and sensor connected, the sensor zeroed, the nominal
// start pose confirmed (jogged in small steps through the safety envelope), the limits shown.
#pragma once

#include <QString>
#include <QWizardPage>

class QCheckBox;
class QComboBox;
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
    void refresh();
    void zeroSensor();
    /// A small relative move on the worker (the session's safe arm); dz > 0 is down.
    void jog(double dx_mm, double dy_mm, double dz_mm);
    void goToStart();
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
    QTableWidget* _limits = nullptr;
    bool _zeroed = false;
    QString _jogError; ///< why the last jog did not complete
    double _jogX_mm = 0.0, _jogY_mm = 0.0, _jogZ_mm = 0.0; ///< from the start pose, as commanded
};

} // namespace snapid::studio
