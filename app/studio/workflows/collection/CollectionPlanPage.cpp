// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/CollectionPlanPage.h"
#include "CoreMessageText.h"

#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/OffsetPlaneWidget.h"
#include "workflows/collection/SuggestedOffsetTable.h"

#include "CellSession.h"
#include "workflows/WorkflowContext.h"

#include "cell/CampaignAppend.h"
#include "cell/ExpectedPlanStates.h"
#include "cell/OffsetPlan.h"
#include "method/Error.h"
#include "method/PlanSizeCheck.h"
#include "method/TrainingSettings.h"
#include "method/OffsetSuggestion.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSettings>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>
#include <filesystem>

namespace snapid::studio {

namespace {

CheckedDoubleSpinBox* spin(const QString& name, double min, double max, double step, double value, const QString& suffix) {
    auto* box = new CheckedDoubleSpinBox;
    box->setObjectName(name);
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setDecimals(2);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}

CheckedIntSpinBox* intSpin(const QString& name, int min, int max, int value) {
    auto* box = new CheckedIntSpinBox;
    box->setObjectName(name);
    box->setRange(min, max);
    box->setValue(value);
    return box;
}

// A motion of `travel` at `speed` with `accel`: the trapezoid (or triangle) profile's duration.
double moveSeconds(double travel, double speed, double accel) {
    travel = std::abs(travel);
    if (travel <= 0 || speed <= 0 || accel <= 0) return 0.0;
    const double ramp = speed * speed / accel; // the distance of accelerating and braking
    if (travel <= ramp) return 2.0 * std::sqrt(travel / accel);
    return travel / speed + speed / accel;
}

} // namespace

double estimatedTrialSeconds(const snapid::cell::TrialProcedureSettings& s) {
    constexpr double kResetTravel_mm = 10.0; // the reset pose above the start pose
    double t = moveSeconds(kResetTravel_mm, s.approachSpeed_mm_s, s.approachAccel_mm_s2) + s.settle_s;
    const double insertion = s.assemblyTravel_mm + s.completionTravel_mm;
    if (!s.probing) return t + moveSeconds(insertion, s.assemblySpeed_mm_s, s.assemblyAccel_mm_s2) + s.recordMargin_s;
    t += s.assemblyStop_s + s.recordMargin_s;
    t += moveSeconds(s.probeBackoff_mm, s.probeSpeed_mm_s, s.probeAccel_mm_s2);
    t += 4.0 * std::max(s.probeRecord_s, moveSeconds(s.probeTravel_mm, s.probeSpeed_mm_s, s.probeAccel_mm_s2));
    t += moveSeconds(kResetTravel_mm, s.approachSpeed_mm_s, s.approachAccel_mm_s2) + s.settle_s;
    t += moveSeconds(insertion, s.assemblySpeed_mm_s, s.assemblyAccel_mm_s2) + s.recordMargin_s;
    return t;
}

CollectionPlanPage::CollectionPlanPage(CollectionWizard& wizard) : _wizard(wizard) {
    setObjectName(QStringLiteral("collectionPlanPage"));
    setTitle(tr("Plan"));
    setSubTitle(tr("The start-pose offsets to visit, how often and in which order."));

    _name = new QLineEdit;
    _name->setObjectName(QStringLiteral("collectionDatasetName"));
    _name->setToolTip(tr("The dataset folder in the project (datasets/NAME) the campaign writes"));
    _source = new QComboBox;
    _source->setObjectName(QStringLiteral("collectionPlanSource"));
    _source->addItem(tr("Grid"), Grid);
    _source->addItem(tr("Random offsets"), Random);
    _source->addItem(tr("CSV file of offsets"), Csv);
    _source->addItem(tr("Suggest more (from the model)"), Suggest);
    _sourcePages = new QStackedWidget;
    _sourcePages->addWidget(buildGridFields());
    _sourcePages->addWidget(buildRandomFields());
    _sourcePages->addWidget(buildCsvFields());
    _sourcePages->addWidget(buildSuggestFields());

    auto* left = new QVBoxLayout;
    left->addLayout(buildCampaignForm());
    left->addStretch(1); // the fields stay together at the top
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 0);
    layout->addLayout(buildPreview(), 1);

    restoreSettings();
    connectFields();
}

