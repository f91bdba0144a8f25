// SPDX-License-Identifier: Apache-2.0
// The tree editor's training data: each phase's curves read from the dataset given with the
// model and checked against the trials its tree was trained on, taken whole or, during a live
// collection, only for the trials appended.
#include "treeeditor/TreeEditorWidget.h"

#include "common/TrialSelection.h"
#include "method/Trainer.h"

namespace snapid::widgets {

namespace {

QString otherTrialsText(std::size_t labelled, const Tree& tree) {
    return TreeEditorWidget::tr("the training data (%1 labelled trials) are not the %2 trials this tree was trained on")
        .arg(labelled)
        .arg(tree.nodes.empty() ? 0 : tree.root().sampleCount());
}

bool trainedOn(const Tree& tree, const std::vector<std::string>& ids) {
    return !tree.nodes.empty() && ids == tree.root().trialIds;
}

} // namespace

void TreeEditorWidget::_setTrainingData(const Dataset* training) {
    _training.clear();
    _trainingProblem.clear();
    _labelledIds.clear();
    for (const auto& pm : _model.phases) {
        if (training) _readTrainingData(pm, *training);
        else _trainingProblem[pm.phase] = tr("no training data were given with the model");
    }
}

void TreeEditorWidget::_readTrainingData(const PhaseModel& pm, const Dataset& training) {
    _training.erase(pm.phase);
    _trainingProblem.erase(pm.phase);
    _labelledIds.erase(pm.phase);
    try {
        auto data = std::make_shared<PhaseTrainingData>(phaseTrainingData(training, pm.phase, pm.tSpanSeconds, pm.rateHz));
        _labelledIds[pm.phase] = data->trialIds;
        // Regrown nodes must see exactly the trials the tree was trained on.
        if (!trainedOn(pm.tree, data->trialIds)) _trainingProblem[pm.phase] = otherTrialsText(data->trialCount(), pm.tree);
        else _training[pm.phase] = std::move(data);
    } catch (const std::exception& e) {
        _trainingProblem[pm.phase] = QString::fromStdString(e.what());
    }
}

void TreeEditorWidget::_appendTrainingData(const PhaseModel& pm, const Dataset& added) {
    const auto ids = _labelledIds.find(pm.phase);
    if (ids == _labelledIds.end()) return; // a trial shown before cannot be read: it stays the first that fails
    std::vector<std::string> more;
    try {
        more = phaseTrainingData(added, pm.phase, pm.tSpanSeconds, pm.rateHz).trialIds;
    } catch (const std::exception& e) {
        _training.erase(pm.phase);
        _labelledIds.erase(ids);
        _trainingProblem[pm.phase] = QString::fromStdString(e.what());
        return;
    }
    if (more.empty()) return; // nothing labelled of this phase: the data stay as they were
    ids->second.insert(ids->second.end(), more.begin(), more.end());
    _training.erase(pm.phase);
    // Grown back to the tree's own trials (a dataset shown without its last ones): read it whole once.
    if (trainedOn(pm.tree, ids->second)) _readTrainingData(pm, *_trials);
    else _trainingProblem[pm.phase] = otherTrialsText(ids->second.size(), pm.tree);
}

void TreeEditorWidget::appendTrials(const Dataset& dataset, std::size_t first) {
    if (!_hasModel) return;
    if (!_trials || first != _trials->trials.size() || first > dataset.trials.size()) {
        // Not the dataset given before, grown: taken whole, the model and its edits kept.
        _setTrainingData(&dataset);
        _trials = std::make_shared<Dataset>(dataset);
    } else {
        if (_trials.use_count() > 1) _trials = std::make_shared<Dataset>(*_trials); // a retraining reads it
        Dataset added;
        added.trials.assign(dataset.trials.begin() + static_cast<std::ptrdiff_t>(first), dataset.trials.end());
        _trials->trials.insert(_trials->trials.end(), added.trials.begin(), added.trials.end());
        for (const PhaseModel& pm : _model.phases) _appendTrainingData(pm, added);
    }
    _refreshInspector();
    _updateActions();
    _refreshStatus();
    // The selected trial may be one that has just arrived: its path is drawn now.
    const QString current = _selection ? _selection->current() : QString();
    if (!current.isEmpty() && _decisionTrial != current && _trials->findTrial(current.toStdString()))
        _followCurrentTrial();
}

} // namespace snapid::widgets
