// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/TrainingSettingsPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "method/TrainingSettingSpecs.h"

#include <QCoreApplication>

#include <cmath>

namespace snapid::studio {

namespace {

QDoubleSpinBox* doubleSpin(QWidget* parent, const char* name, double min, double max, double step, int decimals,
                           const QString& suffix = {}) {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setObjectName(QLatin1String(name));
    spin->setRange(min, max);
    spin->setSingleStep(step);
    spin->setDecimals(decimals);
    spin->setSuffix(suffix);
    spin->setKeyboardTracking(false); // one edit per value, not per digit typed
    return spin;
}

QSpinBox* intSpin(QWidget* parent, const char* name, int min, int max) {
    auto* spin = new QSpinBox(parent);
    spin->setObjectName(QLatin1String(name));
    spin->setRange(min, max);
    spin->setKeyboardTracking(false);
    return spin;
}

// The spin boxes take their ranges from the settings' descriptions in the core: an open lower
// end starts one displayed step above it, an unbounded upper end stops at the typical largest
// value. `scale` shows a fraction in percent.
double spinMin(const SettingInfo& info, int decimals, double scale) {
    return info.range.minOpen ? scale * info.range.min + std::pow(10.0, -decimals) : scale * info.range.min;
}
double spinMax(const SettingInfo& info, double scale) {
    return scale * (std::isfinite(info.range.max) ? info.range.max : info.spinMax);
}

QDoubleSpinBox* settingSpin(QWidget* parent, const char* name, const SettingInfo& info, double step, int decimals,
                            const QString& suffix = {}, double scale = 1.0) {
    return doubleSpin(parent, name, spinMin(info, decimals, scale), spinMax(info, scale), step, decimals, suffix);
}

QSpinBox* settingIntSpin(QWidget* parent, const char* name, const SettingInfo& info) {
    return intSpin(parent, name, static_cast<int>(spinMin(info, 0, 1.0)), static_cast<int>(spinMax(info, 1.0)));
}

const SettingInfo& trainingInfo(const char* key) { return trainingSettingSpec(key).info; }
const SettingInfo& projectInfo(const char* key) { return project::projectSettingSpec(key).info; }

/// The description's help and range ("... (> 0 s)"), the help through the translator.
QString settingToolTip(const SettingInfo& info) {
    return QCoreApplication::translate("snapid::SettingInfo", info.help) + QStringLiteral(" (") +
           QString::fromStdString(rangeText(info.range, info.unit)) + QLatin1Char(')');
}

/// A combo of the choices of the described setting `key` (trainingChoiceSpec), as item data.
QComboBox* combo(QWidget* parent, const char* name, const char* key) {
    auto* box = new QComboBox(parent);
    box->setObjectName(QLatin1String(name));
    for (std::string_view choice : trainingChoiceSpec(key).choices) // texts in retranslateUi()
        box->addItem(QString(), QString::fromUtf8(choice.data(), static_cast<qsizetype>(choice.size())));
    return box;
}

void selectData(QComboBox* box, const QString& key) {
    const int row = box->findData(key);
    if (row >= 0) box->setCurrentIndex(row);
}

} // namespace

TrainingSettingsPanel::TrainingSettingsPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("trainingSettingsPanel"));
    _buildUi();
    setSettings(snapid::project::ProjectSettings{});
    retranslateUi();
}

void TrainingSettingsPanel::_buildUi() {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(_buildTrainingGroup());
    layout->addWidget(_buildValidationGroup());
    layout->addWidget(_buildGateGroup());
    layout->addWidget(_buildRecommendGroup());
    _defaults = new QPushButton(this);
    _defaults->setObjectName(QStringLiteral("restoreTrainingDefaults"));
    layout->addWidget(_defaults);
    layout->addStretch(1);
    _connectFields();
}

