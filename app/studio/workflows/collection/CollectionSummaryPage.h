// SPDX-License-Identifier: Apache-2.0
// Wizard page 4: the campaign's counts per state, its coverage of the dx–dθz plane, and Train
// (the retrain workflow's "retrainDeployAction", when it is installed).
#pragma once

#include <QWizardPage>

class QCheckBox;
class QLabel;
class QPushButton;

namespace snapid::studio {

class CollectionWizard;
class OffsetPlaneWidget;

class CollectionSummaryPage : public QWizardPage {
    Q_OBJECT
public:
    explicit CollectionSummaryPage(CollectionWizard& wizard);

    void initializePage() override;
    /// The text of the counts (for tests and the log).
    QString countsText() const;

private:
    void train();

    CollectionWizard& _wizard;
    QLabel* _counts = nullptr;
    OffsetPlaneWidget* _plane = nullptr;
    QCheckBox* _makeActive = nullptr;
    QPushButton* _train = nullptr;
};

} // namespace snapid::studio