QWidget* CollectionPlanPage::buildGridFields() {
    // The paper's grid by default: +-2 mm / +-2 deg at 0.5 (81 patterns).
    auto* grid = new QWidget;
    auto* form = new QFormLayout(grid);
    _gridRangeX = spin(QStringLiteral("gridRangeX"), 0.0, 10.0, 0.5, 2.0, tr(" mm"));
    _gridStepX = spin(QStringLiteral("gridStepX"), 0.05, 10.0, 0.25, 0.5, tr(" mm"));
    _gridRangeTheta = spin(QStringLiteral("gridRangeTheta"), 0.0, 10.0, 0.5, 2.0, tr(" °"));
    _gridStepTheta = spin(QStringLiteral("gridStepTheta"), 0.05, 10.0, 0.25, 0.5, tr(" °"));
    addCheckedRow(form, tr("dx range ±"), _gridRangeX);
    addCheckedRow(form, tr("dx step"), _gridStepX);
    addCheckedRow(form, tr("dθz range ±"), _gridRangeTheta);
    addCheckedRow(form, tr("dθz step"), _gridStepTheta);
    return grid;
}

QWidget* CollectionPlanPage::buildRandomFields() {
    auto* random = new QWidget;
    auto* form = new QFormLayout(random);
    _randomCount = intSpin(QStringLiteral("randomCount"), 1, 10000, 50);
    _randomRangeX = spin(QStringLiteral("randomRangeX"), 0.0, 10.0, 0.5, 2.0, tr(" mm"));
    _randomRangeTheta = spin(QStringLiteral("randomRangeTheta"), 0.0, 10.0, 0.5, 2.0, tr(" °"));
    _randomSeed = intSpin(QStringLiteral("randomSeed"), 0, 1000000, 1);
    addCheckedRow(form, tr("Offsets"), _randomCount);
    addCheckedRow(form, tr("dx range ±"), _randomRangeX);
    addCheckedRow(form, tr("dθz range ±"), _randomRangeTheta);
    addCheckedRow(form, tr("Seed"), _randomSeed);
    return random;
}

QWidget* CollectionPlanPage::buildCsvFields() {
    auto* csv = new QWidget;
    auto* row = new QHBoxLayout(csv);
    _csvPath = new QLineEdit;
    _csvPath->setObjectName(QStringLiteral("csvPath"));
    _csvPath->setPlaceholderText(tr("offsets.csv (columns dx_mm, dtheta_z_deg)"));
    _csvBrowse = new QPushButton(tr("Browse…"));
    _csvBrowse->setObjectName(QStringLiteral("csvBrowse"));
    row->addWidget(_csvPath, 1);
    row->addWidget(_csvBrowse);
    return csv;
}

QWidget* CollectionPlanPage::buildSuggestFields() {
    auto* suggest = new QWidget;
    auto* form = new QFormLayout(suggest);
    _suggestCount = intSpin(QStringLiteral("suggestCount"), 1, 200, 12);
    _suggestButton = new QPushButton(tr("Suggest"));
    _suggestButton->setObjectName(QStringLiteral("suggestButton"));
    _suggestStatus = new QLabel;
    _suggestStatus->setObjectName(QStringLiteral("suggestStatus"));
    _suggestStatus->setWordWrap(true);
    addCheckedRow(form, tr("Offsets"), _suggestCount);
    form->addRow(QString(), _suggestButton);
    form->addRow(_suggestStatus);
    return suggest;
}

QFormLayout* CollectionPlanPage::buildCampaignForm() {
    _repeats = intSpin(QStringLiteral("collectionRepeats"), 1, 100, 1);
    _shuffle = new QCheckBox(tr("Shuffle the order"));
    _shuffle->setObjectName(QStringLiteral("collectionShuffle"));
    _shuffle->setChecked(true);
    _seed = intSpin(QStringLiteral("collectionSeed"), 0, 1000000, 1);
    _seed->setToolTip(tr("Seeds the order and every trial's own randomness"));
    _probing = new QCheckBox(tr("Probing (±x moves after the assembly stop)"));
    _probing->setObjectName(QStringLiteral("collectionProbing"));
    _probing->setChecked(true);
    auto* form = new QFormLayout;
    form->addRow(tr("Trials go to"), buildDatasetChoice());
    form->addRow(tr("Dataset"), _name);
    form->addRow(tr("Offsets from"), _source);
    form->addRow(_sourcePages);
    addCheckedRow(form, tr("Repeats"), _repeats);
    addCheckedRow(form, tr("Order seed"), _seed);
    form->addRow(_shuffle);
    form->addRow(_probing);
    return form;
}