// The core's TrainingSettings, one row each.
QGroupBox* TrainingSettingsPanel::_buildTrainingGroup() {
    _trainingGroup = new QGroupBox(this);
    auto* training = new QFormLayout(_trainingGroup);
    _tSpan = settingSpin(this, "tSpanSpin", trainingInfo("t_span_s"), 0.05, 2, QStringLiteral(" s"));
    _probeAuto = new QCheckBox(this);
    _probeAuto->setObjectName(QStringLiteral("probeTSpanAuto"));
    _probeTSpan = settingSpin(this, "probeTSpanSpin", trainingInfo("probe_t_span_s"), 0.05, 2, QStringLiteral(" s"));
    auto* probeRow = new QHBoxLayout;
    probeRow->addWidget(_probeTSpan, 1);
    probeRow->addWidget(_probeAuto);
    _components = settingIntSpin(this, "componentsSpin", trainingInfo("fpca.components"));
    _method = combo(this, "fpcaMethodCombo", "fpca.method");
    _basisSize = settingIntSpin(this, "basisSizeSpin", trainingInfo("fpca.basis_size"));
    _scope = combo(this, "fpcaScopeCombo", "scope");
    _selection = combo(this, "selectionCombo", "selection");
    _folds = settingIntSpin(this, "foldsSpin", trainingInfo("folds"));
    _c = settingSpin(this, "svmCSpin", trainingInfo("svm.C"), 0.1, 3);
    _gamma = settingSpin(this, "svmGammaSpin", trainingInfo("svm.gamma"), 0.05, 4);
    _gridSearch = new QCheckBox(this);
    _gridSearch->setObjectName(QStringLiteral("svmGridSearch"));
    _tSpanLabel = new QLabel(this);
    _probeLabel = new QLabel(this);
    _componentsLabel = new QLabel(this);
    _methodLabel = new QLabel(this);
    _basisLabel = new QLabel(this);
    _scopeLabel = new QLabel(this);
    _selectionLabel = new QLabel(this);
    _foldsLabel = new QLabel(this);
    _cLabel = new QLabel(this);
    _gammaLabel = new QLabel(this);
    training->addRow(_tSpanLabel, _tSpan);
    training->addRow(_probeLabel, probeRow);
    training->addRow(_componentsLabel, _components);
    training->addRow(_methodLabel, _method);
    training->addRow(_basisLabel, _basisSize);
    training->addRow(_scopeLabel, _scope);
    training->addRow(_selectionLabel, _selection);
    training->addRow(_foldsLabel, _folds);
    training->addRow(_cLabel, _c);
    training->addRow(_gammaLabel, _gamma);
    training->addRow(QString(), _gridSearch);
    return _trainingGroup;
}

QGroupBox* TrainingSettingsPanel::_buildValidationGroup() {
    _validationGroup = new QGroupBox(this);
    auto* validation = new QFormLayout(_validationGroup);
    _validation = new QComboBox(this);
    _validation->setObjectName(QStringLiteral("validationDatasetCombo"));
    _validation->addItem(QString(), QString()); // cross-validation
    _validationLabel = new QLabel(this);
    validation->addRow(_validationLabel, _validation);
    return _validationGroup;
}

QGroupBox* TrainingSettingsPanel::_buildGateGroup() {
    _gateGroup = new QGroupBox(this);
    auto* gate = new QFormLayout(_gateGroup);
    _minSuccess = settingSpin(this, "gateMinSuccessSpin", projectInfo("acceptance_gate.min_validation_success"), 1.0, 1,
                              QStringLiteral(" %"), 100.0);
    _nodeFloor = settingSpin(this, "gateNodeFloorSpin", projectInfo("acceptance_gate.node_floor"), 1.0, 1,
                             QStringLiteral(" %"), 100.0);
    _minSuccessLabel = new QLabel(this);
    _nodeFloorLabel = new QLabel(this);
    gate->addRow(_minSuccessLabel, _minSuccess);
    gate->addRow(_nodeFloorLabel, _nodeFloor);
    return _gateGroup;
}

