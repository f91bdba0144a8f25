// SPDX-License-Identifier: Apache-2.0
// Wizard page 1: the offset plan (grid, random, a CSV list, or "suggest more" from the model,
// each suggestion listed with why), repeats, order, probing; a preview on the dx–dθz plane, the
// trial count and the time it takes;
// a new dataset, or the plan's trials added to the active dataset's campaign (as `--append`).
#pragma once

#include "cell/TaskFrame.h"
#include "cell/TrialProcedure.h"
#include "method/OffsetSuggestion.h"
#include "workflows/CheckedSpinBox.h"

#include <QFutureWatcher>
#include <QString>
#include <QWizardPage>

#include <functional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QStackedWidget;
class QVBoxLayout;

namespace snapid::studio {

class CollectionWizard;
class OffsetPlaneWidget;
class SuggestedOffsetTable;

/// Seconds one trial of `procedure` takes on the cell (its motions at their speeds, no operator).
double estimatedTrialSeconds(const snapid::cell::TrialProcedureSettings& procedure);

/// What "Suggest more" computed off the GUI thread: the offsets, best first, with the core's
/// (English) reasons, translated where they are shown.
struct OffsetSuggestionResult {
    std::vector<snapid::SuggestedOffset> suggestions;
    QString error;
};

class CollectionPlanPage : public QWizardPage {
    Q_OBJECT
public:
    enum Source { Grid, Random, Csv, Suggest };

    explicit CollectionPlanPage(CollectionWizard& wizard);

    /// The offsets of the chosen source (one per pattern, before repeats); empty with the reason
    /// in planError() when it cannot make them.
    std::vector<snapid::cell::PoseOffset> patterns() const { return _patterns; }
    QString planError() const { return _error; }
    int trialCount() const;

    /// "Continue the active dataset" is chosen: the plan's trials join its campaign.
    bool continuing() const;

    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;

private:
    QWidget* buildGridFields();
    QWidget* buildRandomFields();
    QWidget* buildCsvFields();
    QWidget* buildSuggestFields();
    QFormLayout* buildCampaignForm();
    /// New dataset or continue the active one, and the note on the dataset to continue.
    QWidget* buildDatasetChoice();
    /// Reads the active dataset's campaign (its offsets, or why it cannot be continued) and offers
    /// to continue it only when it can; then updateDatasetChoice().
    void readActiveCampaign();
    /// Follows the choice: the name field, the note beside the choice, then the plan.
    void updateDatasetChoice();
    static QString continueToolTip();
    QVBoxLayout* buildPreview();
    /// A form row of `box` with its range, its entry checked by entryProblem().
    template <class Box>
    void addCheckedRow(QFormLayout* form, const QString& label, CheckedSpinBox<Box>* box);
    void restoreSettings();
    void connectFields();
    /// The first refused entry among the fields on view ("dx range ± “abc99” is not …"), or empty.
    QString entryProblem() const;
    void updatePlan();
    void updateSizeWarning();
    void chooseCsv();
    void computeSuggestions();
    void saveSettings() const;
    snapid::cell::TrialProcedureSettings procedure() const;

    CollectionWizard& _wizard;
    QLineEdit* _name = nullptr;
    QRadioButton* _newDataset = nullptr;
    QRadioButton* _continueDataset = nullptr;
    QLabel* _continueNote = nullptr;
    QString _newName; ///< the typed name while the active dataset's is shown
    QComboBox* _source = nullptr;
    QStackedWidget* _sourcePages = nullptr;
    CheckedDoubleSpinBox* _gridRangeX = nullptr;
    CheckedDoubleSpinBox* _gridRangeTheta = nullptr;
    CheckedDoubleSpinBox* _gridStepX = nullptr;
    CheckedDoubleSpinBox* _gridStepTheta = nullptr;
    CheckedIntSpinBox* _randomCount = nullptr;
    CheckedDoubleSpinBox* _randomRangeX = nullptr;
    CheckedDoubleSpinBox* _randomRangeTheta = nullptr;
    CheckedIntSpinBox* _randomSeed = nullptr;
    QLineEdit* _csvPath = nullptr;
    QPushButton* _csvBrowse = nullptr;
    CheckedIntSpinBox* _suggestCount = nullptr;
    QPushButton* _suggestButton = nullptr;
    QLabel* _suggestStatus = nullptr;
    CheckedIntSpinBox* _repeats = nullptr;
    QCheckBox* _shuffle = nullptr;
    CheckedIntSpinBox* _seed = nullptr;
    QCheckBox* _probing = nullptr;
    OffsetPlaneWidget* _preview = nullptr;
    SuggestedOffsetTable* _suggestedTable = nullptr; ///< on view with the suggestions as the plan
    QLabel* _summary = nullptr;
    QLabel* _sizeWarning = nullptr;

    struct CheckedField {
        QString label;
        QWidget* box;
        QLineEdit* entry;
        std::function<QString()> problem;
    };
    std::vector<CheckedField> _checked;

    std::vector<snapid::cell::PoseOffset> _patterns;
    std::vector<snapid::cell::PoseOffset> _suggested;
    QString _error;
    QString _activeDataset; ///< the project's active dataset as last read (empty: none)
    std::vector<snapid::cell::PoseOffset> _activeOffsets; ///< its campaign's trials
    QString _continueProblem; ///< why it cannot be continued (empty: it can, or there is none)
    QFutureWatcher<OffsetSuggestionResult> _suggestWatcher;
};

} // namespace snapid::studio