QWidget* CollectionPlanPage::buildDatasetChoice() {
    _newDataset = new QRadioButton(tr("A new dataset"));
    _newDataset->setObjectName(QStringLiteral("collectionNewDataset"));
    _newDataset->setChecked(true);
    _continueDataset = new QRadioButton(tr("The active dataset (continue its campaign)"));
    _continueDataset->setObjectName(QStringLiteral("collectionContinueDataset"));
    _continueDataset->setToolTip(continueToolTip());
    _continueNote = new QLabel;
    _continueNote->setObjectName(QStringLiteral("collectionContinueNote"));
    _continueNote->setWordWrap(true);
    _continueNote->hide();
    auto* choice = new QWidget;
    auto* column = new QVBoxLayout(choice);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(_newDataset);
    column->addWidget(_continueDataset);
    column->addWidget(_continueNote); // beside the choice: what continuing does, or why it cannot
    return choice;
}

QString CollectionPlanPage::continueToolTip() {
    return tr("The plan's trials are added to the active dataset's campaign, their ids after its own; nothing recorded "
              "changes. The part and the trial procedure must be the campaign's.");
}

bool CollectionPlanPage::continuing() const { return _continueDataset->isChecked(); }

void CollectionPlanPage::readActiveCampaign() {
    const snapid::project::Project* project = _wizard.context().project();
    _activeDataset = project ? QString::fromStdString(project->activeDataset()) : QString();
    _activeOffsets.clear();
    _continueProblem.clear();
    if (!_activeDataset.isEmpty()) try {
        for (const auto& trial : snapid::cell::loadCampaignToAppend(project->datasetFolder(_activeDataset.toStdString())).trials)
            _activeOffsets.push_back(trial.offset);
    } catch (const std::exception& e) {
        _continueProblem = tr("'%1' cannot be continued: %2").arg(_activeDataset, coreMessageText(e));
    }
    // Offered only when it can be continued; otherwise why, beside it and in its tooltip.
    _continueDataset->setEnabled(!_activeDataset.isEmpty() && _continueProblem.isEmpty());
    _continueDataset->setToolTip(_continueProblem.isEmpty() ? continueToolTip() : _continueProblem);
    if (!_continueDataset->isEnabled() && continuing()) {
        const QSignalBlocker block(_continueDataset); // one update below, not one per toggle
        _newDataset->setChecked(true);
    }
    updateDatasetChoice();
}

void CollectionPlanPage::updateDatasetChoice() {
    if (continuing()) {
        if (_name->isEnabled()) _newName = _name->text();
        _name->setText(_activeDataset);
        _name->setEnabled(false);
        _continueNote->setText(tr("The plan's trials are added to the campaign of '%1' after its %n trial(s), their "
                                  "ids continuing; nothing recorded changes.", nullptr,
                                  static_cast<int>(_activeOffsets.size()))
                                   .arg(_activeDataset));
    } else {
        if (!_name->isEnabled()) {
            _name->setText(_newName);
            _name->setEnabled(true);
        }
        _continueNote->setText(_continueProblem);
    }
    _continueNote->setVisible(!_continueNote->text().isEmpty());
    updatePlan();
}

QVBoxLayout* CollectionPlanPage::buildPreview() {
    _preview = new OffsetPlaneWidget;
    _preview->setObjectName(QStringLiteral("planPreview"));
    _summary = new QLabel;
    _summary->setObjectName(QStringLiteral("collectionPlanSummary"));
    _summary->setWordWrap(true);
    _sizeWarning = new QLabel;
    _sizeWarning->setObjectName(QStringLiteral("collectionPlanSizeWarning"));
    _sizeWarning->setWordWrap(true);
    _sizeWarning->setStyleSheet(QStringLiteral("color: #b35c00;"));
    _sizeWarning->hide();
    _suggestedTable = new SuggestedOffsetTable;
    _suggestedTable->hide();
    auto* right = new QVBoxLayout;
    right->addWidget(_preview, 1);
    right->addWidget(_suggestedTable, 1);
    right->addWidget(_summary);
    right->addWidget(_sizeWarning);
    return right;
}

template <class Box>
void CollectionPlanPage::addCheckedRow(QFormLayout* form, const QString& label, CheckedSpinBox<Box>* box) {
    form->addRow(label, withRangeLabel(box));
    _checked.push_back({label, box, box->entry(), [box] { return box->entryProblem(); }});
    // A value set by the program (or stepped) rewrites the entry without its textChanged.
    connect(box, &Box::valueChanged, this, &CollectionPlanPage::updatePlan);
}