// "Recommend t_span": its target, the button, the sweep's progress, table and result.
QGroupBox* TrainingSettingsPanel::_buildRecommendGroup() {
    _recommendGroup = new QGroupBox(this);
    auto* recommend = new QVBoxLayout(_recommendGroup);
    auto* targetForm = new QFormLayout;
    _target = settingSpin(this, "recommendTargetSpin", projectInfo("retrain.recommend_target"), 1.0, 1,
                          QStringLiteral(" %"), 100.0);
    _targetLabel = new QLabel(this);
    targetForm->addRow(_targetLabel, _target);
    recommend->addLayout(targetForm);
    _recommend = new QPushButton(this);
    _recommend->setObjectName(QStringLiteral("recommendTSpanButton"));
    recommend->addWidget(_recommend);
    _sweepProgress = new QProgressBar(this);
    _sweepProgress->setObjectName(QStringLiteral("sweepProgress"));
    _sweepProgress->setVisible(false);
    recommend->addWidget(_sweepProgress);
    _sweepText = new QLabel(this);
    _sweepText->setObjectName(QStringLiteral("sweepText"));
    _sweepText->setWordWrap(true);
    recommend->addWidget(_sweepText);
    _sweepTable = new QTableWidget(0, 2, this);
    _sweepTable->setObjectName(QStringLiteral("sweepTable"));
    _sweepTable->verticalHeader()->setVisible(false);
    _sweepTable->horizontalHeader()->setStretchLastSection(true);
    _sweepTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    _sweepTable->setSelectionMode(QAbstractItemView::NoSelection);
    _sweepTable->setVisible(false);
    _sweepTable->setMinimumHeight(120);
    recommend->addWidget(_sweepTable);
    _applyRecommended = new QPushButton(this);
    _applyRecommended->setObjectName(QStringLiteral("applyRecommendedTSpan"));
    _applyRecommended->setEnabled(false);
    recommend->addWidget(_applyRecommended);
    return _recommendGroup;
}

// Every field's edit emits settingsEdited(); the buttons.
void TrainingSettingsPanel::_connectFields() {
    for (auto* spin : {_tSpan, _probeTSpan, _c, _gamma, _minSuccess, _nodeFloor, _target})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &TrainingSettingsPanel::_emitEdited);
    for (auto* spin : {_components, _basisSize, _folds})
        connect(spin, &QSpinBox::valueChanged, this, &TrainingSettingsPanel::_emitEdited);
    for (auto* box : {_method, _scope, _selection, _validation})
        connect(box, &QComboBox::currentIndexChanged, this, &TrainingSettingsPanel::_emitEdited);
    for (auto* check : {_probeAuto, _gridSearch})
        connect(check, &QCheckBox::toggled, this, &TrainingSettingsPanel::_emitEdited);
    connect(_recommend, &QPushButton::clicked, this, [this] {
        if (_sweepRunning) emit recommendCancelRequested();
        else emit recommendRequested();
    });
    connect(_applyRecommended, &QPushButton::clicked, this, &TrainingSettingsPanel::_applyRecommendation);
    connect(_defaults, &QPushButton::clicked, this, [this] {
        snapid::project::ProjectSettings defaults;
        defaults.validationDataset = _settings.validationDataset; // a choice of data, not a setting
        setSettings(defaults);
        emit settingsEdited();
    });
}

// The tooltips of the described settings: the core's one-line help and range.
void TrainingSettingsPanel::_setToolTips() {
    const std::pair<QWidget*, const SettingInfo*> described[] = {
        {_tSpan, &trainingInfo("t_span_s")},
        {_probeTSpan, &trainingInfo("probe_t_span_s")},
        {_components, &trainingInfo("fpca.components")},
        {_basisSize, &trainingInfo("fpca.basis_size")},
        {_folds, &trainingInfo("folds")},
        {_c, &trainingInfo("svm.C")},
        {_gamma, &trainingInfo("svm.gamma")},
        {_minSuccess, &projectInfo("acceptance_gate.min_validation_success")},
        {_nodeFloor, &projectInfo("acceptance_gate.node_floor")},
        {_target, &projectInfo("retrain.recommend_target")}};
    for (const auto& [widget, info] : described) widget->setToolTip(settingToolTip(*info));
}

