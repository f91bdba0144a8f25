// SPDX-License-Identifier: Apache-2.0
// The training-settings panel of the retrain workflow: the core's TrainingSettings (t_span,
// probe t_span, p, fPCA form and scope, split selection, folds, C, gamma), the validation
// dataset, the acceptance gate, and "Recommend t_span" with its sweep's result.
#pragma once

#include "project/ProjectSettings.h"

#include <QStringList>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace snapid::studio {

class TrainingSettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit TrainingSettingsPanel(QWidget* parent = nullptr);

    /// The settings as shown (fields the panel does not show keep the values last set).
    snapid::project::ProjectSettings settings() const;
    /// Shows `settings`; emits nothing.
    void setSettings(const snapid::project::ProjectSettings& settings);
    /// The datasets the user may validate on (the project's, without the training one).
    void setValidationChoices(const QStringList& datasetNames);

    /// While a sweep runs the button turns into Cancel and the bar shows its progress.
    void setSweepRunning(bool running);
    void setSweepProgress(const QString& text, int done, int total);
    /// One row per t_span: (t_span s, assembly-only success 0..1); the recommendation, if any.
    void showSweep(const std::vector<std::pair<double, double>>& points, std::optional<double> recommended,
                   const QString& where);
    void showSweepMessage(const QString& text);

    void retranslateUi();
    QSize sizeHint() const override;

signals:
    /// The user changed a field (settings() holds the new values).
    void settingsEdited();
    void recommendRequested();
    void recommendCancelRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void _buildUi();
    QGroupBox* _buildTrainingGroup();
    QGroupBox* _buildValidationGroup();
    QGroupBox* _buildGateGroup();
    QGroupBox* _buildRecommendGroup();
    void _connectFields();
    void _setToolTips();
    void _emitEdited();
    void _updateEnabled();
    void _applyRecommendation();

    snapid::project::ProjectSettings _settings; // what setSettings() gave: the hidden fields survive
    bool _updating = false;
    bool _sweepRunning = false;
    std::optional<double> _recommended;

    QGroupBox* _trainingGroup = nullptr;
    QGroupBox* _validationGroup = nullptr;
    QGroupBox* _gateGroup = nullptr;
    QGroupBox* _recommendGroup = nullptr;
    QLabel* _tSpanLabel = nullptr;
    QDoubleSpinBox* _tSpan = nullptr;
    QLabel* _probeLabel = nullptr;
    QCheckBox* _probeAuto = nullptr;
    QDoubleSpinBox* _probeTSpan = nullptr;
    QLabel* _componentsLabel = nullptr;
    QSpinBox* _components = nullptr;
    QLabel* _methodLabel = nullptr;
    QComboBox* _method = nullptr;
    QLabel* _basisLabel = nullptr;
    QSpinBox* _basisSize = nullptr;
    QLabel* _scopeLabel = nullptr;
    QComboBox* _scope = nullptr;
    QLabel* _selectionLabel = nullptr;
    QComboBox* _selection = nullptr;
    QLabel* _foldsLabel = nullptr;
    QSpinBox* _folds = nullptr;
    QLabel* _cLabel = nullptr;
    QDoubleSpinBox* _c = nullptr;
    QLabel* _gammaLabel = nullptr;
    QDoubleSpinBox* _gamma = nullptr;
    QCheckBox* _gridSearch = nullptr;
    QLabel* _validationLabel = nullptr;
    QComboBox* _validation = nullptr;
    QLabel* _minSuccessLabel = nullptr;
    QDoubleSpinBox* _minSuccess = nullptr;
    QLabel* _nodeFloorLabel = nullptr;
    QDoubleSpinBox* _nodeFloor = nullptr;
    QLabel* _targetLabel = nullptr;
    QDoubleSpinBox* _target = nullptr;
    QPushButton* _recommend = nullptr;
    QProgressBar* _sweepProgress = nullptr;
    QLabel* _sweepText = nullptr;
    QTableWidget* _sweepTable = nullptr;
    QPushButton* _applyRecommended = nullptr;
    QPushButton* _defaults = nullptr;
};

} // namespace snapid::studio