void CollectionPlanPage::restoreSettings() {
    QSettings settings;
    settings.beginGroup(QLatin1String(kCollectionSettingsGroup));
    _source->setCurrentIndex(std::clamp(settings.value(QStringLiteral("source"), 0).toInt(), 0, 2));
    _repeats->setValue(settings.value(QStringLiteral("repeats"), 1).toInt());
    _probing->setChecked(settings.value(QStringLiteral("probing"), true).toBool());
    _shuffle->setChecked(settings.value(QStringLiteral("shuffle"), true).toBool());
    _csvPath->setText(settings.value(QStringLiteral("csv")).toString());
    settings.endGroup();
    _sourcePages->setCurrentIndex(_source->currentIndex());
}

void CollectionPlanPage::connectFields() {
    // Every keystroke: a refused entry shows at once as the plan's error (and blocks Next).
    for (const CheckedField& field : _checked)
        connect(field.entry, &QLineEdit::textChanged, this, &CollectionPlanPage::updatePlan);
    connect(_source, &QComboBox::currentIndexChanged, this, [this](int index) {
        _sourcePages->setCurrentIndex(index);
        // "Suggest more" fills the gaps of the active dataset: continuing it is the natural choice
        // (offered only when its campaign can be continued).
        if (_source->itemData(index).toInt() == Suggest && _continueDataset->isEnabled()) _continueDataset->setChecked(true);
        updatePlan();
    });
    connect(_probing, &QCheckBox::toggled, this, &CollectionPlanPage::updatePlan);
    connect(_shuffle, &QCheckBox::toggled, this, &CollectionPlanPage::updatePlan);
    connect(_csvPath, &QLineEdit::editingFinished, this, &CollectionPlanPage::updatePlan);
    connect(_name, &QLineEdit::textChanged, this, &QWizardPage::completeChanged);
    connect(_continueDataset, &QRadioButton::toggled, this, &CollectionPlanPage::updateDatasetChoice);
    // The wizard is not modal: another project or active dataset may come while the page is
    // shown (initializePage reads it again when the page comes back; a running campaign's trials
    // change the dataset often).
    const auto recheck = [this] {
        if (_wizard.currentPage() == this) readActiveCampaign();
    };
    connect(&_wizard.context(), &WorkflowContext::projectChanged, this, recheck);
    connect(&_wizard.context(), &WorkflowContext::datasetChanged, this, recheck);
    connect(_csvBrowse, &QPushButton::clicked, this, &CollectionPlanPage::chooseCsv);
    connect(_suggestButton, &QPushButton::clicked, this, &CollectionPlanPage::computeSuggestions);
    connect(&_suggestWatcher, &QFutureWatcher<OffsetSuggestionResult>::finished, this, [this] {
        const OffsetSuggestionResult result = _suggestWatcher.result();
        _suggestButton->setEnabled(true);
        _suggested.clear();
        for (const snapid::SuggestedOffset& s : result.suggestions) {
            snapid::cell::PoseOffset o;
            o.dx_mm = s.offset.dx_mm;
            o.dtheta_z_deg = s.offset.dtheta_z_deg;
            _suggested.push_back(o);
        }
        _suggestedTable->setSuggestions(result.suggestions);
        _suggestStatus->setText(result.error.isEmpty() ? tr("%n offset(s) where the model is least sure.", nullptr,
                                                            static_cast<int>(_suggested.size()))
                                                      : result.error);
        updatePlan();
    });
}

QString CollectionPlanPage::entryProblem() const {
    // Only the fields on view: the other sources' fields do not make this plan.
    for (const CheckedField& field : _checked) {
        if (!field.box->isVisibleTo(this)) continue;
        if (const QString problem = field.problem(); !problem.isEmpty())
            return QStringLiteral("%1 %2").arg(field.label.trimmed(), problem);
    }
    return {};
}