snapid::project::ProjectSettings TrainingSettingsPanel::settings() const {
    snapid::project::ProjectSettings s = _settings;
    TrainingSettings& t = s.training;
    t.tSpanSeconds = _tSpan->value();
    t.probeTSpanSeconds = _probeAuto->isChecked() ? std::nullopt : std::optional<double>(_probeTSpan->value());
    t.fpca.components = _components->value();
    t.fpca.method = fpcaMethodFromKey(_method->currentData().toString().toStdString()).value_or(t.fpca.method);
    t.fpca.basisSize = _basisSize->value();
    t.scope = fpcaScopeFromKey(_scope->currentData().toString().toStdString()).value_or(t.scope);
    t.selection = selectionFromKey(_selection->currentData().toString().toStdString()).value_or(t.selection);
    t.folds = _folds->value();
    t.svm.C = _c->value();
    t.svm.gamma = _gamma->value();
    t.svm.gridSearch = _gridSearch->isChecked();
    s.validationDataset = _validation->currentData().toString().toStdString();
    s.gate.minValidationSuccess = _minSuccess->value() / 100.0;
    s.gate.nodeFloor = _nodeFloor->value() / 100.0;
    s.recommendTarget = _target->value() / 100.0;
    return s;
}

void TrainingSettingsPanel::setSettings(const snapid::project::ProjectSettings& s) {
    _updating = true;
    _settings = s;
    const TrainingSettings& t = s.training;
    _tSpan->setValue(t.tSpanSeconds);
    _probeAuto->setChecked(!t.probeTSpanSeconds);
    if (t.probeTSpanSeconds) _probeTSpan->setValue(*t.probeTSpanSeconds);
    _components->setValue(t.fpca.components);
    selectData(_method, QString::fromUtf8(fpcaMethodKey(t.fpca.method).data()));
    _basisSize->setValue(t.fpca.basisSize);
    selectData(_scope, QString::fromUtf8(fpcaScopeKey(t.scope).data()));
    selectData(_selection, QString::fromUtf8(selectionKey(t.selection).data()));
    _folds->setValue(t.folds);
    _c->setValue(t.svm.C);
    _gamma->setValue(t.svm.gamma);
    _gridSearch->setChecked(t.svm.gridSearch);
    const QString validation = QString::fromStdString(s.validationDataset);
    if (!validation.isEmpty() && _validation->findData(validation) < 0) _validation->addItem(validation, validation);
    selectData(_validation, validation);
    _minSuccess->setValue(100.0 * s.gate.minValidationSuccess);
    _nodeFloor->setValue(100.0 * s.gate.nodeFloor);
    _target->setValue(100.0 * s.recommendTarget);
    _updating = false;
    _updateEnabled();
}

void TrainingSettingsPanel::setValidationChoices(const QStringList& datasetNames) {
    _updating = true;
    const QString current = _validation->currentData().toString();
    while (_validation->count() > 1) _validation->removeItem(1);
    for (const QString& name : datasetNames) _validation->addItem(name, name);
    if (!current.isEmpty() && _validation->findData(current) < 0) _validation->addItem(current, current);
    selectData(_validation, current);
    _updating = false;
}

void TrainingSettingsPanel::_emitEdited() {
    _updateEnabled();
    if (_updating) return;
    _settings = settings();
    emit settingsEdited();
}

void TrainingSettingsPanel::_updateEnabled() {
    _probeTSpan->setEnabled(!_probeAuto->isChecked());
    _basisSize->setEnabled(_method->currentData().toString() == QLatin1String("bspline"));
    _folds->setEnabled(_selection->currentData().toString() == QLatin1String("kfold") ||
                       _validation->currentData().toString().isEmpty()); // folds of the cross-validation too
    _c->setEnabled(!_gridSearch->isChecked());
    _gamma->setEnabled(!_gridSearch->isChecked());
}

void TrainingSettingsPanel::setSweepRunning(bool running) {
    _sweepRunning = running;
    _sweepProgress->setVisible(running);
    if (running) {
        _sweepProgress->setRange(0, 0);
        _applyRecommended->setEnabled(false);
    }
    _trainingGroup->setEnabled(!running);
    retranslateUi();
}

void TrainingSettingsPanel::setSweepProgress(const QString& text, int done, int total) {
    _sweepText->setText(text);
    if (total > 0) {
        _sweepProgress->setRange(0, total);
        _sweepProgress->setValue(done);
    }
}

