// SPDX-License-Identifier: Apache-2.0
// The Run page's sections, built once by its constructor (CollectionRunPage.cpp).
#include "workflows/collection/CollectionRunPage.h"

#include "workflows/collection/CollectionWizard.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QVBoxLayout>

#include <initializer_list>

namespace snapid::studio {

void CollectionRunPage::buildProgressLabels(QVBoxLayout* column) {
    _progressText = new QLabel;
    _progressText->setObjectName(QStringLiteral("collectionProgressText"));
    _progress = new QProgressBar;
    _progress->setObjectName(QStringLiteral("collectionProgress"));
    _eta = new QLabel;
    _eta->setObjectName(QStringLiteral("collectionEta"));
    _target = new QLabel;
    _target->setObjectName(QStringLiteral("collectionTarget"));
    QFont big = _target->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    _target->setFont(big);
    _startPose = new QLabel;
    _startPose->setObjectName(QStringLiteral("collectionStartPose"));
    _statusLabel = new QLabel;
    _statusLabel->setObjectName(QStringLiteral("collectionStatus"));
    _statusLabel->setWordWrap(true);
    for (QWidget* w : std::initializer_list<QWidget*>{_progressText, _progress, _eta, _target, _startPose, _statusLabel})
        column->addWidget(w);
}

QHBoxLayout* CollectionRunPage::buildInsertOptions() {
    QSettings settings;
    settings.beginGroup(QLatin1String(kCollectionSettingsGroup));
    _autoInsert = new QCheckBox(tr("Start each insertion automatically"));
    _autoInsert->setObjectName(QStringLiteral("collectionAutoInsert"));
    _autoInsert->setChecked(settings.value(QStringLiteral("autoInsert"), true).toBool());
    _autoReset = new QCheckBox(tr("Reset the part automatically (virtual cell)"));
    _autoReset->setObjectName(QStringLiteral("collectionAutoReset"));
    _autoReset->setChecked(settings.value(QStringLiteral("autoReset"), true).toBool());
    settings.endGroup();
    _start = new QPushButton(tr("Insert"));
    _start->setObjectName(QStringLiteral("collectionStartTrial"));
    auto* options = new QHBoxLayout;
    options->addWidget(_autoInsert);
    options->addWidget(_autoReset);
    options->addStretch(1);
    options->addWidget(_start);
    return options;
}

QGroupBox* CollectionRunPage::buildOperatorPrompt() {
    _prompt = new QGroupBox(tr("Operator"));
    _prompt->setObjectName(QStringLiteral("collectionPrompt"));
    _promptText = new QLabel;
    _promptText->setObjectName(QStringLiteral("collectionPromptText"));
    _promptText->setWordWrap(true);
    _promptYes = new QPushButton(tr("Done"));
    _promptYes->setObjectName(QStringLiteral("collectionPromptYes"));
    _promptNo = new QPushButton(tr("No"));
    _promptNo->setObjectName(QStringLiteral("collectionPromptNo"));
    auto* promptLayout = new QHBoxLayout(_prompt);
    promptLayout->addWidget(_promptText, 1);
    promptLayout->addWidget(_promptYes);
    promptLayout->addWidget(_promptNo);
    _prompt->hide();
    return _prompt;
}

QGroupBox* CollectionRunPage::buildOutcomeBox() {
    _outcome = new QGroupBox(tr("Outcome"));
    _outcome->setObjectName(QStringLiteral("collectionOutcome"));
    _suggestion = new QLabel;
    _suggestion->setObjectName(QStringLiteral("collectionSuggestion"));
    _suggestion->setWordWrap(true);
    _success = new QRadioButton(tr("Success: seated"));
    _success->setObjectName(QStringLiteral("collectionOutcomeSuccess"));
    _failure = new QRadioButton(tr("Failure: not seated"));
    _failure->setObjectName(QStringLiteral("collectionOutcomeFailure"));
    auto* outcomes = new QButtonGroup(this);
    outcomes->addButton(_success);
    outcomes->addButton(_failure);
    _note = new QLineEdit;
    _note->setObjectName(QStringLiteral("collectionNote"));
    _note->setPlaceholderText(tr("Note (optional), stored with the trial"));
    _confirm = new QPushButton(tr("Confirm && next"));
    _confirm->setObjectName(QStringLiteral("collectionConfirm"));
    _confirm->setDefault(true);
    auto* outcomeLayout = new QGridLayout(_outcome);
    outcomeLayout->addWidget(_suggestion, 0, 0, 1, 3);
    outcomeLayout->addWidget(_success, 1, 0);
    outcomeLayout->addWidget(_failure, 1, 1);
    outcomeLayout->addWidget(_note, 2, 0, 1, 2);
    outcomeLayout->addWidget(_confirm, 2, 2);
    _outcome->setEnabled(false);
    return _outcome;
}

QHBoxLayout* CollectionRunPage::buildControls() {
    _pause = new QPushButton(tr("Pause"));
    _pause->setObjectName(QStringLiteral("collectionPause"));
    _pause->setCheckable(true);
    _skip = new QPushButton(tr("Skip"));
    _skip->setObjectName(QStringLiteral("collectionSkip"));
    _skip->setToolTip(tr("Leave this trial out (a resume does not offer it again)"));
    _redo = new QPushButton(tr("Redo last"));
    _redo->setObjectName(QStringLiteral("collectionRedo"));
    _redo->setToolTip(tr("Remove the last recorded trial and run it again under its id"));
    _abort = new QPushButton(tr("Abort"));
    _abort->setObjectName(QStringLiteral("collectionAbort"));
    _abort->setToolTip(tr("Stop the campaign; what is recorded is kept and it can be resumed"));
    auto* controls = new QHBoxLayout;
    for (QPushButton* b : {_pause, _skip, _redo, _abort}) controls->addWidget(b);
    controls->addStretch(1);
    return controls;
}

} // namespace snapid::studio