void CollectionPlanPage::initializePage() {
    if (_name->text().isEmpty())
        _name->setText(QStringLiteral("campaign-") + QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmm")));
    WorkflowContext& window = _wizard.context();
    const bool canSuggest = window.model() && window.dataset();
    _suggestButton->setEnabled(canSuggest);
    _suggestStatus->setText(canSuggest ? tr("Offsets where the active model is least sure of the active dataset.")
                                       : tr("Needs a model and a dataset in the project."));
    readActiveCampaign(); // the active dataset may have changed since the page was shown
}

snapid::cell::TrialProcedureSettings CollectionPlanPage::procedure() const {
    snapid::cell::TrialProcedureSettings p = _wizard.context().cellSession().description().procedure;
    p.probing = _probing->isChecked();
    return p;
}

int CollectionPlanPage::trialCount() const { return static_cast<int>(_patterns.size()) * _repeats->value(); }

void CollectionPlanPage::updatePlan() {
    _error = entryProblem();
    _patterns.clear();
    if (_error.isEmpty()) try {
        switch (_source->currentData().toInt()) {
        case Grid:
            _patterns = snapid::cell::gridOffsets({_gridRangeX->value(), _gridRangeTheta->value(), _gridStepX->value(),
                                                   _gridStepTheta->value()});
            break;
        case Random:
            _patterns = snapid::cell::randomOffsets(_randomCount->value(), _randomRangeX->value(),
                                                    _randomRangeTheta->value(), static_cast<std::uint64_t>(_randomSeed->value()));
            break;
        case Csv:
            if (_csvPath->text().isEmpty()) _error = tr("Choose a CSV file of offsets.");
            else _patterns = snapid::cell::loadOffsetCsv(_csvPath->text().toStdString());
            break;
        case Suggest:
            _patterns = _suggested;
            if (_patterns.empty()) _error = tr("Press Suggest to compute the offsets.");
            break;
        }
    } catch (const std::exception& e) {
        _error = coreMessageText(e);
    }

    std::vector<OffsetPlaneWidget::Point> points;
    for (const auto& o : _patterns) points.push_back({o.dx_mm, o.dtheta_z_deg, OffsetPlaneWidget::Point::Kind::Planned, {}});
    _preview->setPoints(std::move(points));
    _suggestedTable->setVisible(_source->currentData().toInt() == Suggest && !_suggested.empty());
    if (!_error.isEmpty()) {
        _summary->setText(_error);
    } else {
        const double perTrial_s = estimatedTrialSeconds(procedure());
        const double total_min = perTrial_s * trialCount() / 60.0;
        _summary->setText(tr("%1 offsets × %2 = <b>%3 trials</b>, about %4 min (%5 s per trial, without the operator's time)")
                              .arg(_patterns.size())
                              .arg(_repeats->value())
                              .arg(trialCount())
                              .arg(total_min, 0, 'f', total_min < 10 ? 1 : 0)
                              .arg(perTrial_s, 0, 'f', 1));
    }
    updateSizeWarning();
    emit completeChanged();
}

// A warning, not a refusal: a small campaign may be joined with others before training.
void CollectionPlanPage::updateSizeWarning() {
    const snapid::TrainingSettings defaults;
    snapid::PlanSize size;
    size.trialsPerState = snapid::cell::expectedStateCounts(_patterns, _repeats->value(), procedure().deadZone);
    // Continuing a campaign: the dataset it trains on holds the campaign's trials too.
    if (continuing())
        for (const auto& [state, count] : snapid::cell::expectedStateCounts(_activeOffsets, 1, procedure().deadZone))
            size.trialsPerState[state] += count;
    size.folds = defaults.folds;
    size.components = defaults.fpca.components;
    const snapid::PlanSizeVerdict verdict = snapid::checkPlanSize(size);
    _sizeWarning->setVisible(_error.isEmpty() && !verdict.fullSettings);
    if (verdict.fullSettings) {
        _sizeWarning->clear();
    } else if (verdict.stateCount < 2) {
        _sizeWarning->setText(tr("This plan reaches %n state(s): a model needs trials of at least two states.", nullptr,
                                 verdict.stateCount));
    } else if (verdict.nodeLeaf) {
        _sizeWarning->setText(tr("Small for the default settings: states %1 and %2 get only %3 trials together, too few "
                                 "to cross-validate a split. The tree's node for them becomes a leaf, and the tree "
                                 "cannot identify state %4. Plan more offsets or repeats for those states.")
                                  .arg(verdict.smallStateA)
                                  .arg(verdict.smallStateB)
                                  .arg(verdict.nodeTrials)
                                  .arg(verdict.leafState == verdict.smallStateA ? verdict.smallStateB
                                                                               : verdict.smallStateA));
    } else {
        _sizeWarning->setText(tr("Small for the default settings (%1 folds, %2 fPCA scores): states %3 and %4 get only "
                                 "%5 trials together, and a fold of the split selection leaves %6 of them, too few to "
                                 "fit %2 scores. The tree's node for them uses %n score(s) instead and separates them "
                                 "less reliably. Plan more offsets or repeats for those states.",
                                 nullptr, verdict.nodeComponents)
                                  .arg(size.folds)
                                  .arg(size.components)
                                  .arg(verdict.smallStateA)
                                  .arg(verdict.smallStateB)
                                  .arg(verdict.nodeTrials)
                                  .arg(verdict.fitTrials));
    }
}

void CollectionPlanPage::chooseCsv() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Offsets"), _csvPath->text(), tr("CSV files (*.csv);;All files (*)"));
    if (file.isEmpty()) return;
    _csvPath->setText(file);
    updatePlan();
}