void TrainingSettingsPanel::showSweep(const std::vector<std::pair<double, double>>& points,
                                      std::optional<double> recommended, const QString& where) {
    _recommended = recommended;
    _sweepTable->setRowCount(static_cast<int>(points.size()));
    for (int row = 0; row < static_cast<int>(points.size()); ++row) {
        auto* tSpan = new QTableWidgetItem(QString::number(points[row].first, 'f', 2));
        auto* rate = new QTableWidgetItem(QString::number(100.0 * points[row].second, 'f', 1) + QStringLiteral(" %"));
        if (recommended && std::abs(*recommended - points[row].first) < 1e-9) {
            QFont bold = tSpan->font();
            bold.setBold(true);
            tSpan->setFont(bold);
            rate->setFont(bold);
        }
        _sweepTable->setItem(row, 0, tSpan);
        _sweepTable->setItem(row, 1, rate);
    }
    _sweepTable->setVisible(!points.empty());
    if (recommended)
        _sweepText->setText(tr("Recommended t_span: %1 s, the earliest reaching %2 % (assembly only, %3).")
                                .arg(*recommended, 0, 'f', 2)
                                .arg(_target->value(), 0, 'f', 1)
                                .arg(where));
    else
        _sweepText->setText(tr("No t_span of the sweep reaches %1 % (assembly only, %2).")
                                .arg(_target->value(), 0, 'f', 1)
                                .arg(where));
    _applyRecommended->setEnabled(recommended.has_value());
}

void TrainingSettingsPanel::showSweepMessage(const QString& text) {
    _sweepText->setText(text);
}

void TrainingSettingsPanel::_applyRecommendation() {
    if (_recommended) _tSpan->setValue(*_recommended); // emits settingsEdited
}

void TrainingSettingsPanel::retranslateUi() {
    _trainingGroup->setTitle(tr("Training"));
    _tSpanLabel->setText(tr("Assembly t_span:"));
    _probeLabel->setText(tr("Probing t_span:"));
    _probeAuto->setText(tr("shortest probing phase"));
    _componentsLabel->setText(tr("fPCA scores per component (p):"));
    _methodLabel->setText(tr("fPCA form:"));
    _method->setItemText(0, tr("B-spline (smoothed)"));
    _method->setItemText(1, tr("discretised"));
    _basisLabel->setText(tr("B-spline basis size:"));
    _scopeLabel->setText(tr("fPCA scope:"));
    _scope->setItemText(0, tr("per node (Algorithm 1)"));
    _scope->setItemText(1, tr("global per phase"));
    _selectionLabel->setText(tr("Split selection:"));
    _selection->setItemText(0, tr("stratified k-fold"));
    _selection->setItemText(1, tr("leave-one-out (slow)"));
    _foldsLabel->setText(tr("Folds (k):"));
    _cLabel->setText(tr("SVM C:"));
    _gammaLabel->setText(tr("SVM gamma:"));
    _gridSearch->setText(tr("choose C and gamma by grid search"));
    _validationGroup->setTitle(tr("Validation"));
    _validationLabel->setText(tr("Validate on:"));
    _validation->setItemText(0, tr("cross-validation of the training data"));
    _gateGroup->setTitle(tr("Acceptance gate"));
    _minSuccessLabel->setText(tr("Minimum validation success:"));
    _nodeFloorLabel->setText(tr("No node below:"));
    _recommendGroup->setTitle(tr("Recommend t_span"));
    _targetLabel->setText(tr("Target success (assembly only):"));
    _recommend->setText(_sweepRunning ? tr("Cancel") : tr("Recommend t_span"));
    _applyRecommended->setText(tr("Use the recommended t_span"));
    _sweepTable->setHorizontalHeaderLabels({tr("t_span (s)"), tr("assembly success")});
    _defaults->setText(tr("Restore defaults"));
    _setToolTips();
}

void TrainingSettingsPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

QSize TrainingSettingsPanel::sizeHint() const {
    return {340, 720};
}

} // namespace snapid::studio