void CollectionPlanPage::computeSuggestions() {
    WorkflowContext& window = _wizard.context();
    if (!window.model() || !window.dataset()) return;
    _suggestButton->setEnabled(false);
    _suggestStatus->setText(tr("Computing…"));
    snapid::OffsetSuggestionSettings settings;
    settings.count = _suggestCount->value();
    // Copies: the window may replace its documents while this runs.
    _suggestWatcher.setFuture(QtConcurrent::run([model = *window.model(), dataset = *window.dataset(), settings] {
        OffsetSuggestionResult result;
        try {
            result.suggestions = snapid::suggestOffsets(model, dataset, settings);
        } catch (const std::exception& e) {
            result.error = coreMessageText(e);
        }
        return result;
    }));
}

bool CollectionPlanPage::isComplete() const {
    const QString name = _name->text().trimmed();
    // Continuing: the name is the existing folder's, whatever it is.
    if (continuing()) return !_patterns.empty(); // offered only when it can be continued
    return !_patterns.empty() && snapid::isValidTrialId(name.toStdString());
}

void CollectionPlanPage::saveSettings() const {
    QSettings settings;
    settings.beginGroup(QLatin1String(kCollectionSettingsGroup));
    settings.setValue(QStringLiteral("source"), std::min(_source->currentIndex(), 2));
    settings.setValue(QStringLiteral("repeats"), _repeats->value());
    settings.setValue(QStringLiteral("probing"), _probing->isChecked());
    settings.setValue(QStringLiteral("shuffle"), _shuffle->isChecked());
    settings.setValue(QStringLiteral("csv"), _csvPath->text());
    settings.endGroup();
}

bool CollectionPlanPage::validatePage() {
    WorkflowContext& window = _wizard.context();
    if (!window.project()) {
        _summary->setText(tr("Open or create a project first: the campaign is written into its datasets folder."));
        return false;
    }
    const QString name = _name->text().trimmed();
    const auto folder = window.project()->datasetFolder(name.toStdString());
    if (!continuing() && QDir(QString::fromStdString(folder.string())).exists()) {
        _summary->setText(tr("The project already has a dataset '%1': choose another name.").arg(name));
        return false;
    }
    snapid::cell::CampaignSettings s;
    s.name = name.toStdString();
    const char* descriptions[] = {"grid", "random", "csv", "suggested"};
    s.planDescription = descriptions[std::clamp(_source->currentData().toInt(), 0, 3)];
    s.patterns = _patterns;
    s.repeats = _repeats->value();
    s.shuffle = _shuffle->isChecked();
    s.seed = static_cast<std::uint64_t>(_seed->value());
    s.procedure = procedure();
    try {
        snapid::cell::CampaignPlan plan = snapid::cell::makeCampaignPlan(s, window.cellSession().description().part);
        if (continuing()) {
            // The CLI's --append: the same part and procedure, checked here before the cell check.
            const auto file = snapid::cell::campaignPlanFile(folder);
            snapid::cell::CampaignPlan joined = snapid::cell::appendedCampaignPlan(snapid::cell::loadCampaignToAppend(folder), plan, file.string());
            _wizard.setAppendedPlan(std::move(plan), std::move(joined), name);
        } else {
            _wizard.setPlan(std::move(plan), name);
        }
    } catch (const std::exception& e) {
        const QString why = coreMessageText(e);
        _summary->setText(continuing() ? tr("Cannot continue the dataset '%1': %2").arg(name, why) : why);
        if (continuing()) qCWarning(lcCollection).noquote() << tr("Collection: dataset '%1' not continued: %2").arg(name, why);
        return false;
    }
    saveSettings();
    return true;
}

} // namespace snapid::studio
